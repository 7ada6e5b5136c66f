/// The raster module: drawing primitives, the embedded font (every glyph present and distinct),
/// and PNG files read back with libpng itself, pixel for pixel.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/output/png.hpp>
#include <set>
#include <string>

#include "io/output/png_read.hpp"

namespace pkmfe {
namespace {

namespace fs = std::filesystem;

constexpr Rgb kWhite{255, 255, 255}, kRed{200, 10, 20}, kBlue{10, 20, 200};

int count_colour(const Canvas& c, Rgb col, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (c.pixel(x, y) == col) ++n;
  return n;
}

TEST(Canvas, RectanglesAndLinesAreClippedAndExact) {
  Canvas c(20, 10);
  EXPECT_EQ(c.pixel(0, 0), kWhite);
  c.fill_rect(2, 3, 4, 5, kRed);  // x 2..5, y 3..7
  EXPECT_EQ(count_colour(c, kRed, 0, 0, 20, 10), 20);
  EXPECT_EQ(c.pixel(2, 3), kRed);
  EXPECT_EQ(c.pixel(5, 7), kRed);
  EXPECT_EQ(c.pixel(6, 7), kWhite);
  EXPECT_EQ(c.pixel(5, 8), kWhite);
  c.fill_rect(18, 8, 10, 10, kBlue);  // clipped to 2 x 2
  EXPECT_EQ(count_colour(c, kBlue, 0, 0, 20, 10), 4);
  Canvas d(10, 10);
  d.line(0, 0, 9, 9, kRed);  // the diagonal, both ends
  for (int i = 0; i < 10; ++i) EXPECT_EQ(d.pixel(i, i), kRed);
  EXPECT_EQ(count_colour(d, kRed, 0, 0, 10, 10), 10);
  d.line(9, 0, 0, 0, kBlue);
  EXPECT_EQ(count_colour(d, kBlue, 0, 0, 10, 1), 10);
  Canvas e(10, 10);
  e.outline_rect(1, 1, 8, 8, kRed, 2);
  EXPECT_EQ(e.pixel(1, 1), kRed);
  EXPECT_EQ(e.pixel(2, 5), kRed);
  EXPECT_EQ(e.pixel(3, 5), kWhite);
  EXPECT_EQ(count_colour(e, kRed, 0, 0, 10, 10), 64 - 16);
  EXPECT_THROW(c.pixel(20, 0), InputError);
  EXPECT_THROW(Canvas(0, 5), InputError);
}

TEST(Canvas, EveryGlyphIsPresentDistinctAndInsideItsBox) {
  const std::string chars =
      "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz.,-+=:/_()[]%'*?";
  std::set<std::vector<std::uint8_t>> seen;
  for (char ch : chars) {
    EXPECT_TRUE(font_has_glyph(ch)) << ch;
    const int s = 2;
    Canvas c(Canvas::text_width("x", s) + 4, Canvas::text_height(s) + 4);
    c.text(2, 2, std::string(1, ch), kRed, s);
    const int inside = count_colour(c, kRed, 2, 2, 2 + kGlyphWidth * s, 2 + kGlyphHeight * s);
    EXPECT_GT(inside, 0) << ch;
    EXPECT_EQ(count_colour(c, kRed, 0, 0, c.width(), c.height()), inside) << ch;
    EXPECT_EQ(inside % (s * s), 0) << ch;
    EXPECT_TRUE(seen.insert(c.data()).second) << "glyph '" << ch << "' duplicates another";
  }
  EXPECT_TRUE(font_has_glyph(' '));
  EXPECT_FALSE(font_has_glyph('~'));
  // Unknown characters are drawn as '?'.
  Canvas q(20, 20), t(20, 20);
  q.text(0, 0, "?", kRed);
  t.text(0, 0, "~", kRed);
  EXPECT_EQ(q.data(), t.data());
  EXPECT_EQ(Canvas::text_width("ab", 1), 11);
  EXPECT_EQ(Canvas::text_width("", 3), 0);
  // Text advances: "11" is two copies of "1", 6 px apart at scale 1.
  Canvas one(20, 10), two(20, 10);
  one.text(0, 0, "1", kRed);
  one.text(6, 0, "1", kRed);
  two.text(0, 0, "11", kRed);
  EXPECT_EQ(one.data(), two.data());
}

class PngFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pkmfe_png_" +
            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

TEST_F(PngFileTest, WrittenPngReadsBackWithLibpngPixelForPixel) {
  Canvas c(37, 23, Rgb{1, 2, 3});
  c.fill_rect(5, 5, 10, 7, kRed);
  c.line(0, 22, 36, 0, kBlue);
  c.text(3, 12, "f1 = 2.5 Hz", Rgb{0, 0, 0});
  for (int x = 0; x < 37; ++x) c.set(x, 0, Rgb{static_cast<std::uint8_t>(7 * x), 128, 255});
  const std::string path = (dir_ / "a.png").string();
  write_png(path, c);
  const test::PngImage img = test::read_png_file(path);
  ASSERT_TRUE(img.error.empty()) << img.error;
  ASSERT_EQ(img.width, 37);
  ASSERT_EQ(img.height, 23);
  EXPECT_EQ(img.rgb, c.data());
  EXPECT_EQ(img.at(6, 6), kRed);
  EXPECT_EQ(img.at(36, 22), (Rgb{1, 2, 3}));
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string(), "a.png") << "temporary left behind";
  // Replaced atomically by a second write.
  write_png(path, Canvas(4, 4, kBlue));
  const test::PngImage img2 = test::read_png_file(path);
  ASSERT_TRUE(img2.error.empty()) << img2.error;
  EXPECT_EQ(img2.width, 4);
  EXPECT_EQ(img2.at(3, 3), kBlue);
  // An unwritable path names the file.
  const std::string bad = (dir_ / "missing" / "b.png").string();
  try {
    write_png(bad, c);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pkmfe
