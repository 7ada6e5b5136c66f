/// Zero-allocation test of System::refill (a new pose of the same structure).
///
/// This executable interposes malloc/calloc/realloc (glibc: the definitions in the executable
/// take precedence over libc's), so every heap allocation made anywhere during the measured
/// region is counted: Eigen's (the Eigen malloc guard, EIGEN_RUNTIME_NO_MALLOC, only sees code
/// compiled with the macro; this sees all of it), std::vector's and std::string's (operator new
/// calls malloc in libstdc++). The Eigen guard is armed as well for the code in this file.
#define EIGEN_RUNTIME_NO_MALLOC
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cstdlib>
#include <pkmfe/solver/analysis.hpp>

#include "test_models.hpp"

extern "C" void* __libc_malloc(size_t);
extern "C" void* __libc_calloc(size_t, size_t);
extern "C" void* __libc_realloc(void*, size_t);

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

extern "C" void* malloc(size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_malloc(n);
}
extern "C" void* calloc(size_t n, size_t s) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_calloc(n, s);
}
extern "C" void* realloc(void* p, size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_realloc(p, n);
}

namespace pkmfe {
namespace {

/// A small PKM-like model: ground, three legs with revolute, universal and spherical joints,
/// an elastic prismatic actuator per leg, and a rigid platform; plus a rigid parallelogram.
Model tripod() {
  using testing::steel;
  using testing::test_section;
  Model m;
  RigidBody ground;
  ground.name = "ground";
  ground.fixed = true;
  RigidBody plat;
  plat.name = "platform";
  plat.mass = 3.0;
  plat.com = Vec3(0, 0, 1);
  plat.inertia = Vec3(0.1, 0.1, 0.2).asDiagonal();
  std::vector<Joint> joints;
  for (int i = 0; i < 3; ++i) {
    const double a = 2.0944 * i;
    const Vec3 base(std::cos(a), std::sin(a), 0), top = 0.3 * base + Vec3(0, 0, 1);
    const Vec3 mid = 0.5 * (base + top);
    const std::string s = std::to_string(i);
    const int g = m.add_node("g" + s, base), l0 = m.add_node("l0" + s, base);
    const int l1 = m.add_node("l1" + s, mid), u0 = m.add_node("u0" + s, mid);
    const int u1 = m.add_node("u1" + s, top), p = m.add_node("p" + s, top);
    m.add_beam("lower" + s, l0, l1, test_section(), steel(), 3);
    m.add_beam("upper" + s, u0, u1, test_section(), steel(), 3);
    ground.nodes.push_back(g);
    plat.nodes.push_back(p);
    const Vec3 axis = (top - base).normalized();
    Joint uj;
    uj.name = "U" + s;
    uj.type = JointType::universal;
    uj.axes = {Vec3(-std::sin(a), std::cos(a), 0), axis.cross(Vec3(-std::sin(a), std::cos(a), 0))};
    uj.node_a = g;
    uj.node_b = l0;
    Joint pj;
    pj.name = "P" + s;
    pj.type = JointType::prismatic;
    pj.axes = {axis};
    pj.node_a = l1;
    pj.node_b = u0;
    pj.actuation = {Actuation::elastic};
    pj.actuator_stiffness = {2e6};
    Joint sj;
    sj.name = "S" + s;
    sj.type = JointType::spherical;
    sj.node_a = u1;
    sj.node_b = p;
    joints.push_back(uj);
    joints.push_back(pj);
    joints.push_back(sj);
  }
  m.add_rigid_body(ground);
  m.add_rigid_body(plat);
  for (const auto& j : joints) m.add_joint(j);
  return m;
}

TEST(RefillAllocation, NewPoseOfTheSameStructureAllocatesNothing) {
  Model m = tripod();
  System sys(m);
  // A second pose: the whole machine turned and shifted (positions, axes, inertia change).
  Model moved = m;
  const Mat3 R = Eigen::AngleAxisd(0.3, Vec3::UnitZ()).toRotationMatrix();
  for (std::size_t i = 0; i < m.nodes().size(); ++i)
    moved.set_node_position(static_cast<int>(i), R * m.nodes()[i].x + Vec3(0.05, 0, 0.02));
  for (std::size_t j = 0; j < m.joints().size(); ++j) {
    std::vector<Vec3> axes;
    for (const auto& a : m.joints()[j].axes) axes.push_back(R * a);
    moved.set_joint_axes(static_cast<int>(j), axes);
  }
  const RigidBody& p = m.bodies()[1];
  moved.set_body_inertial(1, p.mass, R * p.com + Vec3(0.05, 0, 0.02),
                          R * p.inertia * R.transpose());
  sys.refill(moved);  // warm-up (nothing should be lazily allocated, but be fair)
  const SparseMat K_before = sys.K();

  g_allocations = 0;
  g_counting = true;
  Eigen::internal::set_is_malloc_allowed(false);
  sys.refill(m);
  sys.refill(moved);
  Eigen::internal::set_is_malloc_allowed(true);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0) << "heap allocations during refill";
  EXPECT_EQ(sys.rebuilds(), 0);
  // The refill did real work: K at the moved pose equals a fresh build there.
  System fresh(moved);
  EXPECT_LT((MatX(sys.K()) - MatX(fresh.K())).norm(), 1e-9 * MatX(fresh.K()).norm());
  EXPECT_LT((MatX(K_before) - MatX(sys.K())).norm(), 1e-9 * MatX(fresh.K()).norm());
}

// The counter itself works (a test that cannot fail would prove nothing).
TEST(RefillAllocation, CounterSeesAllocations) {
  g_allocations = 0;
  g_counting = true;
  std::vector<double>* v = new std::vector<double>(100);
  g_counting = false;
  delete v;
  EXPECT_GE(g_allocations.load(), 1);
}

}  // namespace
}  // namespace pkmfe
