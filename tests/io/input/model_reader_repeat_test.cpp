// Repetition in model files (docs/model-format.md "Repetition").
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/elements/rigid_body.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/output/results_json.hpp>
#include <pkmfe/io/pipelines/solve.hpp>
#include <string>

namespace pkmfe {
namespace {

const std::string kSource = std::string(PKMFE_SOURCE_DIR);
const double kPi = std::acos(-1.0);

Mat3 rot_z(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

/// Every number of `a` and `b` equal within 1e-12 (relative) and the rest identical.
void expect_same(const nlohmann::json& a, const nlohmann::json& b, const std::string& path) {
  ASSERT_EQ(a.type(), b.type()) << path;
  if (a.is_object()) {
    ASSERT_EQ(a.size(), b.size()) << path;
    for (auto it = a.begin(); it != a.end(); ++it) {
      ASSERT_TRUE(b.contains(it.key())) << path << "." << it.key();
      expect_same(it.value(), b[it.key()], path + "." + it.key());
    }
  } else if (a.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << path;
    for (std::size_t i = 0; i < a.size(); ++i)
      expect_same(a[i], b[i], path + "[" + std::to_string(i) + "]");
  } else if (a.is_number_float()) {
    const double x = a.get<double>(), y = b.get<double>();
    EXPECT_LE(std::abs(x - y), 1e-12 * (std::abs(x) + std::abs(y)) + 1e-15) << path;
  } else {
    EXPECT_EQ(a, b) << path;
  }
}

nlohmann::json results_of(const ModelFile& f) {
  nlohmann::json j = nlohmann::json::parse(results_json(run_analyses(f)));
  j.erase("meta");
  return j;
}

TEST(ReaderRepeatTest, RotatedCopiesEqualTheHandWrittenFile) {
  const ModelFile r = read_model_file(kSource + "/examples/tripod_repeat.yaml");
  const ModelFile h = read_model_file(kSource + "/tests/apps/tripod_repeat_hand.yaml");
  expect_same(results_of(r), results_of(h), "");
}

TEST(ReaderRepeatTest, NamesAndRotatedQuantities) {
  const ModelFile f = read_model_file(kSource + "/examples/tripod_repeat.yaml");
  const Model& m = f.model;
  for (const char* n : {"base_1", "foot_2", "top_3", "centre"}) EXPECT_TRUE(m.find_node(n)) << n;
  for (const char* n : {"motor_1", "motor_3", "platform"}) EXPECT_TRUE(m.find_body(n)) << n;
  EXPECT_TRUE(m.find_joint("hinge_2"));
  EXPECT_FALSE(m.find_node("base"));
  const Mat3 R2 = rot_z(2 * kPi / 3), R3 = rot_z(4 * kPi / 3);
  EXPECT_LT((m.nodes()[*m.find_node("top_2")].x - R2 * Vec3(0.08, 0, 0.5)).norm(), 1e-15);
  const RigidBody& motor = m.bodies()[*m.find_body("motor_3")];
  EXPECT_LT((motor.com - R3 * Vec3(0.30, 0.03, 0.04)).norm(), 1e-15);
  const Mat3 I0 = inertia_tensor(0.002, 0.003, 0.004, 0.0004, 0.0002, 0.0001);
  EXPECT_LT((motor.inertia - R3 * I0 * R3.transpose()).norm(), 1e-17);
  const Joint& hinge = m.joints()[*m.find_joint("hinge_2")];
  EXPECT_LT((hinge.axes[0] - R2 * Vec3::UnitY()).norm(), 1e-15);
  // The copies' forces are added to the file's case 'push', turned; gravity stays global.
  const LoadCase& push = m.load_cases()[*m.find_load_case("push")];
  ASSERT_EQ(push.loads.size(), 3u);
  EXPECT_LT((push.loads[2].F - R3 * Vec3(10, 5, -20)).norm(), 1e-13);
}

TEST(ReaderRepeatTest, SymmetricStructure) {
  const nlohmann::json j = results_of(read_model_file(kSource + "/examples/tripod_repeat.yaml"));
  // Threefold symmetry: the sway and torsion-free modes come in equal pairs, the others alone.
  const std::vector<double> f = j["modal"]["frequencies_hz"].get<std::vector<double>>();
  ASSERT_EQ(f.size(), 8u);
  for (int i : {0, 4, 6}) EXPECT_NEAR(f[i + 1] / f[i], 1.0, 1e-9) << i;
  for (int i : {2, 3}) {
    EXPECT_GT(f[i] / f[i - 1], 1.01) << i;
    EXPECT_GT(f[i + 1] / f[i], 1.01) << i;
  }
  // The reactions of 'push' balance the three turned forces: sum F = (0, 0, -60) N.
  Vec3 sum = Vec3::Zero();
  for (const auto& [name, r] : j["static"]["push"]["reactions"].items())
    sum += Vec3(r[0].get<double>(), r[1].get<double>(), r[2].get<double>());
  EXPECT_LT((sum - Vec3(0, 0, 60)).norm(), 1e-9);
  // Each leg's top moves as the first one turned.
  const auto u = [&](const char* n) {
    const auto& v = j["static"]["push"]["displacements"][n];
    return Vec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  };
  EXPECT_LT((u("top_2") - rot_z(2 * kPi / 3) * u("top_1")).norm(), 1e-12 * u("top_1").norm());
}

// A row of cantilevers from `each` values, names with a {k} placeholder.
const char* kRow =
    "pkmfe: 1\n"                                                                        // 1
    "parameters: {L: 1}\n"                                                              // 2
    "materials:\n"                                                                      // 3
    "  steel: {E: 210e9, nu: 0.3, rho: 7850}\n"                                         // 4
    "sections:\n"                                                                       // 5
    "  rod: {shape: circle, d: 0.02}\n"                                                 // 6
    "nodes:\n"                                                                          // 7
    "  anchor: [0, -1, 0]\n"                                                            // 8
    "repeat:\n"                                                                         // 9
    "  - name: row\n"                                                                   // 10
    "    each: {y: [0, 0.5, 2]}\n"                                                      // 11
    "    nodes:\n"                                                                      // 12
    "      'root{k}': [0, y, 0]\n"                                                      // 13
    "      tip: [L*k, y, 0]\n"                                                          // 14
    "    beams:\n"                                                                      // 15
    "      - {name: 'b{k}', nodes: ['root{k}', tip], section: rod, material: steel}\n"  // 16
    "    supports:\n"                                                                   // 17
    "      'root{k}': fixed\n"                                                          // 18
    "    loads:\n"                                                                      // 19
    "      - {name: down, forces: [{node: tip, F: [0, 0, -k]}]}\n"                      // 20
    "analysis:\n"                                                                       // 21
    "  static: {}\n";                                                                   // 22

std::string replace_line(const std::string& text, int line, const std::string& by) {
  std::string out;
  std::size_t at = 0;
  for (int i = 1; at < text.size(); ++i) {
    const std::size_t end = text.find('\n', at);
    out += (i == line ? by : text.substr(at, end - at)) + "\n";
    at = end + 1;
  }
  return out;
}

std::string error_of(const std::string& yaml) {
  try {
    read_model_string(yaml, "r.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

void expect_error(const std::string& yaml, int line, const std::string& key,
                  const std::string& what) {
  const std::string msg = error_of(yaml);
  EXPECT_EQ(msg.rfind("r.yaml:" + std::to_string(line) + ": " + key + ": ", 0), 0u) << msg;
  EXPECT_NE(msg.find(what), std::string::npos) << "'" << what << "' not in: " << msg;
}

TEST(ReaderRepeatTest, EachValuesIndexAndPlaceholders) {
  const ModelFile f = read_model_string(
      replace_line(kRow, 22, "  static: {}\nsupports: {anchor: fixed}"), "r.yaml");
  const Model& m = f.model;
  for (int k = 1; k <= 3; ++k) {
    const std::string ks = std::to_string(k);
    ASSERT_TRUE(m.find_node("root" + ks));
    ASSERT_TRUE(m.find_node("tip_" + ks));
    EXPECT_EQ(m.nodes()[*m.find_node("tip_" + ks)].x, Vec3(k, k == 1 ? 0 : k == 2 ? 0.5 : 2, 0));
  }
  const LoadCase& down = m.load_cases()[*m.find_load_case("down")];
  ASSERT_EQ(down.loads.size(), 3u);
  EXPECT_EQ(down.loads[2].F, Vec3(0, 0, -3));
  // A cantilever of length k under k N: w = k L^3 / (3 E I) k^3, the copy k's tip.
  const nlohmann::json j = results_of(f);
  const double EI = 210e9 * kPi * std::pow(0.02, 4) / 64;
  for (int k = 1; k <= 3; ++k)
    EXPECT_NEAR(j["static"]["down"]["displacements"]["tip_" + std::to_string(k)][2].get<double>(),
                -k * std::pow(k, 3) / (3 * EI), 1e-9 * std::pow(k, 4) / (3 * EI));
}

TEST(ReaderRepeatTest, Errors) {
  // An error inside a copy names the copy and the line of the template.
  expect_error(replace_line(kRow, 16,
                            "      - {name: 'b{k}', nodes: ['root{k}', tipp], section: rod, "
                            "material: steel}"),
               16, "beams[0].nodes[1]", "unknown node 'tipp' (in copy 1 of 3 of repeat 'row'");
  expect_error(replace_line(kRow, 14, "      tip: [L*k, y/(k-2), 0]"), 14, "nodes.tip[1]",
               "(in copy 2 of 3 of repeat 'row'");
  expect_error(replace_line(kRow, 11, "    each: {y: [0, 0.5, 2]}\n    copies: 2"), 12,
               "repeat[0].copies", "2 copies but the lists of 'each' have 3 values");
  expect_error(replace_line(kRow, 11, "    nodez: {}"), 11, "repeat[0].nodez",
               "did you mean 'nodes'");
  expect_error(replace_line(kRow, 2, "parameters: {k: 1, L: 1}"), 10, "repeat[0].index",
               "'k' is also a parameter");
  expect_error(replace_line(kRow, 20, "      - {name: down, gravity: [0, 0, -9.81]}"), 20,
               "loads[0].gravity", "gravity is global");
  expect_error(replace_line(kRow, 11, "    each: {y: [0, 0.5, 2], L: [1, 2, 3]}"), 11,
               "repeat[0].each.L", "expected a new variable name");
  // Restraint masks: turned copies keep only masks the rotation maps onto themselves.
  const std::string turned = replace_line(kRow, 11,
                                          "    copies: 3\n"
                                          "    each: {y: [0, 0.5, 2]}\n"
                                          "    about: {axis: [0, 0, 1], angle: (k-1)*90*deg}");
  EXPECT_EQ(error_of(turned), "no error");
  EXPECT_EQ(error_of(replace_line(turned, 20, "      'root{k}': [0, 0, 1, 0, 0, 1]")),
            "no error");  // uz and rz: turned about z onto themselves
  const std::string bad = error_of(replace_line(turned, 20, "      'root{k}': [1, 0, 0, 0, 0, 0]"));
  EXPECT_NE(bad.find("r.yaml:20: supports.root{k}: this restraint mask is not turned"),
            std::string::npos)
      << bad;
  EXPECT_NE(bad.find("copy 2 of 3"), std::string::npos) << bad;  // copy 1 is not turned
  expect_error(replace_line(kRow, 11, "    each: {y: [0, 0.5, 2]}\n    about: {axis: [0, 0, 0]}"),
               12, "repeat[0].about.axis", "zero length");
  expect_error(replace_line(kRow, 11, "    name2: x"), 11, "repeat[0].name2", "unknown key");
  expect_error(replace_line(kRow, 11, ""), 10, "repeat[0].copies", "missing required key");
}

TEST(ReaderRepeatTest, AngleExpressionTurnsEachCopy) {
  const std::string turned = replace_line(kRow, 11,
                                          "    each: {y: [0, 0.5, 2]}\n"
                                          "    about: {axis: [0, 0, 1], angle: (k-1)*90*deg}");
  const ModelFile f = read_model_string(turned, "r.yaml");
  const Vec3 tip3 = f.model.nodes()[*f.model.find_node("tip_3")].x;
  EXPECT_LT((tip3 - rot_z(kPi) * Vec3(3, 2, 0)).norm(), 1e-14);
}

}  // namespace
}  // namespace pkmfe
