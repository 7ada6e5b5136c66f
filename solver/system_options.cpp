/// \file system_options.cpp
/// The model-file spellings of Formulation and the checks of SystemOptions.
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/system.hpp>
#include <sstream>

namespace pkmfe {

const char* to_string(Formulation formulation) {
  switch (formulation) {
    case Formulation::exact:
      return "exact";
    case Formulation::seed:
      return "seed";
  }
  return "?";
}

std::optional<Formulation> parse_formulation(const std::string& name) {
  for (const Formulation f : {Formulation::exact, Formulation::seed})
    if (name == to_string(f)) return f;
  return std::nullopt;
}

namespace {

/// "<key>: <what> (got <value>)", the value in the shortest form that reads back.
[[noreturn]] void reject(const char* key, const char* what, double value) {
  std::ostringstream s;
  s << key << ": " << what << " (got " << value << ")";
  throw InputError(s.str());
}

}  // namespace

void SystemOptions::validate() const {
  if (!(rank_tolerance > 0.0 && rank_tolerance < 1e-3))
    reject("rank_tolerance", "must be in (0, 1e-3)", rank_tolerance);
  if (!(pivot_threshold > 0.0 && pivot_threshold <= 1.0))
    reject("pivot_threshold", "must be in (0, 1]", pivot_threshold);
}

}  // namespace pkmfe
