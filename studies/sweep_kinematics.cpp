#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <pkmfe/studies/sweep_kinematics.hpp>

namespace pkmfe {

const std::vector<KinematicMeasureField>& kinematic_measure_fields() {
  static const std::vector<KinematicMeasureField> fields{
      {"manipulability", &KinematicMeasures::manipulability, false},
      {"condition_number", &KinematicMeasures::condition_number, true},
      {"inverse_condition", &KinematicMeasures::inverse_condition, false},
      {"dexterity", &KinematicMeasures::dexterity, false},
      {"displacement_sensitivity", &KinematicMeasures::displacement_sensitivity, true},
      {"rotation_sensitivity", &KinematicMeasures::rotation_sensitivity, true},
      {"direct_distance", &KinematicMeasures::direct_distance, false},
      {"inverse_distance", &KinematicMeasures::inverse_distance, false},
      {"constraint_distance", &KinematicMeasures::constraint_distance, false}};
  return fields;
}

KinematicReference sweep_kinematic_reference(const Family& family, const Pose& pose) {
  try {
    const Model model = family.build(pose);
    return kinematic_reference(family, pose, actuator_kinds(family, model));
  } catch (const std::exception& e) {
    KinematicReference ref;
    ref.pose = pose;
    ref.status = Status::failed;
    ref.message = e.what();
    return ref;
  }
}

void add_point_kinematics(const Family& family, const KinematicReference& reference,
                          const KinematicIndexOptions& options, SweepPoint& point) {
  if (point.skipped || !point.reachable || !reference.ok()) return;
  const KinematicIndices k = kinematic_indices(family, point.pose, reference, options);
  if (!k.ok()) return;
  point.kinematics = k.measures;
  // Unbounded values (kappa at a singularity) as NaN, as the CSV, JSON and partial file
  // write them: a resumed sweep then sums the same values; the flags tell the singularity.
  for (const KinematicMeasureField& f : kinematic_measure_fields())
    if (!std::isfinite(point.kinematics.*f.value))
      point.kinematics.*f.value = std::numeric_limits<double>::quiet_NaN();
}

SweepKinematicSummary sweep_kinematic_summary(const SweepResult& result) {
  SweepKinematicSummary s;
  for (const KinematicMeasureField& f : kinematic_measure_fields()) {
    SweepIndexStats st;
    st.name = f.name;
    st.larger_is_worse = f.larger_is_worse;
    st.mean = global_index(result, [&f](const SweepPoint& p) { return p.kinematics.*f.value; });
    st.worst = std::numeric_limits<double>::quiet_NaN();
    for (const SweepPoint& p : result.points) {
      const double v = p.kinematics.*f.value;
      if (!p.valid() || std::isnan(v)) continue;
      if (std::isnan(st.worst) || (f.larger_is_worse ? v > st.worst : v < st.worst)) st.worst = v;
    }
    s.indices.push_back(st);
  }
  s.gdi = global_index(result, [](const SweepPoint& p) { return p.kinematics.inverse_condition; });
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const SweepPoint& p : result.points) {
    if (!p.valid()) continue;
    s.direct_singular += p.kinematics.direct_singular ? 1 : 0;
    s.inverse_singular += p.kinematics.inverse_singular ? 1 : 0;
    s.constraint_singular += p.kinematics.constraint_singular ? 1 : 0;
    s.constraint_available =
        s.constraint_available || !std::isnan(p.kinematics.constraint_distance);
    const double nu = p.kinematics.dexterity;
    if (std::isnan(nu)) continue;
    lo = std::min(lo, nu);
    hi = std::max(hi, nu);
  }
  s.uniformity = hi > 0.0 ? lo / hi : std::numeric_limits<double>::quiet_NaN();
  return s;
}

}  // namespace pkmfe
