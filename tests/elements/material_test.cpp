/// Tests of the isotropic material (elements/material.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/elements/material.hpp>
#include <string>

namespace pkmfe {
namespace {

/// Message of the InputError thrown by f, or "" if none is thrown.
template <class F>
std::string input_error_message(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Material, FromNuGivesTheIsotropicShearModulus) {
  // Isotropy: E = 2 G (1 + nu); the bulk modulus K = E / (3 (1 - 2 nu)) must then satisfy
  // G = 3 K (1 - 2 nu) / (2 (1 + nu)) as well (two independent identities).
  for (double nu : {-0.5, 0.0, 0.3, 0.49}) {
    const Material m = Material::from_nu(70e9, nu, 2700.0);
    EXPECT_NEAR(m.E, 2.0 * m.G * (1.0 + nu), 1e-15 * m.E);
    const double K = m.E / (3.0 * (1.0 - 2.0 * nu));
    EXPECT_NEAR(m.G, 3.0 * K * (1.0 - 2.0 * nu) / (2.0 * (1.0 + nu)), 1e-15 * m.E);
    EXPECT_EQ(m.rho, 2700.0);
    EXPECT_NO_THROW(m.validate("material 'al'"));
  }
  // Incompressible limit nu = 0.5 is admitted: G = E / 3.
  EXPECT_NEAR(Material::from_nu(3e6, 0.5, 1000.0).G, 1e6, 1e-9);
}

TEST(Material, FromNuRejectsPoissonRatioOutsideTheAdmissibleRange) {
  // The header's range is -1 < nu <= 0.5 (positive-definite strain energy); auxetic materials
  // with -1 < nu < 0 are admitted.
  for (double nu : {-1.0, -1.5, 0.5000001, 0.7, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_THROW(Material::from_nu(210e9, nu, 7850.0), InputError) << nu;
  EXPECT_NO_THROW(Material::from_nu(210e9, -0.2, 7850.0));
}

TEST(Material, ValidateNamesTheContextTheFieldAndTheValue) {
  Material m = Material::from_nu(210e9, 0.3, 7850.0);
  m.E = -1.0;
  const std::string msg = input_error_message([&] { m.validate("material 'steel'"); });
  EXPECT_EQ(msg, "material 'steel': E must be positive and finite (got -1)");

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    double E, G, rho;
    const char* field;
  };
  for (const Case& c :
       {Case{0.0, 1e9, 1.0, "E"}, Case{nan, 1e9, 1.0, "E"}, Case{inf, 1e9, 1.0, "E"},
        Case{1e9, 0.0, 1.0, "G"}, Case{1e9, -3.0, 1.0, "G"}, Case{1e9, 1e9, 0.0, "rho"},
        Case{1e9, 1e9, nan, "rho"}}) {
    const Material bad{c.E, c.G, c.rho};
    const std::string s = input_error_message([&] { bad.validate("beam 'leg1'"); });
    EXPECT_NE(s.find("beam 'leg1'"), std::string::npos) << s;
    EXPECT_NE(s.find(std::string(": ") + c.field + " must be"), std::string::npos) << s;
  }
  EXPECT_THROW(Material{}.validate("default"), InputError);
}

}  // namespace
}  // namespace pkmfe
