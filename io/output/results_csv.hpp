#pragma once
/// \file results_csv.hpp
/// CSV tables of a report (RFC 4180: comma separated, a header row, names quoted when they hold
/// a comma, quote or newline; numbers with 17 significant digits):
///   frequencies.csv    mode, frequency_hz, eigenvalue_rad2_s2
///   displacements.csv  load_case, kind (node|body), name, ux, uy, uz, rx, ry, rz
///   reactions.csv      load_case, name, Fx, Fy, Fz, Mx, My, Mz
///   joints.csv         load_case, joint, coordinate (1-based), value
#include <pkmfe/io/pipelines/report.hpp>
#include <string>
#include <utility>
#include <vector>

namespace pkmfe {

/// (file name, contents) of each table that has rows in the report.
std::vector<std::pair<std::string, std::string>> csv_tables(const SolveReport& report);

/// Writes the tables into `dir` atomically; returns their paths.
std::vector<std::string> write_csv(const SolveReport& report, const std::string& dir);

/// RFC 4180 field: quoted (with doubled quotes) if it holds a comma, quote, CR or LF.
std::string csv_field(const std::string& s);

}  // namespace pkmfe
