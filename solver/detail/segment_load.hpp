#pragma once
/// \file segment_load.hpp
/// The loads of a transient analysis as the integrators see them (private): f(t) = F g(t) over
/// the reduced unknowns, with every history's factor linear inside a segment between two
/// consecutive breakpoints (its one-sided limits there), or harmonic.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <pkmfe/elements/types.hpp>
#include <pkmfe/models/load_history.hpp>
#include <vector>

namespace pkmfe {
namespace detail {

constexpr double kPi = 3.14159265358979323846;

/// Loads over the reduced unknowns, f(t) = F g(t): F is n x L (one column per load pattern,
/// N and N m), g the L history factors; set_segment() fixes the segment that g(t) follows.
class SegmentLoad {
 public:
  SegmentLoad(MatX F, std::vector<LoadHistory> h) : F_(std::move(F)), h_(std::move(h)) {
    const int L = static_cast<int>(h_.size());
    ga_ = VecX::Zero(L);
    slope_ = VecX::Zero(L);
    g_ = VecX::Zero(L);
  }
  int n() const { return static_cast<int>(F_.rows()); }
  const MatX& F() const { return F_; }
  /// Makes [a, b] (s) the current segment: the factors' values at a and their slopes inside.
  void set_segment(double a, double b) {
    a_ = a;
    b_ = b;
    const double m = 0.5 * (a + b);
    for (std::size_t i = 0; i < h_.size(); ++i) {
      const double ga = h_[i].value(a);
      ga_(i) = ga;
      slope_(i) = b > a ? 2.0 * (h_[i].value(m) - ga) / (b - a) : 0.0;
    }
  }
  /// Factors g(t) in the current segment (t clamped to it).
  const VecX& g(double t) {
    t = std::min(std::max(t, a_), b_);
    for (std::size_t i = 0; i < h_.size(); ++i) {
      const LoadHistory& h = h_[i];
      if (h.kind == LoadHistory::Kind::harmonic)
        g_(i) = a_ >= h.t0 ? std::sin(2.0 * kPi * h.frequency_hz * (t - h.t0) + h.phase) : 0.0;
      else
        g_(i) = ga_(i) + (t - a_) * slope_(i);
    }
    return g_;
  }
  /// dg/dt (1/s) in the current segment.
  VecX dg(double t) const {
    VecX d = slope_;
    t = std::min(std::max(t, a_), b_);
    for (std::size_t i = 0; i < h_.size(); ++i) {
      const LoadHistory& h = h_[i];
      if (h.kind == LoadHistory::Kind::harmonic)
        d(i) = a_ >= h.t0 ? 2.0 * kPi * h.frequency_hz *
                                std::cos(2.0 * kPi * h.frequency_hz * (t - h.t0) + h.phase)
                          : 0.0;
    }
    return d;
  }
  /// out = f(t) (size n).
  void f(double t, Eigen::Ref<VecX> out) {
    if (F_.cols() == 0) {
      out.setZero();
      return;
    }
    out.noalias() = F_ * g(t);
  }
  bool has_harmonic() const {
    for (const auto& h : h_)
      if (h.kind == LoadHistory::Kind::harmonic) return true;
    return false;
  }
  double max_harmonic_hz() const {
    double f = 0.0;
    for (const auto& h : h_)
      if (h.kind == LoadHistory::Kind::harmonic) f = std::max(f, h.frequency_hz);
    return f;
  }

 private:
  MatX F_;
  std::vector<LoadHistory> h_;
  double a_ = 0.0, b_ = 0.0;
  VecX ga_, slope_, g_;
};

/// Segment boundaries of the loads over [0, t_end]: 0, every breakpoint, t_end (sorted,
/// unique).
std::vector<double> segment_bounds(const std::vector<TransientLoad>& loads, double t_end);

}  // namespace detail
}  // namespace pkmfe
