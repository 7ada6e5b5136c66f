#pragma once
/// \file status.hpp
/// The typed outcome of a numerical result (as Spectra's CompInfo or Ceres' TerminationType):
/// every result struct carries a Status beside its message. A result that is not ok keeps the
/// reason; its accessors throw ResultError instead of reading data that was never computed.
#include <optional>
#include <pkmfe/elements/error.hpp>
#include <string>

namespace pkmfe {

enum class Status {
  ok,                     ///< computed and checked
  mechanism,              ///< zero-stiffness modes: the structure can move without deforming
  not_positive_definite,  ///< a factorisation met a non-positive pivot (not a named mechanism)
  ill_conditioned,        ///< computed, but the conditioning may have cost too many digits
  not_converged,          ///< an iterative method (Lanczos, Newton, an integrator) gave up
  non_finite,             ///< inf or NaN in the data or the result
  invalid_input,          ///< sizes, counts or settings the method cannot take
  not_run,                ///< not computed (the default of an empty result)
  failed,                 ///< any other numerical failure (see the message)
};

/// "ok", "mechanism", "not_positive_definite", ... (the enumerator's name).
const char* to_string(Status status);

/// The Status named by `name` (to_string's inverse); empty for an unknown name.
std::optional<Status> parse_status(const std::string& name);

/// Thrown by the accessors of a result whose status is not ok: the status and the message.
class ResultError : public NumericalError {
 public:
  ResultError(Status status, const std::string& what) : NumericalError(what), status_(status) {}
  Status status() const { return status_; }

 private:
  Status status_;
};

/// Throws ResultError("<what>: <status>: <message>") unless `status` is ok.
void require_ok(Status status, const std::string& message, const char* what);

}  // namespace pkmfe
