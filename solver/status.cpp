#include <pkmfe/solver/status.hpp>

namespace pkmfe {

namespace {
constexpr Status kAll[] = {Status::ok,
                           Status::mechanism,
                           Status::not_positive_definite,
                           Status::ill_conditioned,
                           Status::not_converged,
                           Status::non_finite,
                           Status::invalid_input,
                           Status::not_run,
                           Status::failed};
}  // namespace

const char* to_string(Status status) {
  switch (status) {
    case Status::ok:
      return "ok";
    case Status::mechanism:
      return "mechanism";
    case Status::not_positive_definite:
      return "not_positive_definite";
    case Status::ill_conditioned:
      return "ill_conditioned";
    case Status::not_converged:
      return "not_converged";
    case Status::non_finite:
      return "non_finite";
    case Status::invalid_input:
      return "invalid_input";
    case Status::not_run:
      return "not_run";
    case Status::failed:
      return "failed";
  }
  return "failed";
}

std::optional<Status> parse_status(const std::string& name) {
  for (Status s : kAll) {
    if (name == to_string(s)) return s;
  }
  return std::nullopt;
}

void require_ok(Status status, const std::string& message, const char* what) {
  if (status == Status::ok) return;
  std::string text = std::string(what) + ": " + to_string(status);
  if (!message.empty()) text += ": " + message;
  throw ResultError(status, text);
}

}  // namespace pkmfe
