#pragma once
/// \file mobility.hpp
/// Mobility of a System: the zero-stiffness modes of K_z, counted and named.
#include <pkmfe/solver/system.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// One zero-stiffness (free) direction of a mechanism, described in model terms and by its
/// largest components.
struct FreeDirection {
  /// describe_free_motion() (solver/free_motion.hpp), e.g. "joint hinge turns freely; beam arm
  /// rotates rigidly about axis (0, 0, 1) through (0, 0, 0)".
  std::string motion;
  std::vector<std::string> components;  ///< e.g. "joint hinge rot1 (1.00)", "node p uz (0.50)"
  VecX x;                               ///< the mode over the full unknowns, max-norm 1
  /// Estimated relative error of x (round-off of the null-space analysis over the gap to the
  /// softest physical mode): about 1e-15 for a small model, up to 1e-2 for a member cut into
  /// a million elements. Passed to describe_free_motion() as its noise level.
  double accuracy = 0.0;
};

struct MobilityResult {
  int mobility = 0;                 ///< number of zero-stiffness modes of K_z
  std::vector<FreeDirection> free;  ///< one per zero mode (up to max_modes)
  /// "mobility 1: [1] joint hinge turns freely; beam arm rotates rigidly about axis (0, 0, 1)
  /// through (0, 0, 0)", then one indented line per free direction with its largest components
  /// ("\n    [1] joint hinge rot1 (1.00), node b uy (1.00)").
  std::string summary() const;
};

struct MobilityOptions {
  /// An eigenvalue of the diagonally scaled unit-stiffness Gram matrix (unit diagonal; its null
  /// space is K_z's) below this is a zero mode. True zeros come out near 1e-15; the smallest
  /// physical ones near 1/(4 n^2) for a member cut into n elements (2.5e-9 at n = 10,000).
  /// Used by the dense eigen solve (at most dense_max_unknowns unknowns with stiffness).
  double zero_tolerance = 1e-11;
  int max_modes = 24;  ///< the largest mobility reported
  /// Up to this many unknowns with stiffness, the null space is a dense eigen solve (exact);
  /// above, block inverse iteration on a regularised factorisation (docs/reliability.md,
  /// "Mobility of large models").
  int dense_max_unknowns = 400;

  /// Throws InputError("<field>: <what is wrong> (got <value>)") for a zero_tolerance outside
  /// (0, 1), a negative max_modes or a negative dense_max_unknowns.
  void validate() const;
};

/// Counts and names the zero-stiffness modes of K_z. Throws InputError for invalid options
/// (MobilityOptions::validate), NumericalError if the sparse eigensolver of a large Gram matrix
/// fails.
MobilityResult analyse_mobility(System& system, const MobilityOptions& options = {});

/// The same count, cheaper for a structure: in the exact formulation, a positive definite
/// L L' of K_z (System::stiffness_factor(), cached for the analyses that follow) whose
/// reciprocal condition estimate is at least 1e-13 proves mobility 0, with no null-space
/// analysis (whose memory grows with the model); otherwise (a failed or nearly singular
/// factorisation, or the seed formulation) it is analyse_mobility().
MobilityResult mobility_of(System& system, const MobilityOptions& options = {});

}  // namespace pkmfe
