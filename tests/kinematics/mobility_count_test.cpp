/// The Gruebler-Kutzbach count against the numerical mobility (docs/indices.md, "Mobility
/// count"): the planar four-bar (overconstrained in space), the families (equal where their
/// legs leave no redundancy, the planar and Schoenflies ones overconstrained), a serial chain.
#include <gtest/gtest.h>

#include <algorithm>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/kinematics/mobility_count.hpp>
#include <pkmfe/models/family.hpp>
#include <pkmfe/solver/analysis.hpp>

namespace pkmfe {
namespace {

bool is_joint(const Model& m, const std::string& name) {
  return std::any_of(m.joints().begin(), m.joints().end(),
                     [&](const Joint& j) { return j.name == name; });
}

// examples/four_bar.yaml: n = 4 (ground, crank, coupler, rocker), j = 4 revolutes: in space
// M = 6(4 - 4 - 1) + 4 = -2, in the plane 3(4 - 4 - 1) + 4 = 1. The rank of the 20 joint rows
// is 17 (the loop closes in the plane: 3 of its 6 closure equations repeat the others), so the
// linkage moves with 1 freedom and 3 constraints are redundant, named by joint. (The solver's
// elimination drops none: its beams are elastic, so the loop's joint rows stay independent.)
TEST(MobilityCount, FourBarIsOverconstrainedInSpace) {
  const ModelFile file = read_model_file(std::string(PKMFE_SOURCE_DIR) + "/examples/four_bar.yaml");
  const MobilityCount c = mobility_count(file.model);
  ASSERT_TRUE(c.ok()) << c.message;
  EXPECT_EQ(c.links, 4);
  EXPECT_EQ(c.joints, 4);
  EXPECT_EQ(c.joint_freedoms, 4);
  EXPECT_EQ(c.grubler_kutzbach, -2);
  EXPECT_TRUE(c.planar);
  EXPECT_EQ(c.grubler_kutzbach_planar, 1);
  EXPECT_EQ(c.constraint_rows, 20);
  EXPECT_EQ(c.rank, 17);
  EXPECT_EQ(c.mobility, 1);
  EXPECT_EQ(c.redundant(), 3);
  ASSERT_EQ(c.redundant_rows.size(), 3u);
  for (const std::string& j : c.redundant_joints) EXPECT_TRUE(is_joint(file.model, j)) << j;
  EXPECT_NE(format_mobility_count(c).find("3 redundant constraints"), std::string::npos);
  EXPECT_NE(format_mobility_count(c).find(c.redundant_rows[0]), std::string::npos);
  const System sys(file.model);
  EXPECT_EQ(sys.constraints().redundant, 0);
}

// Every family's model: the numerical mobility is the family's dof (actuators released,
// links rigid); the count equals it for the Delta (U-S rods: no idle spin), the Stewart and
// the 6-PUS; the planar 3-RRR and the Schoenflies robot are overconstrained (parallel axes,
// parallelograms) and the difference is their number of dependent rows.
TEST(MobilityCount, FamiliesCountTheirDof) {
  for (const std::string& name : family_names()) {
    const auto f = make_family(name);
    const Model m = f->build(f->home_pose());
    const MobilityCount c = mobility_count(m);
    ASSERT_TRUE(c.ok()) << name << ": " << c.message;
    EXPECT_EQ(c.mobility, f->dof()) << name;
    EXPECT_EQ(c.mobility - c.grubler_kutzbach, c.redundant()) << name;
    EXPECT_EQ(static_cast<int>(c.redundant_rows.size()), c.redundant()) << name;
    if (name == "delta" || name == "stewart_6ups" || name == "pus6") {
      EXPECT_EQ(c.grubler_kutzbach, f->dof()) << name;
      EXPECT_EQ(c.redundant(), 0) << name;
    }
    if (name == "delta") {  // 10 moving links + ground; 3 R, 6 U, 6 S
      EXPECT_EQ(c.links, 11);
      EXPECT_EQ(c.joints, 15);
      EXPECT_EQ(c.joint_freedoms, 33);
    }
    if (name == "rrr3_planar") {  // 6(8 - 9 - 1) + 9 = -3; planar 3(8 - 9 - 1) + 9 = 3
      EXPECT_TRUE(c.planar);
      EXPECT_EQ(c.grubler_kutzbach, -3);
      EXPECT_EQ(c.grubler_kutzbach_planar, 3);
      EXPECT_EQ(c.redundant(), 6);
    }
    if (name == "schonflies_4leg") {
      EXPECT_GT(c.redundant(), 0);
    }
  }
}

// A serial 2R arm (ground, two beams, two revolutes with different axes): M = 6(3 - 2 - 1) + 2
// = 2, the rank gives 2, nothing is redundant and the arm is not planar.
TEST(MobilityCount, SerialChainCountsEqual) {
  Model m;
  const Material steel = Material::from_nu(210e9, 0.3, 7850);
  const Section tube = Section::tube(0.02, 0.002);
  const int g = m.add_node("g", Vec3::Zero());
  const int a0 = m.add_node("a0", Vec3::Zero()), a1 = m.add_node("a1", Vec3(0.3, 0, 0));
  const int b0 = m.add_node("b0", Vec3(0.3, 0, 0)), b1 = m.add_node("b1", Vec3(0.3, 0.3, 0));
  m.add_beam("upper", a0, a1, tube, steel, 2, {});
  m.add_beam("fore", b0, b1, tube, steel, 2, {});
  RigidBody ground;
  ground.name = "ground";
  ground.fixed = true;
  ground.nodes = {g};
  m.add_rigid_body(ground);
  Joint r1;
  r1.name = "shoulder";
  r1.type = JointType::revolute;
  r1.node_a = a0;
  r1.node_b = g;
  r1.axes = {Vec3::UnitZ()};
  m.add_joint(r1);
  Joint r2 = r1;
  r2.name = "elbow";
  r2.node_a = b0;
  r2.node_b = a1;
  r2.axes = {Vec3::UnitX()};
  m.add_joint(r2);
  const MobilityCount c = mobility_count(m);
  ASSERT_TRUE(c.ok()) << c.message;
  EXPECT_EQ(c.links, 3);
  EXPECT_EQ(c.grubler_kutzbach, 2);
  EXPECT_EQ(c.mobility, 2);
  EXPECT_EQ(c.redundant(), 0);
  EXPECT_FALSE(c.planar);
  EXPECT_NE(format_mobility_count(c).find("no redundant constraint"), std::string::npos);
}

TEST(MobilityCount, NoGroundIsReportedNotThrown) {
  Model m;
  const int a = m.add_node("a", Vec3::Zero()), b = m.add_node("b", Vec3(1, 0, 0));
  m.add_beam("free", a, b, Section::tube(0.02, 0.002), Material::from_nu(210e9, 0.3, 7850), 1, {});
  const MobilityCount c = mobility_count(m);
  EXPECT_EQ(c.status, Status::invalid_input);
  EXPECT_NE(c.message.find("no ground"), std::string::npos);
  EXPECT_NE(format_mobility_count(c).find("not available"), std::string::npos);
}

}  // namespace
}  // namespace pkmfe
