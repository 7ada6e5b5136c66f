#pragma once
/// \file output.hpp
/// Writing result files safely: the output directory is created if missing, and every file is
/// written to a temporary name in the same directory and renamed into place, so a reader never
/// sees a half-written file.
#include <string>

namespace pkmfe {

/// Creates `dir` (and its parents) if missing. Throws InputError("DIR: cannot create output
/// directory: reason") if it cannot be created or is not a directory.
void prepare_output_dir(const std::string& dir);

/// Writes `contents` to `path` through DIR/.NAME.tmp.XXXXXX and std::filesystem::rename.
/// Throws InputError("PATH: cannot write: reason") on failure (the temporary is removed).
void write_file_atomic(const std::string& path, const std::string& contents);

/// Unlinks the temporaries of write_file_atomic() that this process is writing right now. For
/// a signal handler (async-signal-safe: only unlink(2) on names kept in static storage), so
/// that SIGINT/SIGTERM leaves no hidden .tmp file; up to 16 concurrent writers are tracked.
void remove_own_temporaries() noexcept;

/// Removes DIR/PREFIX*SUFFIX (regular files only), e.g. the mode_*.vtu of an earlier run before
/// this run writes its own series. Returns how many were removed.
int remove_series(const std::string& dir, const std::string& prefix, const std::string& suffix);

/// Escapes & < > " ' for XML text and attribute values (VTK files, SVG maps).
std::string xml_escape(const std::string& s);

/// A double with 17 significant digits ("%.17g"): read back, it is the same double.
std::string format_exact(double v);

/// A CSV field always in double quotes, inner quotes doubled, line breaks made spaces.
std::string csv_quote(const std::string& s);

/// File-name-safe form of a user name (letters, digits, '-', '_'; others become '_'), at most
/// 64 characters.
std::string file_safe_name(const std::string& name);

}  // namespace pkmfe
