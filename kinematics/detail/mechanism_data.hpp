#pragma once
/// \file mechanism_data.hpp
/// What a Mechanism holds (private to kinematics/): the reference model, its links, the joint
/// rows, the task, actuator and limit rows, and the ranks of the written configuration; and
/// the position solver that works on them.
#include <array>
#include <cstdint>
#include <pkmfe/kinematics/detail/link_graph.hpp>
#include <pkmfe/kinematics/detail/loop_equations.hpp>
#include <pkmfe/kinematics/detail/square_system.hpp>
#include <pkmfe/kinematics/mechanism.hpp>
#include <string>
#include <vector>

namespace pkmfe::detail {

struct LimitRow {
  std::string joint;
  LoopRow row;
  std::array<double, 2> range{};
};

struct MechanismData {
  Model reference;
  MechanismSpec spec;
  LinkGraph graph;
  int platform_link = -1;
  Vec3 point = Vec3::Zero();         ///< written position of the pose's point (m)
  std::vector<LoopRow> constraints;  ///< every joint's rows
  std::vector<LoopRow> task;         ///< in spec.task order (targets set per solve)
  std::vector<LoopRow> actuators;    ///< coordinate rows, in spec.actuated order
  std::vector<LimitRow> limits;
  std::vector<Vec3> beam_up;  ///< per beam element: written local z (global axes)
  int rank_inverse = 0;       ///< rank of [constraints; task] written
  int rank_forward = 0;       ///< rank of [constraints; actuators] written
  SquareRows square_inverse;  ///< square subset of [constraints; task] (fast path)
  SquareRows square_forward;  ///< square subset of [constraints; actuators] (fast path)
  std::uint64_t serial = 0;   ///< unique per construction (keys the per-thread memory)
  MechanismMobility mobility;
};

/// A goal along the path from the written configuration: row targets c(s) = c0 + s (c1 - c0)
/// and the platform's rotation exp(s phi) (task rotation rows), s in [0, 1].
struct PathGoal {
  std::vector<LoopRow> rows;  ///< constraints then the goal rows
  std::vector<double> c0, c1;
  Vec3 phi = Vec3::Zero();
  int rank = 0;                        ///< rank at the written configuration
  const SquareRows* square = nullptr;  ///< the rows' square subset (nullptr: dense path only)
};

/// Continues from the written configuration to s = 1 (adaptive steps, halved on failure,
/// deterministic). Fills status, message, iterations, steps and links. With a usable
/// `goal.square`, Newton's steps are solved by its sparse LU; a pose that does not succeed
/// that way (no convergence, a zero pivot, a configuration not clearly of full rank) is solved
/// again with the dense complete orthogonal decomposition, whose outcome and message are then
/// the result. `dense_only` skips the sparse path (the reference for tests).

PositionResult follow_path(const MechanismData& d, PathGoal goal, bool dense_only = false);

/// While one exists on a thread, that thread's position analyses use the dense complete
/// orthogonal decomposition only and bypass the memory of solved poses (the reference the
/// fast path is tested and measured against).
class DenseReference {
 public:
  DenseReference();
  ~DenseReference();
  DenseReference(const DenseReference&) = delete;
  DenseReference& operator=(const DenseReference&) = delete;
  /// True while a DenseReference exists on this thread.
  static bool active();
};

/// Poses this thread's sparse path did not solve (solved again on the dense path), since the
/// thread started: the check that the fast path is the one taken.
int dense_fallbacks();

/// Numerical rank of J (complete orthogonal decomposition, threshold 1e-9 relative).
int numerical_rank(const MatX& J);

/// The names of the rows (joints, "task x", "actuator a1") most involved in the rank lost
/// by J compared with `rank`, comma separated.
std::string lost_rank_rows(const MechanismData& d, const std::vector<LoopRow>& rows, const MatX& J,
                           int rank);

}  // namespace pkmfe::detail
