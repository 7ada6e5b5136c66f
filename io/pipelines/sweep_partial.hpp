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
///     # pkmfe sweep partial file 4: one row per computed pose, ...; the last field of a row
///       is the CRC-32 of the row before it   (one line)
///     # pkmfe_version: 0.9.0
///     # input: examples/schonflies_sweep.yaml
///     # input_sha256: 64 hex digits
///     # parameters: name=value name=value ... (the family's resolved parameters)
///     # grid: x=[min,max,step] y=[...] z=[...] rotations_z=[...] orientation=[9 values]
///     # modes: 3
///     # formulation: exact
///     # mass: consistent
///     # beam: euler-bernoulli
///     index,x,y,z,rot_z,reachable,ok,singular,f1,...,fK,kmin,manipulability,
///       condition_number,inverse_condition,dexterity,displacement_sensitivity,
///       rotation_sensitivity,direct_distance,inverse_distance,constraint_distance,
///       direct_singular,inverse_singular,constraint_singular,reason,message,crc32
///     ...
///
/// Rows hold the points as computed (before the post-pass singularity flags: see
/// finish_sweep()); numbers with 17 significant digits (exact round trip), empty when missing
/// (kmin NaN, fewer than K frequencies, kinematic measures not computed or infinite; see
/// studies/sweep_kinematics.hpp), reason and message double-quoted, then the CRC-32
/// (8 hex digits) of the row's text before its last comma.
#include <cstdint>
#include <pkmfe/studies/sweep.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// What a partial file was computed for. A resume must match every field but `input`.
struct SweepPartialHeader {
  std::string version;       ///< pkmfe's version_string that wrote the file
  std::string input;         ///< the model file's path as given (informational)
  std::string input_sha256;  ///< SHA-256 of the model file's bytes
  /// The family's resolved parameters, "name=value" (17 digits) separated by spaces.
  std::string parameters;
  std::string grid;         ///< sweep_grid_signature() of the grid
  int modes = 0;            ///< frequencies per pose
  std::string formulation;  ///< "exact" | "seed"
  std::string mass;         ///< "consistent" | ...
  std::string beam;         ///< "euler-bernoulli" | "timoshenko"
};

/// One line describing the grid exactly (17 significant digits): equal signatures, equal grids.
std::string sweep_grid_signature(const SweepGrid& grid);

/// Throws InputError("PATH: cannot resume: the partial file was computed for FIELD = A, this
/// run has FIELD = B; ...") for the first field (pkmfe_version, input_sha256, parameters,
/// grid, modes, formulation, mass, beam) in which `found` (read from PATH) differs from `expected`.
void check_sweep_partial_header(const std::string& path, const SweepPartialHeader& found,
                                const SweepPartialHeader& expected);

/// A partial file read back.
struct SweepPartial {
  SweepPartialHeader header;
  std::vector<SweepPoint> points;  ///< as computed, in file order; pose from the grid
  /// The file did not end with a line end: its last, incomplete row (the process was killed
  /// while writing it) was ignored.
  bool truncated_tail = false;
  /// Complete rows skipped as bad (checksum, fields, a pose not the grid's, a duplicate index,
  /// results that contradict the row's flags): their poses are computed again.
  int bad_rows = 0;
  std::string first_bad;  ///< "PATH:LINE: why" of the first bad row
};

/// Bytes a partial file may have before the whole row content: the header lines.
inline constexpr std::uint64_t kPartialHeaderBytes = 1u << 20;
/// Bytes a row may have besides its frequencies (32 bytes each): numbers, reason, message.
inline constexpr std::uint64_t kPartialRowBytes = 16u << 10;
/// The largest partial file of a grid: kPartialHeaderBytes + poses (kPartialRowBytes + 32
/// modes). A file larger than this was not written by a sweep of this grid.
std::uint64_t sweep_partial_size_limit(const SweepGrid& grid, int modes);

/// Reads a partial file; the points get their poses from `grid` (the grid the caller will
/// resume; check the header first). Refused with InputError: a path that is not a regular file
/// (a symbolic link, a device such as /dev/zero, a FIFO, a directory), a file larger than
/// sweep_partial_size_limit(grid, modes), a file of format 1 (no checksums) or 2 (no kinematic
/// indices), a bad or missing header key ("PATH:LINE: ..."). A bad complete row is never fatal: it
/// is skipped and counted (SweepPartial::bad_rows), so its pose is computed again.
SweepPartial read_sweep_partial(const std::string& path, const SweepGrid& grid, int modes = 16);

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
