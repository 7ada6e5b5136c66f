#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <pkmfe/elements/rigid_body.hpp>
#include <pkmfe/io/input/detail/reader_checks.hpp>
#include <pkmfe/io/input/model_reader.hpp>

namespace pkmfe {

int edit_distance(const std::string& a, const std::string& b) {
  // Optimal string alignment (Levenshtein plus adjacent transpositions: "roh" -> "rho" is 1).
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

namespace detail {

/// " (did you mean 'x'?)" for the closest candidate within a plausible edit distance, or "".
std::string suggestion(const std::string& word, const Names& candidates) {
  int best = 1 << 30;
  std::string best_name;
  for (const auto& c : candidates) {
    const int d = edit_distance(word, c);
    if (d < best) {
      best = d;
      best_name = c;
    }
  }
  const int len = static_cast<int>(word.size());
  const int limit = std::max(1, len / 3);
  if (best_name.empty() || best > limit || best >= len) return "";
  return " (did you mean '" + best_name + "'?)";
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string quoted_excerpt(const std::string& s) {
  std::string out;
  for (char c : s.substr(0, 40)) out.push_back(c == '\n' || c == '\r' ? ' ' : c);
  if (s.size() > 40) out += "...";
  return "'" + out + "'";
}

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined()) return "nothing";
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "nothing (an empty value)";
    case YAML::NodeType::Scalar:
      return quoted_excerpt(n.Scalar());
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(n.size());
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "nothing";
  }
}

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string item(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

bool contains(const Names& names, const std::string& s) {
  return std::find(names.begin(), names.end(), s) != names.end();
}

std::string list_names(const Names& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// One line: newlines in nested messages would break the "FILE:LINE: KEY: what" contract.
std::string one_line(std::string s) {
  for (char& c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) c = ' ';
  }
  return s;
}

/// A user's key as it appears in a key path: one line, at most 40 characters.
std::string clean_key(const std::string& k) {
  std::string s = one_line(k.substr(0, 40));
  if (k.size() > 40) s += "...";
  return s;
}

// ---- messages -----------------------------------------------------------------------------
std::string Checks::where(const YAML::Node& at, const std::string& key) const {
  int line = 1;
  const bool marked = at.IsDefined() && at.Mark().line >= 0;
  if (marked) line = at.Mark().line + 1;
  // A value given on the command line ("--set L=2*") has no line in the file.
  if (!marked && key.rfind("--", 0) == 0) return file_ + ": " + key;
  return file_ + ":" + std::to_string(line) + ": " + key;
}

void Checks::fail(const YAML::Node& at, const std::string& key, const std::string& what) const {
  throw InputError(one_line(where(at, key) + ": " + what + context_));
}

void Checks::warn(const YAML::Node& at, const std::string& key, const std::string& what) {
  warnings_.push_back(where(at, key) + ": " + what);
}

// ---- structure ----------------------------------------------------------------------------
void Checks::expect_map(const YAML::Node& n, const std::string& key,
                        const std::string& what) const {
  if (!n.IsMap()) fail(n, key, "expected " + what + ", got " + describe(n));
}

void Checks::expect_list(const YAML::Node& n, const std::string& key,
                         const std::string& what) const {
  if (!n.IsSequence()) fail(n, key, "expected " + what + ", got " + describe(n));
}

void Checks::check_keys(const YAML::Node& map, const std::string& path, const Names& allowed,
                        const Names& later) const {
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) fail(key, path, "a key must be a plain name, got " + describe(key));
    const std::string k = key.Scalar();
    const std::string kp = join(path, clean_key(k));
    if (!seen.insert(k).second) fail(key, kp, "duplicate key '" + clean_key(k) + "'");
    if (contains(later, k))
      fail(key, kp, "'" + k + "' is part of the model format but not implemented yet");
    if (!contains(allowed, k)) {
      std::string hint = suggestion(k, allowed);
      if (hint.empty()) hint = " (expected one of: " + list_names(allowed) + ")";
      fail(key, kp, "unknown key '" + clean_key(k) + "'" + hint);
    }
  }
}

YAML::Node Checks::required(const YAML::Node& map, const std::string& key,
                            const std::string& path) const {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) fail(map, join(path, key), "missing required key '" + key + "'");
  return n;
}

// ---- scalars ------------------------------------------------------------------------------

namespace {

/// The value of a plain decimal number (the whole scalar), or nothing.
std::optional<double> plain_number(const std::string& s) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

bool Checks::is_expression(const YAML::Node& n) {
  return n.IsScalar() && !plain_number(n.Scalar());
}

std::string Checks::shown(const YAML::Node& n, double value) {
  if (!is_expression(n)) return n.Scalar();
  return quoted_excerpt(n.Scalar()) + " = " + short_number(value);
}

double Checks::number(const YAML::Node& n, const std::string& key) const {
  check_number_form(n, key);
  const std::string& s = n.Scalar();
  const std::optional<double> v = plain_number(s);
  if (!v) return expression(n, key);
  if (!std::isfinite(*v)) fail(n, key, "must be a finite number, got '" + s + "'");
  return *v;
}

void Checks::check_number_form(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(n, key, "expected a number, got " + describe(n));
  const std::string& s = n.Scalar();
  std::string low;
  for (char c : s) low.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  if (low == ".nan" || low == ".inf" || low == "+.inf" || low == "-.inf")
    fail(n, key, "must be a finite number, got '" + s + "'");
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0])))
    fail(n, key, "expected a number, got " + describe(n));
  const std::size_t digits = !low.empty() && (low[0] == '+' || low[0] == '-') ? 1 : 0;
  if (low.compare(digits, 2, "0x") == 0)
    fail(n, key,
         "expected a decimal number, got " + describe(n) +
             " (hexadecimal numbers are not accepted)");
}

