// Result writers: results.json round trip, CSV tables, atomic writes, output directories.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/io/output/results_csv.hpp>
#include <pkmfe/io/output/results_json.hpp>
#include <pkmfe/io/pipelines/solve.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace pkmfe {
namespace {

namespace fs = std::filesystem;

Vec6 v6(double a) {
  Vec6 v;
  v << a, -2 * a, 3 * a, 1.0 / 3.0 * a, std::sqrt(2.0) * a, -a * 1e-17;
  return v;
}

/// A hand-made report with every section filled (no solver involved).
SolveReport sample_report() {
  SolveReport r;
  r.model.name = "sample";
  r.model.source = "dir/sample.yaml";
  r.model.nodes = 3;
  r.model.dofs = 12;
  r.model.full_dofs = 18;
  r.model.mobility = 0;
  r.model.members = 1;
  r.model.beam_elements = 2;
  r.version = "9.9.9";
  r.system = SystemOptions{};  // exact, consistent, euler-bernoulli
  r.sha256 = std::string(64, 'a');
  r.threads = 2;
  r.node_names = {"a", "b", "beam,1"};
  r.body_names = {"plat"};
  StaticCaseReport c;
  c.name = "tip";
  c.displacements = {{"a", v6(0)}, {"b", v6(1.25e-3)}, {"beam,1", v6(-7.1e-9)}};
  c.bodies = {{"plat", v6(0.5)}};
  c.reactions = {{"a", v6(100.0)}};
  c.joints = {{"hinge", {0.1, -0.2}}};
  c.joint_wrenches = {{"hinge", v6(3.0)}};
  c.strain_energy = 0.123;
  r.statics.push_back(c);
  ModalReport m;
  m.frequencies_hz = {8.355, 52.35};
  m.eigenvalues = {2755.9, 108190.0};
  m.residuals = {1e-14, 2e-14};
  m.shapes.push_back({{v6(1), v6(2), v6(3)}, {v6(4)}});
  m.shapes.push_back({{v6(-1), v6(-2), v6(-3)}, {v6(-4)}});
  r.modal = m;
  CartesianReport k;
  k.target = "b";
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) k.K(i, j) = 1.0 / (1 + i + j);
  k.C = k.K.inverse();
  r.cartesian = k;
  r.timings_s = {{"read", 0.001}, {"total", 0.5}};
  r.warnings = {"w1"};
  return r;
}

std::vector<double> as_vector(const Vec6& v) { return std::vector<double>(v.data(), v.data() + 6); }

TEST(ResultsJsonTest, RoundTrip) {
  const SolveReport r = sample_report();
  const nlohmann::json j = nlohmann::json::parse(results_json(r, true));
  EXPECT_EQ(j["model"]["name"], "sample");
  EXPECT_EQ(j["model"]["nodes"], 3);
  EXPECT_EQ(j["model"]["dofs"], 12);
  EXPECT_EQ(j["model"]["mobility"], 0);
  const auto& st = j["static"]["tip"];
  for (const auto& d : r.statics[0].displacements)
    EXPECT_EQ(st["displacements"][d.name].get<std::vector<double>>(), as_vector(d.value))
        << d.name;  // exact: 17 significant digits
  EXPECT_EQ(st["bodies"]["plat"].get<std::vector<double>>(), as_vector(v6(0.5)));
  EXPECT_EQ(st["reactions"]["a"].get<std::vector<double>>(), as_vector(v6(100.0)));
  EXPECT_EQ(st["joints"]["hinge"].get<std::vector<double>>(), (std::vector<double>{0.1, -0.2}));
  EXPECT_EQ(st["joint_wrenches"]["hinge"].get<std::vector<double>>(), as_vector(v6(3.0)));
  EXPECT_EQ(st["strain_energy_J"].get<double>(), 0.123);
  EXPECT_EQ(j["modal"]["frequencies_hz"].get<std::vector<double>>(), r.modal->frequencies_hz);
  EXPECT_EQ(j["modal"]["eigenvalues_rad2_s2"].get<std::vector<double>>(), r.modal->eigenvalues);
  ASSERT_EQ(j["modal"]["modes"].size(), 2u);
  EXPECT_EQ(j["modal"]["modes"][1]["frequency_hz"].get<double>(), 52.35);
  EXPECT_EQ(j["modal"]["modes"][1]["displacements"]["beam,1"].get<std::vector<double>>(),
            as_vector(v6(-3)));
  EXPECT_EQ(j["modal"]["modes"][0]["bodies"]["plat"].get<std::vector<double>>(), as_vector(v6(4)));
  EXPECT_EQ(j["cartesian_stiffness"]["node"], "b");
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 6; ++k) {
      EXPECT_EQ(j["cartesian_stiffness"]["K"][i][k].get<double>(), r.cartesian->K(i, k));
      EXPECT_EQ(j["cartesian_stiffness"]["C"][i][k].get<double>(), r.cartesian->C(i, k));
    }
  EXPECT_EQ(j["meta"]["version"], "9.9.9");
  EXPECT_EQ(j["meta"]["formulation"], "exact");
  EXPECT_EQ(j["meta"]["input_sha256"], std::string(64, 'a'));
  EXPECT_EQ(j["meta"]["input"], "dir/sample.yaml");
  EXPECT_EQ(j["meta"]["threads"], 2);
  EXPECT_EQ(j["meta"]["timings_s"]["total"].get<double>(), 0.5);
  EXPECT_EQ(j["meta"]["warnings"][0], "w1");
}

