#pragma once
/// \file expression.hpp
/// Arithmetic expressions in model files (private to io/input), evaluated by muparser with
/// exactly the documented vocabulary (docs/model-format.md "Parameters and expressions"):
/// + - * / ^ (right-associative, above unary minus: -2^2 = -4), parentheses, the constants pi
/// and deg (pi/180), the functions sqrt abs sin cos tan asin acos atan atan2 exp log (natural)
/// min max (one or more arguments), numbers, and variables. muparser's other operators
/// (comparisons, logic, the ternary ?:, assignment), its constants (_pi, _e) and functions
/// are not available.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace pkmfe::detail {

/// Variable name -> value.
using Variables = std::map<std::string, double>;

/// Why an expression cannot be evaluated: the reason only; the caller adds the location.
class ExpressionError : public std::runtime_error {
 public:
  enum class Kind { syntax, unknown_name, non_finite };
  ExpressionError(Kind kind, const std::string& what, std::string name = {})
      : std::runtime_error(what), kind_(kind), name_(std::move(name)) {}
  Kind kind() const { return kind_; }
  /// The unknown name (Kind::unknown_name), else "".
  const std::string& name() const { return name_; }

 private:
  Kind kind_;
  std::string name_;
};

/// The names of the built-in functions and constants (reserved: no parameter may take them).
const std::vector<std::string>& expression_builtins();
/// A letter or '_' followed by letters, digits and '_'.
bool is_identifier(const std::string& s);
/// The variable names `text` uses, in order of first use. Throws ExpressionError (syntax).
std::vector<std::string> expression_names(const std::string& text);
/// The value of `text` over `vars`. Throws ExpressionError: a syntax error, an unknown name
/// (with a "did you mean" among the variables and built-ins), a non-finite value (e.g.
/// sqrt(-1), 1/0, log(0)) or more than one value ("1, 2").
double evaluate_expression(const std::string& text, const Variables& vars);

}  // namespace pkmfe::detail
