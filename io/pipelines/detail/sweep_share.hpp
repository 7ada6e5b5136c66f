#pragma once
/// \file sweep_share.hpp
/// How the processes of `mpirun -np N pkmfe sweep` share a grid (io/pipelines/sweep.hpp,
/// SweepProcesses): which poses each rank computes, and the messages between the ranks as
/// bytes (MessagePack; doubles as IEEE binary64 or, where that is exact, binary32, so every
/// value arrives bit for bit).
#include <cstdint>
#include <pkmfe/studies/sweep.hpp>
#include <set>
#include <string>
#include <vector>

namespace pkmfe::detail {

/// The poses of a grid of `n` poses that rank `rank` of `count` does not compute in this run:
/// the `earlier` ones (already computed), and of the others (taken in index order, the first
/// `max_poses` of them, all when 0, as one process with --max-poses takes them) every one not
/// dealt to this rank: the k-th pose to compute goes to rank k mod count (interleaved, so an
/// unreachable region is spread over the ranks).
std::set<int> poses_not_of_rank(int n, const std::set<int>& earlier, int max_poses, int rank,
                                int count);

/// What rank 0 tells the others before the computation.
struct SweepStart {
  bool ok = false;           ///< rank 0 is set up; false: it reports its error, the others stop
  std::string check;         ///< what the sweep computes (input hash, grid, options): must match
  std::vector<int> earlier;  ///< indices already computed (the partial file's rows), ascending
};
std::vector<std::uint8_t> pack_start(const SweepStart& start);
SweepStart unpack_start(const std::vector<std::uint8_t>& bytes);

/// What a rank sends to rank 0 after its computation.
struct SweepShare {
  int exit_code = 0;  ///< 0: computed; 2: bad input; 1: any other error (see `error`)
  std::string error;  ///< the error's message
  int threads = 0;    ///< worker threads used
  int systems_built = 0;
  int rebuilds = 0;
  /// The points as computed (SweepOptions::on_point, before the post-pass of finish_sweep()).
  std::vector<SweepPoint> points;
};
std::vector<std::uint8_t> pack_share(const SweepShare& share);
/// The share of `bytes`; the points get their poses from `grid`. Throws InputError for an
/// index outside the grid.
SweepShare unpack_share(const std::vector<std::uint8_t>& bytes, const SweepGrid& grid);

}  // namespace pkmfe::detail
