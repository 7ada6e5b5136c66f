/// The partial file of a running sweep: exact round trip of the points as computed (NaN,
/// missing frequencies, quotes and commas in messages), an incomplete last row ignored and
/// dropped on rewrite, a file from another input/grid/options refused naming the field, and
/// every row present while a child process appending rows is killed with SIGKILL.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/pipelines/sweep_partial.hpp>
#include <pkmfe/studies/sweep_kinematics.hpp>
#include <sstream>
#include <thread>

namespace pkmfe {
namespace {

namespace fs = std::filesystem;

SweepGrid grid() {
  SweepGrid g;
  g.x = {0.0, 0.3, 0.1};
  g.y = {-0.1, 0.0, 0.1};
  g.z = {-0.7, -0.7, 0.1};
  g.rotations_z = {0.0, 0.25};
  return g;  // 4 x 2 x 1 x 2 = 16 poses
}

SweepPartialHeader header() {
  SweepPartialHeader h;
  h.input = "examples/x.yaml";
  h.input_sha256 = std::string(64, 'a');
  h.grid = sweep_grid_signature(grid());
  h.modes = 3;
  h.formulation = "exact";
  h.mass = "consistent";
  h.beam = "euler-bernoulli";
  return h;
}

SweepPoint point(int index) {
  const SweepGrid g = grid();
  SweepPoint p;
  p.index = index;
  p.pose = g.pose(index);
  p.rotation_z = g.rotation_z(index);
  p.reachable = true;
  p.status = Status::ok;
  p.frequencies_hz = Eigen::Vector3d(10.0 / 3.0 + index, M_PI * 7 + index, 1e-300 + index);
  p.kmin = 123456.789e3 / 7.0;
  p.kinematics.manipulability = 1.0 / 3.0 + index;
  p.kinematics.condition_number = 7.0 / 3.0;
  p.kinematics.inverse_condition = 3.0 / 7.0;
  p.kinematics.dexterity = M_PI / 4;
  p.kinematics.displacement_sensitivity = 1e-300;
  p.kinematics.rotation_sensitivity = std::nan("");  // a task without rotation
  p.kinematics.direct_distance = 0.01;
  p.kinematics.inverse_distance = 0.9;
  p.kinematics.direct_singular = true;
  return p;
}

/// Points of several kinds: ordinary, unreachable, mechanism, failed with a multi-line message.
std::vector<SweepPoint> points() {
  std::vector<SweepPoint> v{point(3), point(0), point(15), point(7), point(8)};
  v[1].reachable = false;
  v[1].reason = "leg 2: \"out of reach\", by 0.1 m";
  v[1].frequencies_hz.resize(0);
  v[1].kmin = std::nan("");
  v[1].kinematics = KinematicMeasures();
  v[2].singular = true;
  v[2].frequencies_hz = VecX::Zero(1);
  v[2].kmin = 0.0;
  v[2].message = "singular stiffness: mechanism, free: platform rz";
  v[3].status = Status::failed;
  v[3].frequencies_hz.resize(0);
  v[3].message = "modal: not converged";
  v[4].status = Status::failed;
  v[4].frequencies_hz.resize(0);
  v[4].kmin = std::nan("");
  v[4].message = "build: a, b\nsecond line";
  return v;
}

void expect_equal(const SweepPoint& a, const SweepPoint& b) {
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.pose.position, b.pose.position);
  EXPECT_EQ(a.rotation_z, b.rotation_z);
  EXPECT_EQ(a.reachable, b.reachable);
  EXPECT_EQ(a.ok(), b.ok());
  EXPECT_EQ(a.singular, b.singular);
  EXPECT_FALSE(b.skipped);
  ASSERT_EQ(a.frequencies_hz.size(), b.frequencies_hz.size()) << a.index;
  for (int k = 0; k < a.frequencies_hz.size(); ++k)
    EXPECT_EQ(a.frequencies_hz(k), b.frequencies_hz(k)) << a.index;  // bit for bit
  if (std::isnan(a.kmin))
    EXPECT_TRUE(std::isnan(b.kmin));
  else
    EXPECT_EQ(a.kmin, b.kmin);
  for (const KinematicMeasureField& f : kinematic_measure_fields()) {
    if (std::isnan(a.kinematics.*f.value))
      EXPECT_TRUE(std::isnan(b.kinematics.*f.value)) << f.name;
    else
      EXPECT_EQ(a.kinematics.*f.value, b.kinematics.*f.value) << f.name;  // bit for bit
  }
  EXPECT_EQ(a.kinematics.direct_singular, b.kinematics.direct_singular);
  EXPECT_EQ(a.kinematics.inverse_singular, b.kinematics.inverse_singular);
  EXPECT_EQ(a.reason, b.reason);
}

class SweepPartialTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pkmfe_partial_" +
            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(dir_);
    path_ = (dir_ / "map.partial.csv").string();
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string read_all() const {
    std::ifstream in(path_, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  void append_raw(const std::string& s) const {
    std::ofstream(path_, std::ios::app | std::ios::binary) << s;
  }
  fs::path dir_;
  std::string path_;
};

TEST_F(SweepPartialTest, PointsRoundTripExactlyWithHeader) {
  const std::vector<SweepPoint> v = points();
  {
    SweepPartialWriter w(path_, header(), {v[0], v[1]});
    for (std::size_t i = 2; i < v.size(); ++i) w.append(v[i]);
    w.close();
  }
  const SweepPartial p = read_sweep_partial(path_, grid());
  EXPECT_FALSE(p.truncated_tail);
  EXPECT_EQ(p.header.input, "examples/x.yaml");
  EXPECT_NO_THROW(check_sweep_partial_header(path_, p.header, header()));
  ASSERT_EQ(p.points.size(), v.size());
  for (std::size_t i = 0; i < v.size(); ++i) expect_equal(v[i], p.points[i]);
  EXPECT_EQ(p.points[0].message, "");
  EXPECT_EQ(p.points[4].message, "build: a, b second line");  // one line per row
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string(), "map.partial.csv") << "temporary left behind";
}

TEST_F(SweepPartialTest, AnIncompleteLastRowIsIgnoredAndDroppedOnRewrite) {
  const std::vector<SweepPoint> v = points();
  { SweepPartialWriter w(path_, header(), v); }
  const std::string row = sweep_partial_row(point(9), 3);
  append_raw(row.substr(0, row.size() / 2));  // killed in the middle of a row
  SweepPartial p = read_sweep_partial(path_, grid());
  EXPECT_TRUE(p.truncated_tail);
  ASSERT_EQ(p.points.size(), v.size());
  // Resuming rewrites the file with the complete rows, then appends after them.
  {
    SweepPartialWriter w(path_, p.header, p.points);
    w.append(point(9));
  }
  const std::string text = read_all();
  EXPECT_EQ(text.back(), '\n');
  p = read_sweep_partial(path_, grid());
  EXPECT_FALSE(p.truncated_tail);
  ASSERT_EQ(p.points.size(), v.size() + 1);
  expect_equal(point(9), p.points.back());
}

TEST_F(SweepPartialTest, ForeignFilesAreInputErrorsWithTheLine) {
  auto expect_error = [this](const std::string& contents, const std::string& what) {
    std::ofstream(path_, std::ios::binary | std::ios::trunc) << contents;
    try {
      read_sweep_partial(path_, grid());
      ADD_FAILURE() << "no error for " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path_), std::string::npos) << e.what();
    }
  };
  { SweepPartialWriter w(path_, header(), {point(1)}); }
  const std::string good = read_all();
  expect_error("index,x,y\n", ":1: not a pkmfe sweep partial file");
  expect_error("# pkmfe sweep partial file 1: one row per computed pose\n", "format 1");
  expect_error("# pkmfe sweep partial file 2: one row per computed pose\n",
               "format 2, without the kinematic indices");
  expect_error("# pkmfe sweep partial file 3: one row per computed pose\n",
               "format 3, without the constraint singularities");
  std::string no_modes = good;
  no_modes.erase(no_modes.find("# modes: 3\n"), 11);
  expect_error(no_modes, "header key 'modes' missing");
  EXPECT_THROW(read_sweep_partial((dir_ / "none.csv").string(), grid()), InputError);
}