TEST(ResultsJsonTest, ModesOnlyWhenAskedAndBodyTarget) {
  SolveReport r = sample_report();
  r.cartesian->body = true;
  const nlohmann::json j = nlohmann::json::parse(results_json(r, false));
  EXPECT_FALSE(j["modal"].contains("modes"));
  EXPECT_EQ(j["cartesian_stiffness"]["body"], "b");
  EXPECT_FALSE(j["cartesian_stiffness"].contains("node"));
  SolveReport empty;
  const nlohmann::json e = nlohmann::json::parse(results_json(empty));
  EXPECT_FALSE(e.contains("static"));
  EXPECT_FALSE(e.contains("modal"));
  EXPECT_TRUE(e.contains("meta"));
}

/// Minimal RFC 4180 parser for the test (quoted fields with doubled quotes).
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1);
  std::string field;
  bool quoted = false, row_has_content = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().push_back(field);
      field.clear();
    } else if (c == '\n') {
      rows.back().push_back(field);
      field.clear();
      rows.emplace_back();
    } else {
      field += c;
    }
    row_has_content = true;
  }
  if (rows.back().empty()) rows.pop_back();
  (void)row_has_content;
  return rows;
}

TEST(ResultsCsvTest, TablesParseBackToTheReport) {
  const SolveReport r = sample_report();
  const auto tables = csv_tables(r);
  ASSERT_EQ(tables.size(), 4u);
  std::map<std::string, std::vector<std::vector<std::string>>> t;
  for (const auto& [name, text] : tables) t[name] = parse_csv(text);

  const auto& f = t["frequencies.csv"];
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0], (std::vector<std::string>{"mode", "frequency_hz", "eigenvalue_rad2_s2"}));
  EXPECT_EQ(std::stod(f[2][1]), 52.35);
  EXPECT_EQ(std::stod(f[2][2]), 108190.0);

  const auto& d = t["displacements.csv"];
  ASSERT_EQ(d.size(), 1u + 3u + 1u);
  EXPECT_EQ(d[0].size(), 9u);
  EXPECT_EQ(d[3][2], "beam,1");  // quoted because of the comma
  EXPECT_EQ(d[4][1], "body");
  for (std::size_t row = 1; row <= 3; ++row) {
    const Vec6& ref = r.statics[0].displacements[row - 1].value;
    for (int k = 0; k < 6; ++k) EXPECT_EQ(std::stod(d[row][3 + k]), ref(k)) << row << " " << k;
  }
  const auto& re = t["reactions.csv"];
  ASSERT_EQ(re.size(), 2u);
  EXPECT_EQ(std::stod(re[1][2]), 100.0);
  const auto& jt = t["joints.csv"];
  ASSERT_EQ(jt.size(), 3u);
  EXPECT_EQ(jt[2], (std::vector<std::string>{"tip", "hinge", "2", "-0.20000000000000001"}));
}

TEST(ResultsCsvTest, FieldQuoting) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
}

class OutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("pkmfe_output_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(OutputTest, AtomicWriteLeavesOnlyTheFile) {
  prepare_output_dir((dir_ / "a" / "b").string());  // parents created
  const std::string path = (dir_ / "a" / "b" / "x.txt").string();
  write_file_atomic(path, "one");
  write_file_atomic(path, "two");  // replaces
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "two");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "a" / "b")) {
    ++files;
    EXPECT_EQ(e.path().filename(), "x.txt");  // no temporaries, no probe left behind
  }
  EXPECT_EQ(files, 1);
}

TEST_F(OutputTest, WritersProduceTheirFiles) {
  prepare_output_dir(dir_.string());
  const SolveReport r = sample_report();
  const std::string json_path = write_results_json(r, dir_.string(), true);
  EXPECT_EQ(json_path, (dir_ / "results.json").string());
  std::ifstream in(json_path);
  EXPECT_EQ(nlohmann::json::parse(in)["model"]["name"], "sample");
  EXPECT_EQ(write_csv(r, dir_.string()).size(), 4u);
  EXPECT_TRUE(fs::exists(dir_ / "displacements.csv"));
}

TEST_F(OutputTest, UnwritableDirectoryIsAnInputError) {
  fs::create_directories(dir_);
  const fs::path file = dir_ / "file";
  std::ofstream(file) << "x";
  try {
    prepare_output_dir((file / "sub").string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create output directory"), std::string::npos);
  }
  EXPECT_THROW(prepare_output_dir(file.string()), InputError);  // a file, not a directory
  EXPECT_THROW(write_file_atomic((file / "x.json").string(), "{}"), InputError);
}

}  // namespace
}  // namespace pkmfe
