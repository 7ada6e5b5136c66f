#pragma once
/// \file tables.hpp
/// CSV load-history tables of analysis.transient.loads[].history.table (private to io/input).
#include <pkmfe/io/input/detail/reader_checks.hpp>
#include <pkmfe/solver/transient.hpp>
#include <string>

namespace pkmfe::detail {

/// Reads the history table `name` (relative to the model file's directory unless absolute)
/// into h.table_t (s, strictly increasing) and h.table_g (the factors), and sets h.source to
/// the normalised path. Rows "t, factor" (comma separated, decimal numbers; lines end with
/// \n, \r\n or \r), a UTF-8 byte order
/// mark at the start skipped, '#' starts a comment, blank lines skipped, one header line allowed
/// before the first row, at least 2 and at most kMaxTransientOutputTimes rows, at most 64 MB.
/// Errors are InputError at node `at` and `key`, their text naming "TABLE:LINE".
void read_history_table(const Checks& checks, const YAML::Node& at, const std::string& key,
                        const std::string& name, LoadHistory& h);

}  // namespace pkmfe::detail
