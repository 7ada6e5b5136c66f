/// \file expression.cpp
/// Arithmetic expressions by muparser with the documented vocabulary only (expression.hpp).
#include <muParser.h>

#include <cctype>
#include <cmath>
#include <deque>
#include <pkmfe/io/input/detail/expression.hpp>
#include <pkmfe/io/input/detail/reader_checks.hpp>

namespace pkmfe::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

double fn_log(double x) { return std::log(x); }
double fn_exp(double x) { return std::exp(x); }
double fn_sqrt(double x) { return std::sqrt(x); }
double fn_abs(double x) { return std::abs(x); }
double fn_sin(double x) { return std::sin(x); }
double fn_cos(double x) { return std::cos(x); }
double fn_tan(double x) { return std::tan(x); }
double fn_asin(double x) { return std::asin(x); }
double fn_acos(double x) { return std::acos(x); }
double fn_atan(double x) { return std::atan(x); }
double fn_atan2(double y, double x) { return std::atan2(y, x); }
double fn_min(const double* v, int n) {
  double m = v[0];
  for (int i = 1; i < n; ++i) m = std::min(m, v[i]);
  return m;
}
double fn_max(const double* v, int n) {
  double m = v[0];
  for (int i = 1; i < n; ++i) m = std::max(m, v[i]);
  return m;
}

/// Characters of the language: the rest (?:, comparisons, logic, '=', quotes) is refused
/// before muparser sees it.
void check_characters(const std::string& text) {
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || std::isspace(u) ||
        std::string("_.+-*/^(),").find(c) != std::string::npos)
      continue;
    throw ExpressionError(ExpressionError::Kind::syntax,
                          std::string("'") + c +
                              "' is not part of the expression language (operators: + - * / ^, "
                              "parentheses, commas between function arguments)");
  }
}

/// A muparser Parser with the documented functions and constants only.
void configure(mu::Parser& p) {
  p.ClearFun();
  p.ClearConst();
  p.DefineConst("pi", kPi);
  p.DefineConst("deg", kPi / 180.0);
  p.DefineFun("sqrt", fn_sqrt);
  p.DefineFun("abs", fn_abs);
  p.DefineFun("sin", fn_sin);
  p.DefineFun("cos", fn_cos);
  p.DefineFun("tan", fn_tan);
  p.DefineFun("asin", fn_asin);
  p.DefineFun("acos", fn_acos);
  p.DefineFun("atan", fn_atan);
  p.DefineFun("atan2", fn_atan2);
  p.DefineFun("exp", fn_exp);
  p.DefineFun("log", fn_log);
  p.DefineFun("min", fn_min);
  p.DefineFun("max", fn_max);
}

/// The variables muparser creates while parsing (every name that is not a function or a
/// constant), in order.
struct NameCollector {
  std::vector<std::string> names;
  std::deque<double> storage;
  static double* create(const char* name, void* self) {
    auto* c = static_cast<NameCollector*>(self);
    c->names.emplace_back(name);
    c->storage.push_back(0.0);
    return &c->storage.back();
  }
};

[[noreturn]] void rethrow(const mu::Parser::exception_type& e) {
  std::string msg = e.GetMsg();
  // muparser reports a trailing operator ("b*+", "+") as an internal error of its stack.
  if (e.GetCode() == mu::ecINTERNAL_ERROR)
    msg = "Unexpected end of expression (an operator without its operand)";
  // muparser's positions are 0-based; say it for the user's sake.
  throw ExpressionError(ExpressionError::Kind::syntax, one_line(msg));
}

/// An unknown name followed by '(' is taken as a call to a function that does not exist.
void check_calls(const std::string& text, const std::vector<std::string>& names) {
  for (const auto& n : names) {
    std::size_t at = 0;
    while ((at = text.find(n, at)) != std::string::npos) {
      std::size_t end = at + n.size();
      const bool starts = at == 0 || !(std::isalnum(static_cast<unsigned char>(text[at - 1])) ||
                                       text[at - 1] == '_');
      while (end < text.size() && std::isspace(static_cast<unsigned char>(text[end]))) ++end;
      if (starts && end < text.size() && text[end] == '(')
        throw ExpressionError(ExpressionError::Kind::unknown_name,
                              "unknown function '" + n + "'" +
                                  (n == "ln" ? std::string(" (log is the natural logarithm)")
                                             : suggestion(n, expression_builtins())),
                              n);
      at += n.size();
    }
  }
}

}  // namespace

const std::vector<std::string>& expression_builtins() {
  static const std::vector<std::string> names = {"pi",    "deg", "sqrt", "abs",  "sin",
                                                 "cos",   "tan", "asin", "acos", "atan",
                                                 "atan2", "exp", "log",  "min",  "max"};
  return names;
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

std::vector<std::string> expression_names(const std::string& text) {
  check_characters(text);
  NameCollector collector;
  try {
    mu::Parser p;
    configure(p);
    p.SetVarFactory(&NameCollector::create, &collector);
    p.SetExpr(text);
    p.GetUsedVar();
  } catch (const mu::Parser::exception_type& e) {
    check_calls(text, collector.names);
    rethrow(e);
  }
  check_calls(text, collector.names);
  return collector.names;
}

double evaluate_expression(const std::string& text, const Variables& vars) {
  const std::vector<std::string> names = expression_names(text);
  std::vector<std::string> candidates;
  for (const auto& [name, value] : vars) candidates.push_back(name);
  for (const auto& name : expression_builtins()) candidates.push_back(name);
  std::deque<double> values;
  mu::Parser p;
  configure(p);
  for (const auto& n : names) {
    const auto it = vars.find(n);
    if (it == vars.end())
      throw ExpressionError(ExpressionError::Kind::unknown_name,
                            "unknown name '" + n + "'" + suggestion(n, candidates), n);
    values.push_back(it->second);
    p.DefineVar(n, &values.back());
  }
  double v = 0.0;
  try {
    p.SetExpr(text);
    v = p.Eval();
    if (p.GetNumResults() != 1)
      throw ExpressionError(ExpressionError::Kind::syntax,
                            "more than one value (commas separate function arguments only)");
  } catch (const mu::Parser::exception_type& e) {
    rethrow(e);
  }
  if (!std::isfinite(v))
    throw ExpressionError(ExpressionError::Kind::non_finite,
                          "the value is not finite (" + std::string(std::isnan(v) ? "nan" : "inf") +
                              ": a division by zero, sqrt, log, asin or acos outside its domain, "
                              "or an overflow)");
  return v;
}

}  // namespace pkmfe::detail
