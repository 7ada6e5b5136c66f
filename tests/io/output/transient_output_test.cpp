/// The transient files (io/output/transient_output.hpp) from a hand-made report: the CSV's header and
/// numbers, the SVG's structure (three curves, ticks, labels, legend; long histories decimated).
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/io/output/transient_output.hpp>
#include <sstream>
#include <string>

namespace pkmfe {
namespace {

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

/// A sine in uz at 1 Hz, a cosine in ux, uy zero, over `n` samples of 1 s.
TransientReport report(int n) {
  TransientReport r;
  r.method = "modal";
  r.t_end = 1.0;
  r.dt_out = 1.0 / (n - 1);
  TransientReport::Output tip, plat;
  tip.name = "tip";
  plat.name = "plat,form";
  plat.body = true;
  for (int i = 0; i < n; ++i) {
    const double t = i * r.dt_out;
    r.time_s.push_back(t);
    Vec6 u = Vec6::Zero();
    u(0) = 1e-3 * std::cos(2 * M_PI * t);
    u(2) = -2e-3 * std::sin(2 * M_PI * t);
    tip.displacement.push_back(u);
    tip.velocity.push_back(Vec6::Zero());
    plat.displacement.push_back(0.5 * u);
    plat.velocity.push_back(Vec6::Zero());
    r.kinetic.push_back(t);
    r.strain.push_back(2 * t);
  }
  r.outputs = {tip, plat};
  return r;
}

TEST(TransientOutputTest, CsvHeaderAndRows) {
  const TransientReport r = report(11);
  const std::string csv = transient_csv(r);
  std::istringstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header,
            "t,tip_ux,tip_uy,tip_uz,tip_rx,tip_ry,tip_rz,\"plat,form_ux\",\"plat,form_uy\","
            "\"plat,form_uz\",\"plat,form_rx\",\"plat,form_ry\",\"plat,form_rz\",kinetic,strain");
  EXPECT_EQ(count(csv, "\n"), 12);
  std::string row;
  for (int i = 0; i <= 5; ++i) std::getline(in, row);  // t = 0.5
  double v[15];
  char comma;
  std::istringstream fields(row);
  for (int k = 0; k < 15; ++k) {
    fields >> v[k];
    if (k < 14) fields >> comma;
  }
  EXPECT_DOUBLE_EQ(v[0], 0.5);
  EXPECT_DOUBLE_EQ(v[1], r.outputs[0].displacement[5](0));  // 17 digits: exact
  EXPECT_DOUBLE_EQ(v[3], r.outputs[0].displacement[5](2));
  EXPECT_DOUBLE_EQ(v[9], r.outputs[1].displacement[5](2));
  EXPECT_DOUBLE_EQ(v[13], 0.5);
  EXPECT_DOUBLE_EQ(v[14], 1.0);
}

TEST(TransientOutputTest, SvgHasCurvesTicksLabelsAndLegend) {
  const TransientReport r = report(201);
  const std::string svg = transient_svg(r, 0, "beam & <tip>");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_EQ(count(svg, "<polyline"), 3);
  for (const char* c : {"class=\"ux\"", "class=\"uy\"", "class=\"uz\""})
    EXPECT_EQ(count(svg, c), 1) << c;
  EXPECT_NE(svg.find(">t (s)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">displacement (m)</text>"), std::string::npos);
  EXPECT_NE(svg.find("beam &amp; &lt;tip&gt;"), std::string::npos);  // escaped title
  EXPECT_NE(svg.find(">ux</text>"), std::string::npos);              // legend
  EXPECT_NE(svg.find(">0.5</text>"), std::string::npos);             // a time tick
  EXPECT_NE(svg.find(">-0.002</text>"), std::string::npos);          // a displacement tick
  // 201 samples: every one is drawn.
  const auto p = svg.find("class=\"uz\"");
  const auto q = svg.find("points=\"", p) + 8;
  const std::string pts = svg.substr(q, svg.find('"', q) - q);
  EXPECT_EQ(count(pts, ","), 201);
}

TEST(TransientOutputTest, LongHistoriesAreDecimatedToTheirEnvelope) {
  const TransientReport r = report(100001);
  const std::string svg = transient_svg(r, 0, "long");
  const auto p = svg.find("class=\"uz\"");
  const auto q = svg.find("points=\"", p) + 8;
  const std::string pts = svg.substr(q, svg.find('"', q) - q);
  const int points = count(pts, ",");
  EXPECT_LE(points, 2 * 560);  // two per pixel column of the 560-pixel plot area
  EXPECT_GE(points, 560);
  EXPECT_LT(svg.size(), 200000u);
}

TEST(TransientOutputTest, PngPlot) {
  const std::string png = transient_png(report(201), 0, "tip");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // IHDR: 760 x 440.
  EXPECT_EQ(static_cast<unsigned char>(png[18]), 760 >> 8);
  EXPECT_EQ(static_cast<unsigned char>(png[19]), 760 & 0xff);
  EXPECT_EQ(static_cast<unsigned char>(png[22]), 440 >> 8);
  EXPECT_EQ(static_cast<unsigned char>(png[23]), 440 & 0xff);
}

TEST(TransientOutputTest, FileSafeNames) {
  EXPECT_EQ(file_safe_name("beam.10"), "beam_10");
  EXPECT_EQ(file_safe_name("a/b c"), "a_b_c");
}

}  // namespace
}  // namespace pkmfe
