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

/// Escapes & < > " ' for XML text and attribute values (VTK files, SVG maps).
std::string xml_escape(const std::string& s);

}  // namespace pkmfe
