#pragma once
/// \file error.hpp
/// Typed exceptions thrown at the API and input boundaries (docs/architecture.md, "Errors").
///
/// - InputError: the caller gave something invalid (bad value, unknown reference). Carries the
///   context (file, line, field or element name) in its message. The CLI maps it to exit 2.
/// - NumericalError: a numerical outcome that makes the requested result impossible (mechanism,
///   not positive definite, not converged). The CLI maps it to exit 1. Solvers normally report
///   these through a status in their result; the exception is for the throwing convenience API.
#include <stdexcept>
#include <string>

namespace pkmfe {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

class NumericalError : public std::runtime_error {
 public:
  explicit NumericalError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace pkmfe
