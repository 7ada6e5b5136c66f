#pragma once
/// \file rigid_body.hpp
/// Rigid-body kinematic map and mass dyad.
#include <pkmfe/elements/types.hpp>

namespace pkmfe {

/// G_P of Ch.5 eq 7: u_P = G_P u_G for a point P rigidly attached to a body whose reference
/// point is G. u = [translation; rotation]; with r = p - g,
///   G_P = [ I  -[r]x ]
///         [ 0   I    ].
inline Mat6 rigid_transfer(const Vec3& p, const Vec3& g) {
  Mat6 G = Mat6::Identity();
  G.block<3, 3>(0, 3) = -skew(p - g);
  return G;
}

/// Mass dyad of Ch.5 eq 35 about the centre of mass: diag(m I3, Ic), Ic the 3x3 inertia tensor
/// about the centre of mass (kg m^2).
inline Mat6 mass_dyad(double m, const Mat3& Ic) {
  Mat6 M = Mat6::Zero();
  M.block<3, 3>(0, 0) = m * Mat3::Identity();
  M.block<3, 3>(3, 3) = Ic;
  return M;
}

/// Inertia tensor from [Ixx Iyy Izz Ixy Ixz Iyz] (products with the sign convention
/// I = [[Ixx Ixy Ixz], [Ixy Iyy Iyz], [Ixz Iyz Izz]]).
inline Mat3 inertia_tensor(double Ixx, double Iyy, double Izz, double Ixy, double Ixz, double Iyz) {
  Mat3 I;
  I << Ixx, Ixy, Ixz, Ixy, Iyy, Iyz, Ixz, Iyz, Izz;
  return I;
}

}  // namespace pkmfe
