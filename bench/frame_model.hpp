#pragma once
/// \file frame_model.hpp
/// Generator of a 3D rigid-jointed steel space frame for the benchmarks (bench/, not installed).
///
/// A lattice of nx x ny x nz cells of 1 m: columns along z at every grid point, beams along x and
/// y at every floor above the base, and diagonal braces in about a quarter of the vertical panels
/// (x-z and y-z planes), chosen and oriented by a fixed hash of the panel so that the frame is
/// neither regular nor symmetric (no repeated eigenvalues by construction) yet reproducible. The
/// base nodes (z = 0) are clamped. Members are split into a few elements (columns and beams 2,
/// braces 3), so element lengths are 0.47-0.5 m: the size is scaled by adding members, never by
/// refining one member (the condition number of an Euler beam grows like (member length / element
/// length)^4).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <pkmfe/models/model.hpp>
#include <string>

namespace pkmfe::bench {

struct FrameSpec {
  int nx = 1, ny = 1, nz = 1;  ///< cells along x, y, z (1 m each)
  int member_elements = 2;     ///< elements per column / beam
  int brace_elements = 3;      ///< elements per diagonal brace
};

namespace detail {

/// splitmix64 of the panel coordinates: a platform-independent, reproducible pseudo-random bit
/// source.
inline std::uint64_t panel_hash(int i, int j, int k, int face) {
  std::uint64_t z = (static_cast<std::uint64_t>(i) * 73856093u) ^
                    (static_cast<std::uint64_t>(j) * 19349663u) ^
                    (static_cast<std::uint64_t>(k) * 83492791u) ^
                    (static_cast<std::uint64_t>(face) * 2654435761u);
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/// Calls f(i, j, k, face, rising) for every braced vertical panel: face 0 is the x-z panel
/// between grid points (i, j, k) and (i + 1, j, k + 1), face 1 the y-z panel between (i, j, k)
/// and (i, j + 1, k + 1); `rising` picks which of its two diagonals is the brace.
template <class F>
void for_each_brace(const FrameSpec& s, F&& f) {
  for (int k = 0; k < s.nz; ++k) {
    for (int j = 0; j <= s.ny; ++j)
      for (int i = 0; i < s.nx; ++i) {
        const std::uint64_t h = panel_hash(i, j, k, 0);
        if (h % 4 == 0) f(i, j, k, 0, ((h >> 8) & 1u) != 0);
      }
    for (int j = 0; j < s.ny; ++j)
      for (int i = 0; i <= s.nx; ++i) {
        const std::uint64_t h = panel_hash(i, j, k, 1);
        if (h % 4 == 0) f(i, j, k, 1, ((h >> 8) & 1u) != 0);
      }
  }
}

}  // namespace detail

/// Number of diagonal braces of the frame.
inline long long frame_braces(const FrameSpec& s) {
  long long n = 0;
  detail::for_each_brace(s, [&n](int, int, int, int, bool) { ++n; });
  return n;
}

/// Number of beam elements of the frame, without building it.
inline long long frame_elements(const FrameSpec& s) {
  const long long nx = s.nx, ny = s.ny, nz = s.nz;
  const long long straight = (nx + 1) * (ny + 1) * nz + nx * (ny + 1) * nz + (nx + 1) * ny * nz;
  return straight * s.member_elements + frame_braces(s) * s.brace_elements;
}

/// Shapes of the lattice: `block` grows in all three directions (nx = ny ~ nz, the separators
/// of the graph grow like N^(2/3)), `bar` has a fixed cross-section of 3 x 2 cells and grows in
/// length only (bounded separators).
enum class FrameShape { block = 0, bar = 1 };

inline const char* shape_name(FrameShape shape) {
  return shape == FrameShape::block ? "block" : "bar";
}

/// The spec of the given shape whose element count is closest to `target`.
inline FrameSpec frame_for_elements(long long target, FrameShape shape) {
  FrameSpec best;
  long long best_err = -1;
  auto consider = [&](int nx, int ny, int nz) {
    FrameSpec s;
    s.nx = nx;
    s.ny = ny;
    s.nz = nz;
    const long long err = std::llabs(frame_elements(s) - target);
    if (best_err < 0 || err < best_err) {
      best = s;
      best_err = err;
    }
  };
  if (shape == FrameShape::block) {
    const int guess = std::max(1, static_cast<int>(std::cbrt(static_cast<double>(target) / 7.5)));
    for (int n = std::max(1, guess - 2); n <= guess + 2; ++n)
      for (int ny = std::max(1, n - 1); ny <= n; ++ny)
        for (int nz = std::max(1, n - 1); nz <= n + 1; ++nz) consider(n, ny, nz);
  } else {
    // Elements grow about linearly with nx: start from the slope and search around it.
    const long long one = frame_elements(FrameSpec{1, 3, 2, 2, 3});
    const long long slope = std::max(1LL, frame_elements(FrameSpec{11, 3, 2, 2, 3}) - one) / 10;
    const int guess = static_cast<int>(std::max(1LL, (target - one) / slope + 1));
    const int span = std::max(3, guess / 20);
    for (int nx = std::max(1, guess - span); nx <= guess + span; ++nx) consider(nx, 3, 2);
  }
  return best;
}

/// Steel, E = 210 GPa, nu = 0.3, rho = 7850 kg/m^3.
inline Material frame_steel() { return Material::from_nu(210e9, 0.3, 7850.0); }

/// Builds the frame: grid node (i, j, k) at (i, j, k) m, named "n<i>_<j>_<k>"; columns "c...",
/// beams "bx..." / "by...", braces "d...". Sections: columns tube 120 x 6 mm, beams tube
/// 100 x 5 mm, braces tube 60 x 4 mm.
inline Model make_frame(const FrameSpec& s) {
  Model model;
  model.name =
      "frame_" + std::to_string(s.nx) + "x" + std::to_string(s.ny) + "x" + std::to_string(s.nz);
  const Material steel = frame_steel();
  const Section column = Section::tube(0.12, 0.006);
  const Section beam = Section::tube(0.10, 0.005);
  const Section brace = Section::tube(0.06, 0.004);
  auto id = [&s](int i, int j, int k) { return (k * (s.ny + 1) + j) * (s.nx + 1) + i; };
  auto tag = [](int i, int j, int k) {
    return std::to_string(i) + "_" + std::to_string(j) + "_" + std::to_string(k);
  };
  // Grid nodes first, so that grid node (i, j, k) has index id(i, j, k).
  for (int k = 0; k <= s.nz; ++k)
    for (int j = 0; j <= s.ny; ++j)
      for (int i = 0; i <= s.nx; ++i) model.add_node("n" + tag(i, j, k), Vec3(i, j, k));
  for (int k = 0; k < s.nz; ++k)
    for (int j = 0; j <= s.ny; ++j)
      for (int i = 0; i <= s.nx; ++i)
        model.add_beam("c" + tag(i, j, k), id(i, j, k), id(i, j, k + 1), column, steel,
                       s.member_elements);
  for (int k = 1; k <= s.nz; ++k) {
    for (int j = 0; j <= s.ny; ++j)
      for (int i = 0; i < s.nx; ++i)
        model.add_beam("bx" + tag(i, j, k), id(i, j, k), id(i + 1, j, k), beam, steel,
                       s.member_elements);
    for (int j = 0; j < s.ny; ++j)
      for (int i = 0; i <= s.nx; ++i)
        model.add_beam("by" + tag(i, j, k), id(i, j, k), id(i, j + 1, k), beam, steel,
                       s.member_elements);
  }
  detail::for_each_brace(s, [&](int i, int j, int k, int face, bool rising) {
    const int di = face == 0 ? 1 : 0, dj = face == 0 ? 0 : 1;
    const int a = rising ? id(i, j, k) : id(i + di, j + dj, k);
    const int b = rising ? id(i + di, j + dj, k + 1) : id(i, j, k + 1);
    model.add_beam("d" + std::to_string(face) + "_" + tag(i, j, k), a, b, brace, steel,
                   s.brace_elements);
  });
  const std::array<bool, 6> clamped{true, true, true, true, true, true};
  for (int j = 0; j <= s.ny; ++j)
    for (int i = 0; i <= s.nx; ++i) model.add_support(id(i, j, 0), clamped);
  return model;
}

}  // namespace pkmfe::bench