double Checks::expression(const YAML::Node& n, const std::string& key,
                          const std::string& what) const {
  const std::string& s = n.Scalar();
  const bool word = is_identifier(s);
  if (word && contains(expression_builtins(), s) && s != "pi" && s != "deg")
    fail(n, key,
         "expected " + what + ", got " + quoted_excerpt(s) + ": '" + s +
             "' is a function (call it: " + s + "(...))");
  try {
    return evaluate_expression(s, variables_);
  } catch (const ExpressionError& e) {
    if (word) fail(n, key, "expected " + what + ", got " + quoted_excerpt(s) + ": " + e.what());
    fail(n, key, "expression " + quoted_excerpt(s) + ": " + e.what());
  }
}

double Checks::positive(const YAML::Node& n, const std::string& key) const {
  const double v = number(n, key);
  if (!(v > 0.0)) fail(n, key, "must be positive, got " + shown(n, v));
  if (v < std::numeric_limits<double>::min())
    fail(n, key,
         "is too small: " + shown(n, v) + " is a subnormal number (below " +
             short_number(std::numeric_limits<double>::min()) +
             "), which no computation with it survives; check the units (SI)");
  return v;
}

double Checks::non_negative(const YAML::Node& n, const std::string& key) const {
  const double v = number(n, key);
  if (!(v >= 0.0)) fail(n, key, "must not be negative, got " + shown(n, v));
  return v;
}

long Checks::integer(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(n, key, "expected an integer, got " + describe(n));
  const std::string& s = n.Scalar();
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0])))
    fail(n, key, "expected an integer, got " + describe(n));
  if (is_expression(n)) return integer_expression(n, key);
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size()) fail(n, key, "expected an integer, got " + describe(n));
  if (errno == ERANGE || v > 1000000000LL || v < -1000000000LL)
    fail(n, key, "integer out of range: " + s);
  return static_cast<long>(v);
}

long Checks::integer_expression(const YAML::Node& n, const std::string& key) const {
  check_number_form(n, key);
  const double v = expression(n, key, "an integer");
  const double r = std::round(v);
  if (std::abs(v - r) > 1e-9 * std::max(1.0, std::abs(v)))
    fail(n, key,
         "expression " + quoted_excerpt(n.Scalar()) + ": expected an integer, the value is " +
             short_number(v));
  if (std::abs(r) > 1e9)
    fail(n, key,
         "expression " + quoted_excerpt(n.Scalar()) + ": integer out of range: " + short_number(v));
  return static_cast<long>(r);
}

bool Checks::boolean(const YAML::Node& n, const std::string& key) const {
  bool b = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b))
    fail(n, key, "expected true or false, got " + describe(n));
  return b;
}

std::string Checks::text(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar() || n.Scalar().empty()) fail(n, key, "expected a name, got " + describe(n));
  return n.Scalar();
}

std::string Checks::choice(const YAML::Node& n, const std::string& key,
                           const Names& choices) const {
  const std::string s = text(n, key);
  if (!contains(choices, s)) {
    std::string hint = suggestion(s, choices);
    if (hint.empty()) hint = " (expected one of: " + list_names(choices) + ")";
    fail(n, key, "unknown value '" + s + "'" + hint);
  }
  return s;
}

std::vector<double> Checks::numbers(const YAML::Node& n, const std::string& key,
                                    std::size_t count) const {
  const std::string what = "a list of " + std::to_string(count) + " numbers";
  if (!n.IsSequence()) fail(n, key, "expected " + what + ", got " + describe(n));
  if (n.size() != count) fail(n, key, "expected " + what + ", got " + describe(n));
  std::vector<double> v;
  for (std::size_t i = 0; i < count; ++i) v.push_back(number(n[i], item(key, i)));
  return v;
}

Vec3 Checks::vec3(const YAML::Node& n, const std::string& key) const {
  const auto v = numbers(n, key, 3);
  return Vec3(v[0], v[1], v[2]);
}

Mat3 Checks::inertia(const YAML::Node& n, const std::string& key) const {
  if (!n.IsSequence() || (n.size() != 3 && n.size() != 6))
    fail(n, key, "expected [Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz], got " + describe(n));
  std::vector<double> v;
  for (std::size_t i = 0; i < n.size(); ++i) v.push_back(number(n[i], item(key, i)));
  if (v.size() == 3) v.insert(v.end(), {0.0, 0.0, 0.0});
  const Mat3 I = inertia_tensor(v[0], v[1], v[2], v[3], v[4], v[5]);
  check_psd(I, n, key, "inertia");
  return I;
}

}  // namespace detail
}  // namespace pkmfe
