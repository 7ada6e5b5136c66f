#pragma once
/// \file png.hpp
/// A small RGB raster for result images: filled rectangles, lines, text in an embedded 5 x 7
/// bitmap font (with 2 rows of descenders) (digits, letters and . , - + = : / _ ( ) [ ] % ' * ?),
/// and PNG output through libpng, written atomically (temporary file + rename, io/output/output.hpp).
#include <cstdint>
#include <string>
#include <vector>

namespace pkmfe {

/// An 8-bit sRGB colour.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
  bool operator!=(const Rgb& o) const { return !(*this == o); }
};

/// Width and height (descenders included) of a glyph of the embedded font at scale 1
/// (pixels); characters advance by kGlyphWidth + 1 (times the scale).
inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 9;

/// A width x height RGB image, origin at the top left, x to the right, y down. Drawing outside
/// the image is clipped.
class Canvas {
 public:
  /// Throws InputError for a size outside 1..16384.
  Canvas(int width, int height, Rgb background = Rgb{255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  /// Colour of pixel (x, y); throws InputError outside the image.
  Rgb pixel(int x, int y) const;
  void set(int x, int y, Rgb c);

  /// Fills the w x h rectangle with top-left corner (x, y).
  void fill_rect(int x, int y, int w, int h, Rgb c);
  /// The outline of that rectangle, `thickness` pixels inwards.
  void outline_rect(int x, int y, int w, int h, Rgb c, int thickness = 1);
  /// A one-pixel line from (x0, y0) to (x1, y1), both included (Bresenham).
  void line(int x0, int y0, int x1, int y1, Rgb c);
  /// Draws `text` with its top-left corner at (x, y), each font pixel a scale x scale square.
  /// Characters without a glyph are drawn as '?'; ' ' is blank.
  void text(int x, int y, const std::string& text, Rgb c, int scale = 1);
  /// Width and height in pixels of text() output.
  static int text_width(const std::string& text, int scale = 1);
  static int text_height(int scale = 1) { return kGlyphHeight * scale; }

  /// Row-major RGB bytes, 3 per pixel.
  const std::vector<std::uint8_t>& data() const { return data_; }

 private:
  int width_, height_;
  std::vector<std::uint8_t> data_;
};

/// True if the embedded font has a glyph for c (' ' included).
bool font_has_glyph(char c);

/// PNG bytes (8-bit RGB, no interlace) of the canvas. Throws InputError if libpng fails.
std::string encode_png(const Canvas& canvas);
/// Writes encode_png() to path atomically. Throws InputError("PATH: cannot write: ...").
void write_png(const std::string& path, const Canvas& canvas);

}  // namespace pkmfe
