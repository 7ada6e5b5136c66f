/// \file segment_load.cpp
/// Segment boundaries of a set of loads (see segment_load.hpp).
#include <algorithm>
#include <pkmfe/solver/detail/segment_load.hpp>

namespace pkmfe {
namespace detail {

std::vector<double> segment_bounds(const std::vector<TransientLoad>& loads, double t_end) {
  std::vector<double> b{0.0, t_end};
  for (const auto& l : loads) {
    const auto p = l.history.breakpoints(0.0, t_end);
    b.insert(b.end(), p.begin(), p.end());
  }
  std::sort(b.begin(), b.end());
  std::vector<double> u;
  for (double t : b)
    if (u.empty() || t - u.back() > 1e-12 * std::max(1.0, t_end)) u.push_back(t);
  u.back() = t_end;
  return u;
}

}  // namespace detail
}  // namespace pkmfe
