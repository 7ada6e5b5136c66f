#pragma once
/// \file sweep_kinematics.hpp
/// Kinematic indices over a sweep (models/kinematic_indices.hpp): the reference of the family
/// at the sweep's canonical pose, the measures of each computed pose (SweepPoint::kinematics),
/// and their workspace summary: the global dexterity index GDI (Ch.20 eq 36 of the source
/// book: the workspace average of 1/kappa, weighted by the cell volumes like Omega_1 of Ch.5
/// eq 51), the mean and the worst value of each index, the uniformity of the dexterity
/// nu_min / nu_max (Ch.3 eq 37) and the counts of the kinematically singular poses.
#include <pkmfe/models/kinematic_indices.hpp>
#include <pkmfe/studies/sweep.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// The reference of `family` at `pose` (the sweep's canonical pose: the home pose when
/// reachable), its actuator kinds read from the model built there. Never throws: a failure
/// (an unbuildable model, an unreachable pose) is the reference's status and message.
KinematicReference sweep_kinematic_reference(const Family& family, const Pose& pose);

/// Fills point.kinematics at a reachable, computed pose when the reference is ok (the
/// measures stay NaN otherwise, or when the pose's indices could not be computed). Unbounded
/// values (kappa at a singular pose) are stored as NaN: the singular flags tell them.
void add_point_kinematics(const Family& family, const KinematicReference& reference,
                          const KinematicIndexOptions& options, SweepPoint& point);

/// One index over the sweep: its volume-weighted mean and its worst value.
struct SweepIndexStats {
  std::string name;    ///< the KinematicMeasures field ("condition_number", ...)
  double mean = 0.0;   ///< global_index() of the index (NaN: no point has it)
  double worst = 0.0;  ///< the largest (kappa, sensitivities) or smallest (the others) value
  bool larger_is_worse = false;
};

struct SweepKinematicSummary {
  double gdi = 0.0;         ///< global dexterity index: mean of 1/kappa (Ch.20 eq 36)
  double uniformity = 0.0;  ///< min / max of the dexterity nu over the points (Ch.3 eq 37)
  std::vector<SweepIndexStats> indices;  ///< one per measure, in KinematicMeasures order
  int direct_singular = 0;               ///< valid points flagged type 2 (direct)
  int inverse_singular = 0;              ///< valid points flagged type 1 (inverse)
  int constraint_singular = 0;           ///< valid points flagged constraint-singular
  bool constraint_available = false;     ///< a valid point has a constraint distance
};

/// The summary over the valid points (those of global_index()).
SweepKinematicSummary sweep_kinematic_summary(const SweepResult& result);

/// The scalar measures in output order, with their names (CSV columns, JSON keys).
struct KinematicMeasureField {
  const char* name;
  double KinematicMeasures::*value;
  bool larger_is_worse;
};
const std::vector<KinematicMeasureField>& kinematic_measure_fields();

}  // namespace pkmfe
