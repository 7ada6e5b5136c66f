#pragma once
/// \file reader_checks.hpp
/// The checking vocabulary of the model reader (private to io/input): "did you mean"
/// suggestions, key checks, number and vector parsing, and the one-line "FILE:LINE: KEY: what"
/// error messages every check throws as InputError.
#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/detail/expression.hpp>
#include <pkmfe/models/model.hpp>
#include <set>
#include <string>
#include <vector>

namespace pkmfe::detail {

using Names = std::vector<std::string>;

/// " (did you mean 'x'?)" for the closest candidate within a plausible edit distance, or "".
std::string suggestion(const std::string& word, const Names& candidates);
/// `v` with 4 significant digits ("%.4g").
std::string short_number(double v);
/// 's' quoted, newlines as spaces, cut after 40 characters ("...").
std::string quoted_excerpt(const std::string& s);
/// What a node holds, for "expected X, got Y": "nothing", "'text'", "a list of 3", "a map".
std::string describe(const YAML::Node& n);
/// "path.key" (or "key" at the root).
std::string join(const std::string& path, const std::string& key);
/// "path[i]", i 0-based.
std::string item(const std::string& path, std::size_t i);
bool contains(const Names& names, const std::string& s);
/// "a, b, c".
std::string list_names(const Names& names);
/// One line: newlines in nested messages would break the "FILE:LINE: KEY: what" contract.
std::string one_line(std::string s);
/// A user's key as it appears in a key path: one line, at most 40 characters.
std::string clean_key(const std::string& k);

/// The checks of one model file: every failure is an InputError "FILE:LINE: KEY: what", LINE
/// the 1-based line of the offending YAML node; warnings are kept in the same form.
class Checks {
 public:
  explicit Checks(std::string file) : file_(std::move(file)) {}

  /// The file name used in messages (the path, or the name given to read_model_string).
  const std::string& file() const { return file_; }
  /// The warnings collected so far.
  std::vector<std::string>& warnings() { return warnings_; }
  /// The variables of expressions (the file's parameters, a repeat's copy variables).
  const Variables& variables() const { return variables_; }
  Variables& variables() { return variables_; }
  /// Appended to every error message (e.g. " (in copy 2 of repeat 'leg')"); "" by default.
  void set_context(std::string context) { context_ = std::move(context); }

  // ---- messages -----------------------------------------------------------------------------
  /// "FILE:LINE: key" at node `at` (line 1 when the node has no position; "FILE: key" for a
  /// command-line key such as "--set L=2*" at a node without a position).
  std::string where(const YAML::Node& at, const std::string& key) const;
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& what) const;
  void warn(const YAML::Node& at, const std::string& key, const std::string& what);
  /// Runs f and prefixes its InputError (from the Model's own validation) with the location.
  template <class F>
  auto guarded(const YAML::Node& at, const std::string& key, F&& f) const -> decltype(f()) {
    try {
      return f();
    } catch (const InputError& e) {
      fail(at, key, e.what());
    }
  }

  // ---- structure ----------------------------------------------------------------------------
  void expect_map(const YAML::Node& n, const std::string& key, const std::string& what) const;
  void expect_list(const YAML::Node& n, const std::string& key, const std::string& what) const;
  /// Checks the keys of a map: plain scalar keys, no duplicates, none unknown (with a "did you
  /// mean"), and those of the contract that are not implemented yet named as such.
  void check_keys(const YAML::Node& map, const std::string& path, const Names& allowed,
                  const Names& later = {}) const;
  /// Iterates a map of user names (materials, nodes, ...), rejecting bad and duplicate names;
  /// calls f(name, key node, value node).
  template <class F>
  void for_each_named(const YAML::Node& map, const std::string& path, const std::string& kind,
                      F&& f) const {
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar() || key.Scalar().empty())
        fail(key, path, "expected a " + kind + " name, got " + describe(key));
      const std::string name = key.Scalar();
      if (!seen.insert(name).second)
        fail(key, join(path, name), "duplicate " + kind + " name '" + name + "'");
      f(name, key, it->second);
    }
  }
  /// map[key], which must be given.
  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& path) const;

  // ---- scalars ------------------------------------------------------------------------------
  /// A finite decimal number (no .nan/.inf, no hexadecimal, no leading blanks, the whole
  /// scalar), or else an expression over variables() (expression.hpp): "expression 'TEXT':
  /// why" when it cannot be evaluated ("expected a number, got 'WORD': unknown name ..." for a
  /// lone unknown word).
  double number(const YAML::Node& n, const std::string& key) const;
  /// The forms number() refuses before it tries an expression: not a scalar, .nan and .inf,
  /// leading blanks, hexadecimal.
  void check_number_form(const YAML::Node& n, const std::string& key) const;
  /// The value of the scalar `n` as an expression (number() for what is not a plain number).
  /// `what` ("a number", "an integer") names what was expected in the message for a lone word.
  double expression(const YAML::Node& n, const std::string& key,
                    const std::string& what = "a number") const;
  /// True when the scalar `n` is written as an expression (not a plain number).
  static bool is_expression(const YAML::Node& n);
  /// The scalar as written, followed by " = value" when it is an expression (for messages).
  static std::string shown(const YAML::Node& n, double value);
  /// A number > 0 and not subnormal (>= DBL_MIN, about 2.2e-308).
  double positive(const YAML::Node& n, const std::string& key) const;
  double non_negative(const YAML::Node& n, const std::string& key) const;
  /// A decimal integer in [-1e9, 1e9], or an expression whose value is within 1e-9 (relative)
  /// of one (then rounded to it).
  long integer(const YAML::Node& n, const std::string& key) const;
  long integer_expression(const YAML::Node& n, const std::string& key) const;
  bool boolean(const YAML::Node& n, const std::string& key) const;
  /// A non-empty scalar (a name).
  std::string text(const YAML::Node& n, const std::string& key) const;
  /// One of `choices`, with a suggestion otherwise.
  std::string choice(const YAML::Node& n, const std::string& key, const Names& choices) const;
  /// A list of exactly `count` numbers.
  std::vector<double> numbers(const YAML::Node& n, const std::string& key, std::size_t count) const;
  Vec3 vec3(const YAML::Node& n, const std::string& key) const;
  /// Inertia: [Ixx, Iyy, Izz] (principal, global axes) or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz];
  /// symmetric positive semi-definite. kg m^2.
  Mat3 inertia(const YAML::Node& n, const std::string& key) const;
  /// Fails unless the symmetric matrix A is positive semi-definite (relative tolerance 1e-12).
  template <class M>
  void check_psd(const M& A, const YAML::Node& n, const std::string& key,
                 const std::string& what) const {
    const MatX dense = A;
    Eigen::SelfAdjointEigenSolver<MatX> es(dense);
    const double scale = std::max(1.0, A.cwiseAbs().maxCoeff());
    if (es.info() != Eigen::Success || es.eigenvalues().minCoeff() < -1e-12 * scale)
      fail(n, key, what + " must be positive semi-definite");
  }

 private:
  std::string file_;
  std::vector<std::string> warnings_;
  Variables variables_;
  std::string context_;
};

}  // namespace pkmfe::detail