TEST_F(SweepPartialTest, BadRowsAreSkippedAndCountedNeverFatal) {
  { SweepPartialWriter w(path_, header(), {point(1)}); }
  const std::string good = read_all();  // 11 header lines + 1 row
  const std::string head = good.substr(0, good.find("\n1,") + 1);
  auto expect_skipped = [this](const std::string& contents, const std::string& what,
                               std::size_t kept) {
    std::ofstream(path_, std::ios::binary | std::ios::trunc) << contents;
    const SweepPartial p = read_sweep_partial(path_, grid());
    EXPECT_EQ(p.bad_rows, 1) << what;
    EXPECT_EQ(p.points.size(), kept) << what;
    EXPECT_NE(p.first_bad.find(what), std::string::npos) << p.first_bad;
  };
  expect_skipped(head + "1,2,3\n" + sweep_partial_row(point(2), 3), ":12: bad checksum", 1);
  expect_skipped(good + sweep_partial_row(point(1), 3), ":13: index 1 appears twice", 1);
  SweepPoint far = point(1);
  far.index = 16;
  expect_skipped(good + sweep_partial_row(far, 3), ":13: index '16' outside the grid", 1);
  SweepPoint moved = point(2);
  moved.pose.position.x() += 0.05;
  expect_skipped(good + sweep_partial_row(moved, 3), ":13: pose of index 2 is not the grid's", 1);
  std::string digit = sweep_partial_row(point(2), 3);
  digit.replace(digit.find(",1,1,0,") + 7, 1, "9");  // a changed digit of f1
  expect_skipped(good + digit, ":13: bad checksum", 1);
  SweepPoint contradiction = point(2);
  contradiction.reachable = false;  // unreachable, with frequencies
  expect_skipped(good + sweep_partial_row(contradiction, 3), "unreachable pose with results", 1);
  const std::string row = sweep_partial_row(point(2), 3);
  expect_skipped(good + row.substr(0, row.size() / 2) + "\n" + sweep_partial_row(point(3), 3),
                 ":13: bad checksum", 2);  // a torn row, then a good one
}

