#pragma once
/// \file sweep_partial.hpp
/// The partial file of a running sweep (`pkmfe sweep --out DIR` writes DIR/STEM.partial.csv):
/// a header recording what the sweep computes (input hash, grid, modes, formulation), then one
/// CSV row per computed pose, appended and handed to the kernel (one write() per row) as soon
/// as the pose is done, so a killed process leaves every completed row. `--resume` reads it
/// back (read_sweep_partial()), refuses a file made for another input or grid
/// (check_sweep_partial_header()), and computes only the missing poses.
///
/// Format (text, '\n' line ends):
///
///     # pkmfe sweep partial file 1: one row per computed pose, appended while the sweep runs
///     # input: examples/schonflies_sweep.yaml
///     # input_sha256: 64 hex digits
///     # grid: x=[min,max,step] y=[...] z=[...] rotations_z=[...] orientation=[9 values]
///     # modes: 3
///     # formulation: exact
///     # mass: consistent
///     # beam: euler-bernoulli
///     index,x,y,z,rot_z,reachable,ok,singular,f1,...,fK,kmin,reason,message
///     ...
///
/// Rows hold the points as computed (before the post-pass singularity flags: see
/// finish_sweep()); numbers with 17 significant digits (exact round trip), empty when missing
/// (kmin NaN, fewer than K frequencies), reason and message double-quoted.
#include <pkmfe/studies/sweep.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// What a partial file was computed for. A resume must match every field but `input`.
struct SweepPartialHeader {
  std::string input;         ///< the model file's path as given (informational)
  std::string input_sha256;  ///< SHA-256 of the model file's bytes
  std::string grid;          ///< sweep_grid_signature() of the grid
  int modes = 0;             ///< frequencies per pose
  std::string formulation;   ///< "exact" | "seed"
  std::string mass;          ///< "consistent" | ...
  std::string beam;          ///< "euler-bernoulli" | "timoshenko"
};

/// One line describing the grid exactly (17 significant digits): equal signatures, equal grids.
std::string sweep_grid_signature(const SweepGrid& grid);

/// Throws InputError("PATH: cannot resume: the partial file was computed for FIELD = A, this
/// run has FIELD = B; ...") for the first field (input_sha256, grid, modes, formulation, mass,
/// beam) in which `found` (read from PATH) differs from `expected`.
void check_sweep_partial_header(const std::string& path, const SweepPartialHeader& found,
                                const SweepPartialHeader& expected);

/// A partial file read back.
struct SweepPartial {
  SweepPartialHeader header;
  std::vector<SweepPoint> points;  ///< as computed, in file order; pose from the grid
  /// The file did not end with a line end: its last, incomplete row (the process was killed
  /// while writing it) was ignored.
  bool truncated_tail = false;
};

/// Reads a partial file; the points get their poses from `grid` (the grid the caller will
/// resume; check the header first, or rely on the position check below). Throws
/// InputError("PATH:LINE: ...") for a missing file, a bad or missing header key, a complete
/// row that does not parse, an index outside the grid, a duplicate index, or a row whose
/// x, y, z, rot_z are not the grid's at its index (1e-9 m, rad).
SweepPartial read_sweep_partial(const std::string& path, const SweepGrid& grid);

/// Appends computed poses to a partial file.
class SweepPartialWriter {
 public:
  /// Writes the header and the rows of `points` (e.g. those read back for a resume) to `path`
  /// atomically (write_file_atomic: an existing file is replaced, an incomplete last line
  /// dropped), then opens it for appending. Throws InputError("PATH: cannot write: ...").
  SweepPartialWriter(const std::string& path, const SweepPartialHeader& header,
                     const std::vector<SweepPoint>& points);
  ~SweepPartialWriter();
  SweepPartialWriter(const SweepPartialWriter&) = delete;
  SweepPartialWriter& operator=(const SweepPartialWriter&) = delete;

  /// Appends one row with a single write(2) (no user-space buffer: the row survives a kill of
  /// the process as soon as this returns; fdatasync at most once a second against power
  /// loss). Not thread-safe (SweepOptions::on_point is serialised). Throws InputError.
  void append(const SweepPoint& point);
  /// Syncs and closes (also done by the destructor, which does not throw).
  void close();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int modes_ = 0;
  int fd_ = -1;
  double last_sync_ = 0.0;  ///< steady-clock seconds
};

/// The CSV row (with its '\n') of a point in a partial file with `modes` frequency columns.
std::string sweep_partial_row(const SweepPoint& point, int modes);

}  // namespace pkmfe
