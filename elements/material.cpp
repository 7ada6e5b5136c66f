#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/elements/material.hpp>
#include <sstream>

namespace pkmfe {

namespace {

/// Throws InputError "<context>: <what> must be positive and finite (got <value>)" unless
/// value > 0 and finite. The message is built only on the error path (no allocation otherwise).
void require_positive(double value, const char* what, const std::string& context) {
  if (value > 0.0 && std::isfinite(value)) return;
  std::ostringstream os;
  os << (context.empty() ? std::string("material") : context) << ": " << what
     << " must be positive and finite (got " << value << ")";
  throw InputError(os.str());
}

}  // namespace

/// G = E / (2 (1 + nu)) (isotropic linear elasticity, e.g. Timoshenko & Goodier, Theory of
/// Elasticity, 3rd ed., 1970, sec 6). The admissible range -1 < nu <= 0.5 keeps the bulk and
/// shear moduli non-negative (nu = 0.5 is the incompressible limit, G = E/3).
Material Material::from_nu(double E, double nu, double rho) {
  if (!(nu > -1.0 && nu <= 0.5)) {
    std::ostringstream os;
    os << "material: Poisson's ratio must be in (-1, 0.5] (got " << nu << ")";
    throw InputError(os.str());
  }
  Material m;
  m.E = E;
  m.G = E / (2.0 * (1.0 + nu));
  m.rho = rho;
  return m;
}

void Material::validate(const std::string& context) const {
  require_positive(E, "E", context);
  require_positive(G, "G", context);
  require_positive(rho, "rho", context);
}

}  // namespace pkmfe
