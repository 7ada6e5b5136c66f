/// Sweep writers: CSV round trip of the computed indices, JSON contents, SVG heat maps
/// well-formed with one rectangle per cell plus the colour bar, PNG heat maps read back with
/// libpng (cell colours from the colour map, grey for unreachable cells, marked singular cells).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/output/sweep_output.hpp>
#include <sstream>
#include <vector>

#include "io/output/png_read.hpp"

namespace pkmfe {
namespace {

namespace fs = std::filesystem;

/// A synthetic 3 x 2 x 2 sweep: unreachable, skipped, failed and singular cells included.
SweepResult synthetic() {
  SweepResult r;
  r.grid.x = {0.0, 0.2, 0.1};
  r.grid.y = {-0.1, 0.0, 0.1};
  r.grid.z = {-0.7, -0.6, 0.1};
  r.modes = 2;
  const int n = r.grid.size();
  r.points.resize(n);
  for (int i = 0; i < n; ++i) {
    SweepPoint& p = r.points[i];
    p.index = i;
    p.pose = r.grid.pose(i);
    p.reachable = true;
    p.status = Status::ok;
    p.frequencies_hz = Eigen::Vector2d(10.0 + i, 20.0 + i);
    p.kmin = 1e6 * (1 + i);
  }
  r.points[1].reachable = false;
  r.points[1].reason = "leg 2: \"out of reach\", beyond the arm";
  r.points[1].frequencies_hz.resize(0);
  r.points[1].kmin = std::nan("");
  r.points[4].singular = true;
  r.points[4].message = "singular stiffness: mechanism";
  r.points[7].skipped = true;
  r.points[7].frequencies_hz.resize(0);
  r.points[9].status = Status::failed;
  r.points[9].message = "modal: not converged";
  r.points[9].frequencies_hz.resize(0);
  r.computed = n - 1;
  return r;
}

/// Checks that every tag is closed in order; returns false on a mismatch.
bool well_formed(const std::string& xml, std::string& why) {
  std::vector<std::string> stack;
  std::size_t pos = 0;
  while ((pos = xml.find('<', pos)) != std::string::npos) {
    const std::size_t end = xml.find('>', pos);
    if (end == std::string::npos) {
      why = "unterminated tag";
      return false;
    }
    const std::string tag = xml.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    if (tag.empty()) {
      why = "empty tag";
      return false;
    }
    if (tag[0] == '?' || tag[0] == '!') continue;
    if (tag.find('<') != std::string::npos) {
      why = "'<' inside a tag";
      return false;
    }
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (stack.empty() || stack.back() != name) {
        why = "unexpected </" + name + ">";
        return false;
      }
      stack.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (tag.back() != '/') stack.push_back(name);
  }
  if (!stack.empty()) why = "unclosed <" + stack.back() + ">";
  return stack.empty();
}

int count_of(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

class SweepOutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pkmfe_sweep_" +
            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

TEST_F(SweepOutputTest, CsvRoundTripOfComputedIndices) {
  const SweepResult r = synthetic();
  const auto f = make_family("schonflies_4leg");
  const std::vector<std::string> paths = write_sweep(dir_.string(), "map", *f, r);
  ASSERT_EQ(paths.size(), 6u);  // csv, json, two z-slices as SVG and as PNG
  for (const auto& p : paths) EXPECT_TRUE(fs::exists(p)) << p;
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_NE(e.path().filename().string()[0], '.') << "temporary left: " << e.path();

  const std::set<int> idx = read_sweep_csv_indices(paths[0]);
  std::set<int> expected;
  for (const SweepPoint& p : r.points)
    if (!p.skipped) expected.insert(p.index);
  EXPECT_EQ(idx, expected);

  std::ifstream in(paths[0]);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header,
            "index,x,y,z,rot_z,reachable,singular,f1,f2,kmin,manipulability,condition_number,"
            "inverse_condition,dexterity,displacement_sensitivity,rotation_sensitivity,"
            "direct_distance,inverse_distance,constraint_distance,direct_singular,"
            "inverse_singular,constraint_singular,reason");
  const std::string csv = sweep_csv(r);
  EXPECT_NE(csv.find("\"leg 2: \"\"out of reach\"\", beyond the arm\""), std::string::npos);

  // Resume: the read-back set is a valid skip set.
  SweepOptions o;
  o.skip = idx;
  EXPECT_EQ(o.skip.size(), 11u);

  const fs::path bad = dir_ / "bad.csv";
  std::ofstream(bad) << "index,x,y,z,rot_z,reachable,singular,f1,kmin,reason\nabc,1\n";
  EXPECT_THROW(read_sweep_csv_indices(bad.string()), InputError);
  EXPECT_THROW(read_sweep_csv_indices((dir_ / "missing.csv").string()), InputError);
}

TEST_F(SweepOutputTest, JsonCarriesGridPointsAndGlobalIndices) {
  const SweepResult r = synthetic();
  const auto f = make_family("schonflies_4leg");
  const nlohmann::json j = nlohmann::json::parse(sweep_json(*f, r));
  EXPECT_EQ(j["family"], "schonflies_4leg");
  EXPECT_TRUE(j["parameters"].contains("home_z"));
  EXPECT_EQ(j["grid"]["x"]["count"], 3);
  EXPECT_EQ(j["points"].size(), r.points.size());
  EXPECT_TRUE(j["points"][1]["kmin"].is_null());
  EXPECT_FALSE(j["points"][1]["reachable"].get<bool>());
  EXPECT_NEAR(j["omega_1"].get<double>(), global_index_f1(r), 1e-12);
  EXPECT_NEAR(j["omega_k"].get<double>(), global_index_kmin(r), 1e-3);
}

TEST_F(SweepOutputTest, SvgIsWellFormedWithOneRectPerCellPlusTheColourBar) {
  const SweepResult r = synthetic();
  for (int iz = 0; iz < r.grid.nz(); ++iz) {
    const std::string svg = sweep_svg(r, iz);
    std::string why;
    EXPECT_TRUE(well_formed(svg, why)) << why;
    EXPECT_EQ(count_of(svg, "<rect"), r.grid.nx() * r.grid.ny() + sweep_svg_colour_bar_cells);
    EXPECT_NE(svg.find("x (m)"), std::string::npos);
    EXPECT_NE(svg.find("y (m)"), std::string::npos);
    EXPECT_NE(svg.find("Omega_1"), std::string::npos);
    if (iz == 0) {
      EXPECT_NE(svg.find("&quot;out of reach&quot;"), std::string::npos);
    }
  }
  EXPECT_NE(sweep_svg(r, 0).find("url(#hatch)"), std::string::npos);  // the singular cell
  EXPECT_THROW(sweep_svg(r, 2), InputError);
}

TEST(SweepColour, RampEndsAndMidpointAndClamping) {
  EXPECT_EQ(sweep_colour(0.0), (Rgb{49, 54, 149}));
  EXPECT_EQ(sweep_colour(0.5), (Rgb{120, 198, 121}));
  EXPECT_EQ(sweep_colour(1.0), (Rgb{215, 48, 39}));
  EXPECT_EQ(sweep_colour(-3.0), sweep_colour(0.0));
  EXPECT_EQ(sweep_colour(7.0), sweep_colour(1.0));
  EXPECT_EQ(sweep_colour(std::nan("")), sweep_colour(0.0));
  // The SVG uses the same map: its colour bar's first cell is the colour at t = 1/32.
  const Rgb c = sweep_colour(0.5 / sweep_svg_colour_bar_cells);
  char hex[8];
  std::snprintf(hex, sizeof hex, "#%02x%02x%02x", c.r, c.g, c.b);
  EXPECT_NE(sweep_svg(synthetic(), 0).find(hex), std::string::npos) << hex;
}

TEST_F(SweepOutputTest, PngHeatMapReadBackWithLibpngHasTheMapsColours) {
  const SweepResult r = synthetic();
  const auto f = make_family("schonflies_4leg");
  const std::vector<std::string> paths = write_sweep(dir_.string(), "map", *f, r, SweepImages::png);
  ASSERT_EQ(paths.size(), 4u);  // csv, json, two PNGs
  EXPECT_EQ(paths[2], (dir_ / "map_z0.png").string());
  EXPECT_FALSE(fs::exists(dir_ / "map_z0.svg"));
  const SweepGrid& g = r.grid;

  for (int iz = 0; iz < g.nz(); ++iz) {
    const test::PngImage img = test::read_png_file(paths[2 + iz]);
    ASSERT_TRUE(img.error.empty()) << img.error;
    const SweepPngLayout L = sweep_png_layout(r, iz);
    ASSERT_EQ(img.width, L.width);
    ASSERT_EQ(img.height, L.height);
    EXPECT_GE(L.cell, 8);
    // f1 range of the slice over its valid cells (singular ones included).
    double lo = 1e300, hi = -1e300;
    for (int iy = 0; iy < g.ny(); ++iy)
      for (int ix = 0; ix < g.nx(); ++ix) {
        const SweepPoint& p = r.points[g.index(ix, iy, iz, 0)];
        if (p.valid()) lo = std::min(lo, p.f1()), hi = std::max(hi, p.f1());
      }
    ASSERT_LT(lo, hi);
    for (int iy = 0; iy < g.ny(); ++iy)
      for (int ix = 0; ix < g.nx(); ++ix) {
        const SweepPoint& p = r.points[g.index(ix, iy, iz, 0)];
        const int x = L.cell_x(ix), y = L.cell_y(iy), h = L.cell / 2;
        const Rgb centre = img.at(x + h, y + h);
        if (p.valid() && p.singular) {
          EXPECT_EQ(img.at(x, y + h), (Rgb{0, 0, 0})) << "singular cell " << p.index;
          EXPECT_EQ(img.at(x + L.cell - 1, y + h), (Rgb{0, 0, 0})) << p.index;
          // Between the hatch lines (x + y = 6, 12, ... inside the cell): the cell colour.
          EXPECT_EQ(img.at(x + 2, y + 2), sweep_colour((p.f1() - lo) / (hi - lo))) << p.index;
          EXPECT_EQ(img.at(x + 3, y + 3), (Rgb{0, 0, 0})) << "hatching of " << p.index;
        } else if (p.valid()) {
          EXPECT_EQ(centre, sweep_colour((p.f1() - lo) / (hi - lo))) << "cell " << p.index;
          EXPECT_EQ(img.at(x, y), centre) << "cell " << p.index << " is uniform";
        } else if (!p.reachable) {
          EXPECT_EQ(centre, sweep_unreachable_colour) << "unreachable cell " << p.index;
        } else {
          EXPECT_EQ(centre, sweep_missing_colour) << "skipped/failed cell " << p.index;
        }
      }
    // y grows upwards: cell (0, 0) is the lowest row of cells.
    EXPECT_GT(L.cell_y(0), L.cell_y(1));
    // Colour bar: max at the top, min at the bottom.
    EXPECT_EQ(img.at(L.bar_x + L.bar_w / 2, L.top), sweep_colour(1.0 - 0.5 / L.plot_h));
    EXPECT_EQ(img.at(L.bar_x + L.bar_w / 2, L.top + L.plot_h - 1), sweep_colour(0.5 / L.plot_h));
    // Text: the title above the cells, the bar labels right of the bar, tick values below.
    auto dark_in = [&img](int x0, int y0, int x1, int y1) {
      int n = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
          if (img.at(x, y) == Rgb{0, 0, 0}) ++n;
      return n;
    };
    EXPECT_GT(dark_in(0, 0, L.width, 30), 50) << "title";
    EXPECT_GT(dark_in(L.bar_x + L.bar_w + 2, L.top, L.width, L.top + 20), 20) << "max label";
    EXPECT_GT(dark_in(L.left, L.top + L.plot_h + 2, L.left + L.plot_w, L.height), 50) << "x axis";
  }
  // The canvas is what was written.
  const test::PngImage img0 = test::read_png_file(paths[2]);
  EXPECT_EQ(img0.rgb, sweep_png(r, 0).data());
  EXPECT_THROW(sweep_png(r, 2), InputError);
  EXPECT_THROW(sweep_png_layout(r, 0, 1), InputError);

  // SVG only: no PNG.
  const fs::path svg_dir = dir_ / "svg";
  EXPECT_EQ(write_sweep(svg_dir.string(), "map", *f, r, SweepImages::svg).size(), 4u);
  EXPECT_TRUE(fs::exists(svg_dir / "map_z1.svg"));
  EXPECT_FALSE(fs::exists(svg_dir / "map_z1.png"));
}

TEST(SweepPng, TickLabelsDoNotShowRoundOffNextToZero) {
  // -0.15 + 3 x 0.05 = 2.8e-17: the middle tick must read "0".
  SweepResult r;
  r.grid.x = {-0.15, 0.15, 0.05};
  r.modes = 1;
  ASSERT_NE(r.grid.x.value(3), 0.0);
  r.points.resize(r.grid.size());
  for (int i = 0; i < r.grid.size(); ++i) r.points[i].index = i;
  const std::string svg = sweep_svg(r, 0);
  EXPECT_EQ(svg.find("e-17"), std::string::npos);
  EXPECT_NE(svg.find(">0</text>"), std::string::npos);
}

}  // namespace
}  // namespace pkmfe

