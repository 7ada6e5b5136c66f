/// \file recorder.cpp
/// Output bookkeeping of the transient integrators (see recorder.hpp).
#include <algorithm>
#include <cmath>
#include <pkmfe/solver/detail/recorder.hpp>

namespace pkmfe {
namespace detail {

Recorder::Recorder(const TransientOptions& o_, TransientResult& r_, int n_out)
    : o(o_), r(r_), t_end(o_.t_end) {
  const int nr = static_cast<int>(o.record.size());
  r.time.resize(n_out);
  r.recorded.resize(nr, n_out);
  r.recorded_velocity.resize(nr, n_out);
  r.kinetic.resize(n_out);
  r.strain.resize(n_out);
  r.load_power.resize(n_out);
}

void Recorder::set_matrices(const SparseMat& T_, const SparseMat& K_, const SparseMat& M_) {
  T = &T_;
  K = &K_;
  M = &M_;
  const int nr = static_cast<int>(o.record.size());
  std::vector<Eigen::Triplet<double>> trip;
  std::vector<std::vector<int>> rows_of(T_.rows());
  for (int i = 0; i < nr; ++i) rows_of[o.record[i]].push_back(i);
  for (int c = 0; c < T_.outerSize(); ++c)
    for (SparseMat::InnerIterator it(T_, c); it; ++it)
      for (int i : rows_of[it.row()]) trip.emplace_back(i, c, it.value());
  Trec.resize(nr, T_.cols());
  Trec.setFromTriplets(trip.begin(), trip.end());
}

void Recorder::record(double t, const VecX& z, const VecX& v, const VecX& f) {
  if (count >= r.time.size()) return;
  const int k = count++;
  r.time(k) = t;
  r.recorded.col(k) = Trec * z;
  r.recorded_velocity.col(k) = Trec * v;
  r.kinetic(k) = 0.5 * v.dot(*M * v);
  r.strain(k) = 0.5 * z.dot(*K * z);
  r.load_power(k) = f.dot(v);
  if (o.snapshot_every > 0 && k % o.snapshot_every == 0) {
    r.snapshots.push_back(*T * z);
    const int ns = static_cast<int>(r.snapshot_time.size());
    r.snapshot_time.conservativeResize(ns + 1);
    r.snapshot_time(ns) = t;
  }
  if (o.progress) o.progress(t, t_end);
}

int Recorder::first_non_finite() const {
  for (int k = 0; k < count; ++k)
    if (!r.recorded.col(k).allFinite() || !r.recorded_velocity.col(k).allFinite() ||
        !std::isfinite(r.kinetic(k)) || !std::isfinite(r.strain(k)) ||
        !std::isfinite(r.load_power(k)))
      return k;
  return -1;
}

std::vector<double> output_times(double t_end, double dt_out) {
  std::vector<double> t;
  const long steps = static_cast<long>(std::floor(t_end / dt_out + 1e-9));
  for (long k = 0; k <= steps; ++k) t.push_back(std::min(t_end, k * dt_out));
  if (t_end - t.back() > 1e-9 * dt_out) t.push_back(t_end);
  return t;
}

}  // namespace detail
}  // namespace pkmfe