TEST_F(SweepPartialTest, NonRegularAndOversizedFilesAreRefusedAtOnce) {
  const std::string link = (dir_ / "zero.partial.csv").string();
  fs::create_symlink("/dev/zero", link);
  EXPECT_THROW(read_sweep_partial(link, grid()), InputError);
  EXPECT_THROW(read_sweep_partial(dir_.string(), grid()), InputError);
  { SweepPartialWriter w(path_, header(), {point(1)}); }
  fs::resize_file(path_, sweep_partial_size_limit(grid(), 16) + 1);
  try {
    read_sweep_partial(path_, grid());
    ADD_FAILURE() << "an oversized file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more than a partial file"), std::string::npos)
        << e.what();
  }
}

TEST_F(SweepPartialTest, AHeaderFromAnotherInputGridOrOptionsIsRefusedNamingTheField) {
  const SweepPartialHeader h = header();
  auto refused = [&](SweepPartialHeader other, const std::string& field) {
    try {
      check_sweep_partial_header(path_, other, h);
      ADD_FAILURE() << "not refused: " << field;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(path_ + ": cannot resume: ", 0), 0u) << msg;
      EXPECT_NE(msg.find(field + " = "), std::string::npos) << msg;
    }
  };
  SweepPartialHeader o = h;
  o.input_sha256[5] = 'b';
  refused(o, "input_sha256");
  SweepGrid g = grid();
  g.rotations_z[1] = 0.25000000001;
  o = h;
  o.grid = sweep_grid_signature(g);
  EXPECT_NE(o.grid, h.grid);
  refused(o, "grid");
  o = h;
  o.modes = 4;
  refused(o, "modes");
  o = h;
  o.formulation = "seed";
  refused(o, "formulation");
  o = h;
  o.mass = "lumped";
  refused(o, "mass");
  o = h;
  o.beam = "timoshenko";
  refused(o, "beam");
  o = h;
  o.version = "0.0.1";
  refused(o, "pkmfe_version");
  o = h;
  o.parameters = "arm_length=0.5";
  refused(o, "parameters");
  o = h;
  o.input = "elsewhere/x.yaml";  // the same bytes under another path: fine
  EXPECT_NO_THROW(check_sweep_partial_header(path_, o, h));
}

TEST_F(SweepPartialTest, SigkillOfAWriterLeavesEveryCompletedRow) {
  { SweepPartialWriter w(path_, header(), {}); }
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // child: appends rows forever, reporting each completed append
    ::close(fds[0]);
    try {
      SweepPartialWriter w(path_, header(), {});
      for (int k = 0;; k = (k + 1) % 16) {
        w.append(point(k % 16));
        const char c = 1;
        if (::write(fds[1], &c, 1) != 1) ::_exit(3);
      }
    } catch (...) {
      ::_exit(2);
    }
  }
  ::close(fds[1]);
  int completed = 0;
  char c;
  while (completed < 40 && ::read(fds[0], &c, 1) == 1) ++completed;
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  while (::read(fds[0], &c, 1) == 1) ++completed;  // reported before the kill
  ::close(fds[0]);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_GE(completed, 40);
  // Count rows without the duplicate-index check: the child cycled over 16 indices.
  std::ifstream in(path_);
  std::string line;
  int rows = 0, header_lines = 0;
  bool tail = false;
  const std::string text = read_all();
  tail = !text.empty() && text.back() != '\n';
  while (std::getline(in, line))
    if (line.rfind("# ", 0) == 0 || line.rfind("index,", 0) == 0)
      ++header_lines;
    else if (!line.empty())
      ++rows;
  EXPECT_EQ(header_lines, 11);
  // Every reported append is in the file; at most one more row (written, not yet reported).
  EXPECT_GE(rows - (tail ? 1 : 0), completed);
  EXPECT_LE(rows, completed + 1);
}

}  // namespace
}  // namespace pkmfe
