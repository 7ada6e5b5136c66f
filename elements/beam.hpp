#pragma once
/// \file beam.hpp
/// 3D two-node beam element (12 dofs): stiffness, mass and the local frame.
///
/// Element dof order: [u1 v1 w1 rx1 ry1 rz1  u2 v2 w2 rx2 ry2 rz2]. Local matrices are in the
/// local frame (x from node 1 to node 2); global matrices are T' K_local T with
/// T = blockdiag(R, R, R, R) and R the 3x3 matrix whose rows are the local unit axes in global
/// coordinates (so that u_local = R u_global).
///
/// Stiffness: the standard 3D Euler-Bernoulli frame element (Przemieniecki, Theory of Matrix
/// Structural Analysis, 1968, eq 5.116; the printed Ch.5 eq 6 of the source book is garbled, see
/// docs/book-notes.md), optionally with Timoshenko shear flexibility (Przemieniecki eq 5.139,
/// Phi_y = 12 E Iz / (G Asy L^2), Phi_z = 12 E Iy / (G Asz L^2)).
/// Mass: consistent (Przemieniecki eq 11.41 with rotary inertia rho*Iy, rho*Iz per length and
/// polar inertia rho*Ip*L/3, L/6 with Ip = Iy + Iz (the torsion constant J is for stiffness only);
/// Timoshenko: eq 11.53 with the shear terms), or lumped (Ch.5 eqs 35-36: half the mass to each end
/// node, with the rotary inertia of each half-beam about its own centre of mass), or lumped
/// translational (half the mass, massless rotations).
#include <optional>
#include <pkmfe/elements/material.hpp>
#include <pkmfe/elements/section.hpp>
#include <pkmfe/elements/types.hpp>
#include <string>

namespace pkmfe {

enum class BeamTheory { euler_bernoulli, timoshenko };
enum class MassModel { consistent, lumped, lumped_translational };

/// Model-file spelling (analysis.beam): "euler-bernoulli", "timoshenko".
const char* to_string(BeamTheory theory);
/// The BeamTheory spelled `name` (to_string's inverse); empty for an unknown name.
std::optional<BeamTheory> parse_beam_theory(const std::string& name);

/// Model-file spelling (analysis.mass): "consistent", "lumped", "lumped_translational".
const char* to_string(MassModel mass);
/// The MassModel spelled `name` (to_string's inverse); empty for an unknown name.
std::optional<MassModel> parse_mass_model(const std::string& name);

/// Orientation of the local y/z axes. If `up` is non-zero, local z is the component of `up`
/// normal to the beam axis (local y = z x x). If `up` is zero, the default reference is global Z,
/// or global X when the beam is within 1e-6 rad of vertical. Then the section is rotated by
/// `roll` (rad) about local x.
struct BeamOrientation {
  Vec3 up = Vec3::Zero();
  double roll = 0.0;
};

/// Rotation R (rows = local x, y, z in global coordinates) of a beam from xa to xb.
/// Throws InputError if the beam has zero length (|xb - xa| <= 1e-12 (1 + |xa|)) or if `up` is
/// parallel to the beam axis.
Mat3 beam_frame(const Vec3& xa, const Vec3& xb, const BeamOrientation& orientation);

/// 12x12 blockdiag(R, R, R, R).
Mat12 beam_transformation(const Mat3& R);

/// T' A T with T = beam_transformation(R), by 3 x 3 blocks (R' A_IJ R): a local element matrix
/// in global coordinates at a quarter of the full product's operations.
Mat12 beam_to_global(const Mat3& R, const Mat12& A);

/// Local 12x12 stiffness of a beam of length L (m).
Mat12 beam_stiffness_local(double L, const Section& s, const Material& m, BeamTheory theory);

/// Local 12x12 mass of a beam of length L (m).
Mat12 beam_mass_local(double L, const Section& s, const Material& m, MassModel mass,
                      BeamTheory theory);

/// Local end forces f = K_local u_local of a beam (12 values: N, Vy, Vz, T, My, Mz at node 1
/// then at node 2, as forces exerted on the beam by the nodes).
Vec12 beam_end_forces_local(const Mat12& K_local, const Mat3& R, const Vec12& u_global);

}  // namespace pkmfe
