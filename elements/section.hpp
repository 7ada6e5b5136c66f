#pragma once
/// \file section.hpp
/// Beam cross-section properties and helpers for common shapes.
///
/// Local axes: x along the beam, y and z the principal axes of the section. Iy is the second
/// moment of area about local y (it governs bending in the local x-z plane: w and theta_y),
/// Iz about local z (bending in the x-y plane: v and theta_z). J is the torsional constant
/// (not the polar moment, except for circular sections).
#include <string>

namespace pkmfe {

struct Section {
  double A = 0.0;    ///< area, m^2
  double Iy = 0.0;   ///< second moment of area about local y, m^4
  double Iz = 0.0;   ///< second moment of area about local z, m^4
  double J = 0.0;    ///< torsional constant, m^4
  double Asy = 0.0;  ///< shear area along local y (Timoshenko), m^2; 0 = rigid in shear
  double Asz = 0.0;  ///< shear area along local z (Timoshenko), m^2; 0 = rigid in shear

  /// Solid circle of diameter d. J = pi d^4 / 32; shear areas from Cowper (nu = 0.3).
  static Section circle(double d);
  /// Circular tube of outer diameter d and wall thickness t (0 < t <= d/2).
  static Section tube(double d, double t);
  /// Solid rectangle, b along local y, h along local z. Iy = b h^3 / 12, Iz = h b^3 / 12; J from
  /// the series solution of Saint-Venant torsion (exact to 1e-10 relative).
  static Section rectangle(double b, double h);

  /// Throws InputError naming `context` if A, Iy, Iz, J are not positive and finite, or a
  /// shear area is negative or not finite.
  void validate(const std::string& context) const;
};

}  // namespace pkmfe
