#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <pkmfe/io/input/detail/tables.hpp>
#include <pkmfe/io/input/model_reader.hpp>

namespace pkmfe::detail {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return std::string();
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

/// "0x..." or "-0X...": what strtod reads as a hexadecimal number.
bool hexadecimal(const std::string& s) {
  const std::size_t i = !s.empty() && (s[0] == '+' || s[0] == '-') ? 1 : 0;
  return s.size() > i + 1 && s[i] == '0' && (s[i + 1] == 'x' || s[i + 1] == 'X');
}

/// A whole field as a finite decimal number.
bool parse(const std::string& s, double& out) {
  if (s.empty() || hexadecimal(s)) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

/// The table file's bytes (at most 64 MB); `shown` is its name in messages.
std::string read_bytes(const Checks& checks, const YAML::Node& at, const std::string& key,
                       const std::filesystem::path& path, const std::string& shown) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec))
    checks.fail(at, key, "cannot read table '" + shown + "': a directory");
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    checks.fail(at, key, "cannot read table '" + shown + "': not a regular file");
  std::FILE* f = std::fopen(path.string().c_str(), "rb");
  if (!f) checks.fail(at, key, "cannot read table '" + shown + "': " + std::strerror(errno));
  std::string data;
  char buffer[65536];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, f)) > 0 && data.size() < (64u << 20))
    data.append(buffer, got);
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) checks.fail(at, key, "cannot read table '" + shown + "': read error");
  if (data.size() >= (64u << 20))
    checks.fail(at, key, "table '" + shown + "' is larger than 64 MB");
  return data;
}

/// The rows "t, factor" of `data` appended to h.table_t and h.table_g.
void parse_rows(const Checks& checks, const YAML::Node& at, const std::string& key,
                const std::string& shown, const std::string& data, LoadHistory& h) {
  // A UTF-8 byte order mark (spreadsheets write one) is not part of the first row.
  std::size_t pos = data.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  int line = 0;
  bool header_allowed = true;
  while (pos <= data.size()) {
    // Lines end with \n, \r\n or a lone \r: an error quotes its own line only.
    std::size_t nl = data.find_first_of("\r\n", pos);
    if (nl == std::string::npos) nl = data.size();
    std::string l = data.substr(pos, nl - pos);
    pos = nl + (data.compare(nl, 2, "\r\n") == 0 ? 2 : 1);
    ++line;
    if (const auto c = l.find('#'); c != std::string::npos) l.erase(c);
    l = trim(l);
    if (l.empty()) {
      if (nl == data.size()) break;
      continue;
    }
    const std::string at_line = shown + ":" + std::to_string(line) + ": ";
    const auto comma = l.find(',');
    std::string a = trim(l.substr(0, comma)), b;
    if (comma != std::string::npos) b = trim(l.substr(comma + 1));
    double t = 0.0, g = 0.0;
    const bool first_ok = parse(a, t);
    if (header_allowed && !first_ok && !parse(b, g)) {
      header_allowed = false;  // a header line ("t, factor"): no field is a number
      continue;
    }
    header_allowed = false;
    if (comma == std::string::npos || b.find(',') != std::string::npos)
      checks.fail(at, key, at_line + "expected two values 't, factor', got " + quoted_excerpt(l));
    const std::string hex = " (hexadecimal numbers are not accepted)";
    if (!first_ok)
      checks.fail(at, key,
                  at_line + "expected a finite time, got " + quoted_excerpt(a) +
                      (hexadecimal(a) ? hex : ""));
    if (!parse(b, g))
      checks.fail(at, key,
                  at_line + "expected a finite factor, got " + quoted_excerpt(b) +
                      (hexadecimal(b) ? hex : ""));
    if (!h.table_t.empty() && !(t > h.table_t.back()))
      checks.fail(at, key,
                  at_line + "times must increase strictly (" + short_number(t) + " after " +
                      short_number(h.table_t.back()) + ")");
    if (h.table_t.size() >= static_cast<std::size_t>(kMaxTransientOutputTimes))
      checks.fail(at, key,
                  at_line + "more than " + std::to_string(kMaxTransientOutputTimes) + " rows");
    h.table_t.push_back(t);
    h.table_g.push_back(g);
    if (nl == data.size()) break;
  }
}

}  // namespace

void read_history_table(const Checks& checks, const YAML::Node& at, const std::string& key,
                        const std::string& name, LoadHistory& h) {
  namespace fs = std::filesystem;
  fs::path path(name);
  if (path.is_relative()) path = fs::path(checks.file()).parent_path() / path;
  const std::string shown = path.lexically_normal().string();
  const std::string data = read_bytes(checks, at, key, path, shown);
  parse_rows(checks, at, key, shown, data, h);
  if (h.table_t.size() < 2)
    checks.fail(at, key,
                shown + ": a table needs at least 2 rows 't, factor', got " +
                    std::to_string(h.table_t.size()));
  h.source = shown;
}

}  // namespace pkmfe::detail
