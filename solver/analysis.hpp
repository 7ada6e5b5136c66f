#pragma once
/// \file analysis.hpp
/// Analyses on a System: mobility, statics, Cartesian stiffness, natural frequencies.
/// Numerical outcomes are reported through `ok` and `message`; nothing here prints or exits.
#include <pkmfe/solver/eigen_solver.hpp>
#include <pkmfe/solver/system.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// One zero-stiffness (free) direction of a mechanism, described by its largest components.
struct FreeDirection {
  std::vector<std::string> components;  ///< e.g. "joint hinge rot1 (1.00)", "node p uz (0.50)"
  VecX x;                               ///< the mode over the full unknowns, max-norm 1
};

struct MobilityResult {
  int mobility = 0;                 ///< number of zero-stiffness modes of K_z
  std::vector<FreeDirection> free;  ///< one per zero mode (up to max_modes)
  std::string summary() const;      ///< "mobility 1: joint hinge rot1 (1.00)"
};

struct MobilityOptions {
  /// An eigenvalue of the diagonally scaled unit-stiffness Gram matrix (unit diagonal; its null
  /// space is K_z's) below this is a zero mode. True zeros come out near 1e-15; the smallest
  /// physical ones near 1/(4 n^2) for a member cut into n elements (2.5e-9 at n = 10,000).
  double zero_tolerance = 1e-11;
  int max_modes = 24;  ///< the largest mobility reported
};

/// Counts and names the zero-stiffness modes of K_z.
MobilityResult analyse_mobility(System& system, const MobilityOptions& options = {});

struct StaticResult {
  bool ok = false;
  std::string message;
  VecX x;  ///< full unknowns: node and body displacements, joint coordinates
  /// Force and moment exerted by each support (per Model::supports() entry, [F; M]) and by each
  /// fixed body on the structure (per body index, zero for free bodies, about its com).
  std::vector<Vec6> support_reactions;
  std::vector<Vec6> body_reactions;
  /// Constraint wrench transmitted by each joint: the force and moment that side b exerts on
  /// side a at the joint point, global axes.
  std::vector<Vec6> joint_wrenches;
  /// Local end forces of each beam element (beam_end_forces_local).
  std::vector<Vec12> beam_end_forces;
  double strain_energy = 0.0;  ///< 1/2 z' K z = 1/2 f' x, J

  Vec6 displacement(const System& s, const DofOwner& owner) const;
  VecX joint_coordinates(const System& s, int joint) const;
};

/// Solves K_z z = T' f for one load case (factorising K_z if needed). A mechanism gives
/// ok = false and a message naming the free directions.
StaticResult solve_static(System& system, const LoadCase& load_case);

struct CartesianStiffnessResult {
  bool ok = false;
  std::string message;
  DofOwner target;
  Mat6 K = Mat6::Zero();  ///< wrench [F; M] per displacement [u; r] at the target, global axes
  Mat6 C = Mat6::Zero();  ///< compliance, C = K^{-1}
};

/// The 6x6 compliance at a node or body reference (six solves on the cached factorisation) and
/// its inverse, the Cartesian stiffness. A target with restrained or unresolved directions
/// (singular compliance) gives ok = false.
CartesianStiffnessResult cartesian_stiffness(System& system, const DofOwner& target);

struct ModalResult {
  bool ok = false;
  std::string message;
  VecX eigenvalues;     ///< rad^2/s^2, ascending
  VecX frequencies_hz;  ///< sqrt(max(lambda, 0)) / (2 pi)
  MatX modes;           ///< full unknowns x per mode (columns), mass-normalised
  VecX residuals;
  bool dense = false;
  int operator_solves = 0;
};

/// Lowest natural frequencies and mode shapes.
ModalResult solve_modal(System& system, const EigenOptions& options);

}  // namespace pkmfe
