#pragma once
/// \file material.hpp
/// Linear elastic isotropic material.
#include <string>

namespace pkmfe {

/// Isotropic linear elastic material. E and G in Pa, rho in kg/m^3.
struct Material {
  double E = 0.0;    ///< Young's modulus, Pa
  double G = 0.0;    ///< shear modulus, Pa
  double rho = 0.0;  ///< density, kg/m^3

  /// Material from E and Poisson's ratio nu: G = E / (2 (1 + nu)). Throws InputError if
  /// nu is outside (-1, 0.5].
  static Material from_nu(double E, double nu, double rho);

  /// Throws InputError naming `context` if E, G or rho is not positive and finite.
  void validate(const std::string& context) const;
};

}  // namespace pkmfe