namespace pkmfe {
namespace {

/// synthetic() with kinematic indices: 1/kappa = 0.1 (1 + index), point 5 direct-singular.
SweepResult with_kinematics() {
  SweepResult r = synthetic();
  r.kinematic_reference.status = Status::ok;
  r.kinematic_reference.length = 0.1;
  for (SweepPoint& p : r.points) {
    if (!p.reachable || p.skipped) continue;
    p.kinematics.inverse_condition = 0.05 * (1 + p.index);
    p.kinematics.condition_number = 1.0 / p.kinematics.inverse_condition;
    p.kinematics.dexterity = 0.5;
  }
  r.points[5].kinematics.direct_singular = true;
  return r;
}

TEST_F(SweepOutputTest, DexterityMapsShowOneOverKappaAndTheGdi) {
  const SweepResult r = with_kinematics();
  const SweepMapField F = sweep_dexterity_field(r);
  double sum = 0.0;
  int n = 0;
  for (const SweepPoint& p : r.points)
    if (p.valid()) sum += p.kinematics.inverse_condition, ++n;
  EXPECT_NEAR(F.global_value, sum / n, 1e-15);  // GDI: equal cells, the plain mean
  const std::string svg = sweep_svg(r, F, 0);
  std::string why;
  EXPECT_TRUE(well_formed(svg, why)) << why;
  EXPECT_EQ(count_of(svg, "<rect"), r.grid.nx() * r.grid.ny() + sweep_svg_colour_bar_cells);
  EXPECT_NE(svg.find("1/kappa (-) at z = -0.7 m, GDI = "), std::string::npos);
  EXPECT_EQ(svg.find("Hz"), std::string::npos);
  EXPECT_NE(svg.find("1/kappa = 0.3 (singular)"), std::string::npos);  // point 5, hatched
  EXPECT_NE(svg.find("url(#hatch)"), std::string::npos);
  // Written next to the f1 maps only when the sweep has kinematic indices.
  const auto with =
      write_sweep((dir_ / "with").string(), "s", *make_family("stewart_6ups"), r, SweepImages::svg);
  const auto without = write_sweep((dir_ / "without").string(), "s", *make_family("stewart_6ups"),
                                   synthetic(), SweepImages::svg);
  EXPECT_EQ(with.size(), without.size() + static_cast<std::size_t>(r.grid.nz()));
  EXPECT_TRUE(fs::exists(dir_ / "with" / "s_dexterity_z1.svg"));
  EXPECT_FALSE(fs::exists(dir_ / "without" / "s_dexterity_z1.svg"));
  const nlohmann::json j = nlohmann::json::parse(sweep_json(*make_family("stewart_6ups"), r));
  EXPECT_NEAR(j["kinematics"]["gdi"].get<double>(), F.global_value, 1e-15);
  EXPECT_EQ(j["kinematics"]["direct_singular"], 1);
  EXPECT_EQ(j["kinematics"]["indices"]["condition_number"]["worst"].get<double>(),
            1.0 / 0.05);  // the largest kappa, point 0
  EXPECT_FALSE(nlohmann::json::parse(
                   sweep_json(*make_family("stewart_6ups"), synthetic()))["kinematics"]["available"]
                   .get<bool>());
}

}  // namespace
}  // namespace pkmfe
