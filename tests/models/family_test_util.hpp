#pragma once
/// Helpers shared by the family tests: matrix comparisons, platform twists of mobility modes,
/// forward kinematics by Newton iteration on the family's own inverse kinematics.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/family.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <string>
#include <vector>

namespace pkmfe::testing {

/// ||A - B||_F / ||B||_F.
inline double rel_diff(const SparseMat& A, const SparseMat& B) {
  return (A - B).norm() / std::max(B.norm(), 1e-300);
}

inline double rel_diff(const MatX& A, const MatX& B) {
  return (A - B).norm() / std::max(B.norm(), 1e-300);
}

/// Platform twist [v; w] at the pose's reference point from a full-unknowns vector x (the
/// platform body's dofs are at its centre of mass).
inline Vec6 platform_twist(const System& sys, const Model& m, int body, const Vec3& ref,
                           const VecX& x) {
  Vec6 t;
  for (int d = 0; d < 6; ++d) t(d) = x(sys.dof(DofOwner::body(body), d));
  const Vec3 com = m.bodies()[body].com;
  t.head<3>() += t.tail<3>().cross(ref - com);
  return t;
}

/// Mobility modes of a family's model at a pose: the mobility, the redundant constraints, and
/// for each free mode the platform twist at the pose's reference point (6 x k) and the rates of
/// the actuated joints' first coordinates (one row per actuated joint).
struct Modes {
  int mobility = 0;
  int redundant = 0;
  MatX twists, qdot;
};

inline Modes modes_of(const Family& f, const Pose& pose) {
  const Model m = f.build(pose);
  System sys(m);
  const MobilityResult mob = analyse_mobility(sys);
  Modes out;
  out.mobility = mob.mobility;
  out.redundant = sys.constraints().redundant;
  const int k = static_cast<int>(mob.free.size());
  const auto act = f.actuated_joints(m);
  const int na = static_cast<int>(act.size());
  out.twists.resize(6, k);
  out.qdot.resize(na, k);
  for (int c = 0; c < k; ++c) {
    out.twists.col(c) = platform_twist(sys, m, f.platform_body(m), pose.position, mob.free[c].x);
    for (int i = 0; i < na; ++i) out.qdot(i, c) = mob.free[c].x(sys.joint_dof(act[i], 0));
  }
  return out;
}

/// Numerical rank of a matrix (singular values above tol times the largest).
inline int rank_of(const MatX& A, double tol) {
  Eigen::JacobiSVD<MatX> svd(A);
  const VecX s = svd.singularValues();
  int r = 0;
  for (int i = 0; i < s.size(); ++i)
    if (s(i) > tol * s(0)) ++r;
  return r;
}

/// Forward kinematics: the pose whose inverse kinematics gives q, by Newton's method on the
/// task coordinates starting at `start`. Returns false if it does not converge.
inline bool forward_kinematics(const Family& f, const VecX& q, const Pose& start, Pose& out) {
  Pose x = start;
  for (int it = 0; it < 50; ++it) {
    const IkResult ik = f.inverse_kinematics(x);
    const VecX dq = q - ik.q;
    if (dq.norm() < 1e-13) {
      out = x;
      return true;
    }
    const MatX J = f.jacobian(x);
    x = f.displaced(x, J * dq);
  }
  return false;
}

/// Refill across poses: a System built at poses[0] and refilled at each other pose equals a
/// fresh System there (K, M to 1e-9, no symbolic rebuild); a model moved with Family::update to
/// poses[moved] has exactly the fresh model's node positions and refills to the same K.
inline void expect_refill_matches_fresh_builds(const Family& f, const std::vector<Pose>& poses,
                                               std::size_t moved_to) {
  const Model first = f.build(poses[0]);
  System sys(first);
  std::vector<Model> models;
  models.reserve(poses.size());
  for (std::size_t k = 1; k < poses.size(); ++k) {
    models.push_back(f.build(poses[k]));
    sys.refill(models.back());
    const System fresh(models.back());
    EXPECT_LT(rel_diff(sys.K(), fresh.K()), 1e-9) << "pose " << k;
    EXPECT_LT(rel_diff(sys.M(), fresh.M()), 1e-9) << "pose " << k;
    EXPECT_EQ(sys.rebuilds(), 0);
  }
  Model moved = f.build(poses[0]);
  f.update(moved, poses[moved_to]);
  const Model target = f.build(poses[moved_to]);
  for (std::size_t i = 0; i < target.nodes().size(); ++i)
    EXPECT_EQ((moved.nodes()[i].x - target.nodes()[i].x).norm(), 0.0);
  sys.refill(moved);
  EXPECT_LT(rel_diff(sys.K(), System(target).K()), 1e-12);
  EXPECT_EQ(sys.rebuilds(), 0);
}

/// Family::update(model, pose) gives build(pose) bit for bit: every node position, body
/// inertial, joint axis and beam orientation compared with ==, the update applied to `model`.
inline void expect_update_equals_build(const Family& f, Model& model, const Pose& pose,
                                       const std::string& what) {
  f.update(model, pose);
  const Model target = f.build(pose);
  ASSERT_EQ(model.nodes().size(), target.nodes().size()) << what;
  ASSERT_EQ(model.bodies().size(), target.bodies().size()) << what;
  ASSERT_EQ(model.joints().size(), target.joints().size()) << what;
  ASSERT_EQ(model.beams().size(), target.beams().size()) << what;
  for (std::size_t i = 0; i < target.nodes().size(); ++i)
    EXPECT_TRUE(model.nodes()[i].x == target.nodes()[i].x)
        << what << ": node " << target.nodes()[i].name;
  for (std::size_t b = 0; b < target.bodies().size(); ++b) {
    const RigidBody &got = model.bodies()[b], &want = target.bodies()[b];
    EXPECT_TRUE(got.mass == want.mass && got.com == want.com && got.inertia == want.inertia)
        << what << ": body " << want.name;
  }
  for (std::size_t j = 0; j < target.joints().size(); ++j)
    EXPECT_TRUE(model.joints()[j].axes == target.joints()[j].axes)
        << what << ": joint " << target.joints()[j].name;
  for (std::size_t e = 0; e < target.beams().size(); ++e)
    EXPECT_TRUE(model.beams()[e].orientation.up == target.beams()[e].orientation.up &&
                model.beams()[e].orientation.roll == target.beams()[e].orientation.roll)
        << what << ": beam element " << e;
}

/// expect_update_equals_build along a chain of poses, the one model carried from f's home pose
/// through all of them (as a sweep does); `what` names the case in the failures.
inline void expect_update_chain_equals_builds(const Family& f, const std::vector<Pose>& poses,
                                              const std::string& what) {
  Model model = f.build(f.home_pose());
  for (std::size_t k = 0; k < poses.size(); ++k)
    expect_update_equals_build(f, model, poses[k], what + " pose " + std::to_string(k));
}

/// Family::update refuses a model of another structure (`other`, e.g. built with another mesh
/// parameter), one with an extra node, and an unreachable pose, and accepts f's own model under
/// another name (a file's model carries the file's name).
inline void expect_update_refuses_other_structures(const Family& f, const Family& other,
                                                   const Pose& reachable, const Pose& unreachable) {
  Model m = other.build(other.home_pose());
  EXPECT_THROW(f.update(m, f.home_pose()), InputError);
  Model renamed = f.build(f.home_pose());
  renamed.name = "my_machine";
  EXPECT_NO_THROW(f.update(renamed, reachable));
  Model extra = f.build(f.home_pose());
  extra.add_node("extra", Vec3::Zero());
  EXPECT_THROW(f.update(extra, f.home_pose()), InputError);
  Model home = f.build(f.home_pose());
  EXPECT_THROW(f.update(home, unreachable), InputError);
}

}  // namespace pkmfe::testing
