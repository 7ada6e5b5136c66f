#pragma once
/// \file report.hpp
/// The validation report: every case appends rows (case, quantity, reference, pkmfe, error,
/// tolerance, source) to a Markdown table in the file named by the environment variable
/// PKMFE_VALIDATION_REPORT, if it is set. The first row written to an empty file is preceded by
/// the document's preamble (how it was produced, the sources, the table header), and a run of
/// the whole suite in one process ends the file with its run time. docs/validation.md is
/// generated this way; the command is in its preamble.
#include <gtest/gtest.h>

#include <string>

namespace pkmfe::validation {

constexpr double kPi = 3.14159265358979323846;

/// Signed relative error (value - reference) / |reference|.
inline double relative_error(double value, double reference) {
  return (value - reference) / (reference < 0.0 ? -reference : reference);
}

/// Short source keys, expanded in the report's list of sources.
inline const char* const kNafems = "[1] NAFEMS R0015, test FV2";
inline const char* const kHanBenaroyaWei = "[2] Han, Benaroya & Wei 1999";
inline const char* const kCalculix = "[3] CalculiX ccx";
inline const char* const kRigidBody = "[4] rigid-body kinematics";
inline const char* const kShaft = "[5] fixed-free shaft in torsion";

struct ReportRow {
  std::string case_name;  ///< e.g. "FV2, 4 el/arm, consistent, sparse"
  std::string quantity;   ///< e.g. "f1 (Hz)"
  double reference = 0.0;
  double value = 0.0;  ///< pkmfe's result
  /// Tolerance asserted by the test (relative, or absolute if `absolute`); <= 0 means reported
  /// only, not asserted.
  double tolerance = 0.0;
  std::string source;  ///< one of the source keys above, possibly with detail
  /// Absolute error and tolerance instead of relative ones (for a reference of 0).
  bool absolute = false;

  double error() const { return absolute ? value - reference : relative_error(value, reference); }
};

/// Appends one row to the report (no-op when PKMFE_VALIDATION_REPORT is unset). Rows are
/// written in the order the tests run; not thread-safe (the tests run one after the other).
void report(const ReportRow& row);

/// Reports the row and, if it has a tolerance, expects |error| <= tolerance.
inline void check(const ReportRow& row) {
  report(row);
  if (row.tolerance > 0.0) {
    const double e = row.error();
    EXPECT_LE(e < 0.0 ? -e : e, row.tolerance)
        << row.case_name << ", " << row.quantity << ": reference " << row.reference << ", pkmfe "
        << row.value << " (" << row.source << ")";
  }
}

/// Path of the report, or empty.
std::string report_path();

}  // namespace pkmfe::validation
