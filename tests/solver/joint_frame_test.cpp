/// The frame a joint's constraint rows are written in (solver/detail/constraint_rows.hpp,
/// joint_frame) follows the joint's links: it turns with a rigidly rotated model, and the
/// elimination recorded at a sweep's canonical pose replays at every pose of the example sweeps
/// (no symbolic rebuild), including joints whose axis crosses the global-axis thresholds
/// (|e1.x| = 0.9, |e1.z| = 0.9) that an axis-only rule switches at.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/models/family.hpp>
#include <pkmfe/solver/detail/constraint_rows.hpp>
#include <pkmfe/solver/system.hpp>
#include <string>
#include <vector>

namespace pkmfe {
namespace {

bool has_direction(const Joint& jt) {
  return !(jt.type == JointType::fixed || jt.type == JointType::spherical ||
           (jt.type == JointType::flexure && jt.flexure_real));
}

/// The model rotated rigidly by R about the origin: nodes, joint axes, bodies, beam `up`s.
Model rotated(const Model& m, const Mat3& R) {
  Model r = m;
  for (std::size_t i = 0; i < m.nodes().size(); ++i)
    r.set_node_position(static_cast<int>(i), R * m.nodes()[i].x);
  for (std::size_t j = 0; j < m.joints().size(); ++j) {
    std::vector<Vec3> axes;
    for (const Vec3& a : m.joints()[j].axes) axes.push_back(R * a);
    r.set_joint_axes(static_cast<int>(j), axes);
  }
  for (std::size_t b = 0; b < m.bodies().size(); ++b) {
    const RigidBody& body = m.bodies()[b];
    r.set_body_inertial(static_cast<int>(b), body.mass, R * body.com,
                        R * body.inertia * R.transpose());
  }
  for (std::size_t e = 0; e < m.beams().size(); ++e) {
    BeamOrientation o = m.beams()[e].orientation;
    o.up = R * o.up;
    r.set_beam_orientation(static_cast<int>(e), o);
  }
  return r;
}

// Q(R model) = Q(model) R' for every joint with a direction, in every family: the frame is
// fixed in the joint's links, not in the global axes. A rule that picks the reference from
// the global axes fails this for the joints whose rotated axis falls on the other side of its
// threshold.
TEST(JointFrame, TurnsWithARigidlyRotatedModel) {
  const Mat3 R = Eigen::AngleAxisd(1.1, Vec3(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  for (const std::string& name : family_names()) {
    const auto f = make_family(name);
    const Model m = f->build(f->home_pose());
    const Model mr = rotated(m, R);
    int checked = 0;
    for (std::size_t j = 0; j < m.joints().size(); ++j) {
      const Mat3 Q = detail::joint_frame(m, static_cast<int>(j));
      EXPECT_LT((Q * Q.transpose() - Mat3::Identity()).norm(), 1e-14) << name;
      EXPECT_NEAR(Q.determinant(), 1.0, 1e-14) << name;
      if (!has_direction(m.joints()[j])) continue;
      // e1 along the joint's first axis.
      EXPECT_NEAR(std::abs(Q.row(0).dot(m.joints()[j].axes[0].normalized())), 1.0, 1e-14);
      const Mat3 Qr = detail::joint_frame(mr, static_cast<int>(j));
      EXPECT_LT((Qr - Q * R.transpose()).norm(), 1e-12) << name << " joint " << m.joints()[j].name;
      ++checked;
    }
    EXPECT_GT(checked, 0) << name;
  }
}

/// The widest range of |e1 . axis| over the poses among the one-direction joints.
struct AxisRange {
  double lo = 1.0, hi = 0.0;
};

/// A System built at the sweep's canonical pose (the home pose, else the first reachable grid
/// pose) and moved to every reachable pose of the example's grid with Family::update and
/// System::refill, as a sweep's worker does. Returns the symbolic rebuilds; `crossed_x`,
/// `crossed_z`: some one-direction joint's axis has |e1.x| (|e1.z|) on both sides of 0.9.
int sweep_rebuilds(const std::string& example, bool& crossed_x, bool& crossed_z, int& poses) {
  const ModelFile file = read_model_file(std::string(PKMFE_SOURCE_DIR) + "/examples/" + example);
  EXPECT_TRUE(file.family && file.family->has_sweep) << example;
  const Family& f = *file.family->family;
  const SweepGrid& grid = file.family->sweep;
  Pose canonical = f.home_pose();
  for (int i = 0; !f.inverse_kinematics(canonical).reachable && i < grid.size(); ++i)
    canonical = grid.pose(i);
  Model model = f.build(canonical);
  System sys(model);
  std::vector<AxisRange> rx(model.joints().size()), rz(model.joints().size());
  poses = 0;
  for (int i = 0; i < grid.size(); ++i) {
    const Pose p = grid.pose(i);
    if (!f.inverse_kinematics(p).reachable) continue;
    f.update(model, p);
    sys.refill(model);
    ++poses;
    for (std::size_t j = 0; j < model.joints().size(); ++j) {
      const Joint& jt = model.joints()[j];
      if (!has_direction(jt) || jt.type == JointType::universal) continue;
      const Vec3 e1 = jt.axes[0].normalized();
      rx[j].lo = std::min(rx[j].lo, std::abs(e1.x()));
      rx[j].hi = std::max(rx[j].hi, std::abs(e1.x()));
      rz[j].lo = std::min(rz[j].lo, std::abs(e1.z()));
      rz[j].hi = std::max(rz[j].hi, std::abs(e1.z()));
    }
  }
  const auto crosses = [](const AxisRange& r) { return r.lo < 0.9 && r.hi >= 0.9; };
  crossed_x = std::any_of(rx.begin(), rx.end(), crosses);
  crossed_z = std::any_of(rz.begin(), rz.end(), crosses);
  return sys.rebuilds();
}

// examples/schonflies_sweep.yaml: the parallelogram joints Pa1 of legs 1 and 3 tilt across
// |e1.x| = 0.9 at x = +-0.15 m (28 symbolic rebuilds with the reference taken from the global
// x axis); every family example's grid replays the canonical pose's elimination too.
TEST(JointFrame, NoSymbolicRebuildOverTheExampleSweeps) {
  bool any_x = false, any_z = false;
  for (const char* example :
       {"schonflies_sweep.yaml", "ups4.yaml", "ups3.yaml", "delta.yaml", "h4.yaml", "pus6.yaml",
        "rrr3_planar.yaml", "planar_2dof_redundant.yaml"}) {
    bool cx = false, cz = false;
    int poses = 0;
    EXPECT_EQ(sweep_rebuilds(example, cx, cz, poses), 0) << example;
    EXPECT_GT(poses, 20) << example;
    if (std::string(example) == "schonflies_sweep.yaml") {
      EXPECT_TRUE(cx);
    }
    any_x = any_x || cx;
    any_z = any_z || cz;
    std::printf("[ frame    ] %s: %d poses, crosses |e1.x| = 0.9: %s, |e1.z| = 0.9: %s\n", example,
                poses, cx ? "yes" : "no", cz ? "yes" : "no");
  }
  EXPECT_TRUE(any_x);
  EXPECT_TRUE(any_z);  // the ups families' near-vertical prismatic legs
}

}  // namespace
}  // namespace pkmfe
