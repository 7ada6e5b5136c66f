#pragma once
/// \file recorder.hpp
/// Output bookkeeping of the transient integrators (private): the output times and what is
/// recorded at each of them.
#include <pkmfe/elements/types.hpp>
#include <pkmfe/solver/transient.hpp>
#include <vector>

namespace pkmfe {
namespace detail {

/// Output bookkeeping shared by the methods: records at each output time the chosen full
/// unknowns x = T z, the energies and (every k-th time) the whole x into a TransientResult
/// sized for n_out output times. The matrices can change between outputs (set_matrices) when
/// the configuration moves; they are referenced, not copied.
struct Recorder {
  const TransientOptions& o;
  TransientResult& r;
  const SparseMat* T = nullptr;
  const SparseMat* K = nullptr;
  const SparseMat* M = nullptr;
  SparseMat Trec;  // record rows of T
  int count = 0;   ///< output times recorded so far
  double t_end = 0.0;

  Recorder(const TransientOptions& o_, TransientResult& r_, int n_out);

  /// T (full x reduced), K and M (reduced) from now on.
  void set_matrices(const SparseMat& T_, const SparseMat& K_, const SparseMat& M_);

  /// Records the reduced state (z, v) and the load f (reduced) at output time t (s); ignored
  /// once every output time is recorded.
  void record(double t, const VecX& z, const VecX& v, const VecX& f);

  /// Index of the first recorded output time whose values are not all finite; -1 if none.
  int first_non_finite() const;
};

/// Output times 0, dt_out, ..., t_end (s).
std::vector<double> output_times(double t_end, double dt_out);

}  // namespace detail
}  // namespace pkmfe
