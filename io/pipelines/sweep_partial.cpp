#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/io/pipelines/sweep_partial.hpp>
#include <pkmfe/studies/sweep_kinematics.hpp>
#include <set>
#include <sstream>

namespace pkmfe {

namespace {

constexpr const char* kMagic =
    "# pkmfe sweep partial file 4: one row per computed pose, appended while the sweep runs; "
    "the last field of a row is the CRC-32 of the row before it";
constexpr const char* kMagicV1 = "# pkmfe sweep partial file 1:";
constexpr const char* kMagicV2 = "# pkmfe sweep partial file 2:";
constexpr const char* kMagicV3 = "# pkmfe sweep partial file 3:";
/// Fields of a row besides the frequencies: index, x, y, z, rot_z, reachable, ok, singular;
/// kmin, the kinematic measures, direct_singular, inverse_singular, constraint_singular,
/// reason, message, crc32.
int row_fields(int modes) {
  return 8 + modes + 1 + static_cast<int>(kinematic_measure_fields().size()) + 3 + 3;
}

/// CRC-32 (IEEE 802.3, the polynomial of zlib and PNG) of `s`.
std::uint32_t crc32_of(const std::string& s) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xffffffffu;
  for (unsigned char ch : s) c = table[(c ^ ch) & 0xffu] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

/// Eight lower-case hex digits.
std::string hex8(std::uint32_t v) {
  char buf[9];
  std::snprintf(buf, sizeof buf, "%08x", v);
  return buf;
}

/// Exact digits; a missing (non-finite) value is an empty field.
std::string num(double v) { return std::isfinite(v) ? format_exact(v) : std::string(); }

std::string column_header(int modes) {
  std::string h = "index,x,y,z,rot_z,reachable,ok,singular";
  for (int k = 1; k <= modes; ++k) h += ",f" + std::to_string(k);
  h += ",kmin";
  for (const KinematicMeasureField& f : kinematic_measure_fields()) h += std::string(",") + f.name;
  return h + ",direct_singular,inverse_singular,constraint_singular,reason,message,crc32";
}

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Splits a CSV line: fields separated by ',', a field may be double-quoted with "" for '"'.
/// Returns false for an unterminated quote or text after a closing quote.
bool split_csv(const std::string& line, std::vector<std::string>& fields) {
  fields.clear();
  std::string cur;
  std::size_t i = 0;
  for (;;) {
    cur.clear();
    if (i < line.size() && line[i] == '"') {
      ++i;
      for (;;) {
        if (i >= line.size()) return false;
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            cur += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        cur += line[i++];
      }
      if (i < line.size() && line[i] != ',') return false;
    } else {
      while (i < line.size() && line[i] != ',') cur += line[i++];
    }
    fields.push_back(cur);
    if (i >= line.size()) return true;
    ++i;  // the comma
  }
}

}  // namespace

std::string sweep_grid_signature(const SweepGrid& g) {
  std::ostringstream os;
  auto range = [&os](const char* name, const SweepRange& r) {
    os << name << "=[" << num(r.min) << ',' << num(r.max) << ',' << num(r.step) << "] ";
  };
  range("x", g.x);
  range("y", g.y);
  range("z", g.z);
  os << "rotations_z=[";
  for (std::size_t i = 0; i < g.rotations_z.size(); ++i)
    os << (i ? "," : "") << num(g.rotations_z[i]);
  os << "] orientation=[";
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) os << (i + j ? "," : "") << num(g.orientation(i, j));
  os << "]";
  return os.str();
}

void check_sweep_partial_header(const std::string& path, const SweepPartialHeader& found,
                                const SweepPartialHeader& expected) {
  auto refuse = [&path](const std::string& field, const std::string& a, const std::string& b,
                        const std::string& hint) {
    throw InputError(path + ": cannot resume: the partial file was computed for " + field + " = " +
                     a + ", this run has " + field + " = " + b + " (" + hint +
                     "; delete the partial file to start again)");
  };
  if (found.version != expected.version)
    refuse("pkmfe_version", found.version, expected.version,
           "another pkmfe version, whose numbers may differ in the last digits");
  if (found.input_sha256 != expected.input_sha256)
    refuse("input_sha256", found.input_sha256, expected.input_sha256,
           "the model file changed since '" + found.input + "' was swept");
  if (found.parameters != expected.parameters)
    refuse("parameters", found.parameters, expected.parameters, "other family parameters");
  if (found.grid != expected.grid) refuse("grid", found.grid, expected.grid, "another sweep grid");
  if (found.modes != expected.modes)
    refuse("modes", std::to_string(found.modes), std::to_string(expected.modes),
           "another number of frequencies (--modes)");
  if (found.formulation != expected.formulation)
    refuse("formulation", found.formulation, expected.formulation, "another formulation");
  if (found.mass != expected.mass) refuse("mass", found.mass, expected.mass, "another mass model");
  if (found.beam != expected.beam) refuse("beam", found.beam, expected.beam, "another beam theory");
}

std::string sweep_partial_row(const SweepPoint& p, int modes) {
  std::string row = std::to_string(p.index) + ',' + num(p.pose.position.x()) + ',' +
                    num(p.pose.position.y()) + ',' + num(p.pose.position.z()) + ',' +
                    num(p.rotation_z) + ',' + (p.reachable ? '1' : '0') + ',' +
                    (p.ok() ? '1' : '0') + ',' + (p.singular ? '1' : '0');
  for (int k = 0; k < modes; ++k)
    row += ',' + (k < p.frequencies_hz.size() ? num(p.frequencies_hz(k)) : std::string());
  row += ',' + num(p.kmin);
  for (const KinematicMeasureField& f : kinematic_measure_fields())
    row += ',' + num(p.kinematics.*f.value);
  row += std::string(",") + (p.kinematics.direct_singular ? '1' : '0') + ',' +
         (p.kinematics.inverse_singular ? '1' : '0') + ',' +
         (p.kinematics.constraint_singular ? '1' : '0');
  row += ',' + csv_quote(p.reason) + ',' + csv_quote(p.message);
  return row + ',' + hex8(crc32_of(row)) + '\n';
}

namespace {

/// The complete lines of a partial file's text, numbered from 1 ('\r' before '\n' dropped).
class PartialLines {
 public:
  PartialLines(const std::string& path, const std::string& text, std::size_t end)
      : path_(path), text_(text), end_(end) {}
  /// The next line; false at the end of the complete lines.
  bool next(std::string& line) {
    if (pos_ >= end_) return false;
    const std::size_t nl = text_.find('\n', pos_);
    line = text_.substr(pos_, nl - pos_);
    pos_ = nl + 1;
    ++lineno_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  /// "PATH:LINE: " of the last line read.
  std::string where() const { return path_ + ":" + std::to_string(lineno_) + ": "; }
  int lineno() const { return lineno_; }
  const std::string& path() const { return path_; }

 private:
  const std::string& path_;
  const std::string& text_;
  std::size_t end_;
  std::size_t pos_ = 0;
  int lineno_ = 0;
};

/// Reads the magic line and the "# key: value" lines into `h`; `line` is left holding the
/// column header (checked against the modes).
void read_partial_header(PartialLines& lines, SweepPartialHeader& h, std::string& line) {
  const std::string& path = lines.path();
  if (!lines.next(line) || line != kMagic) {
    if (line.rfind(kMagicV1, 0) == 0)
      throw InputError(path +
                       ":1: a partial file of an older pkmfe (format 1, without row checksums): "
                       "cannot resume it; delete the file to start again");
    if (line.rfind(kMagicV2, 0) == 0)
      throw InputError(path +
                       ":1: a partial file of an older pkmfe (format 2, without the kinematic "
                       "indices): cannot resume it; delete the file to start again");
    if (line.rfind(kMagicV3, 0) == 0)
      throw InputError(path +
                       ":1: a partial file of an older pkmfe (format 3, without the constraint "
                       "singularities): cannot resume it; delete the file to start again");
    throw InputError(path + ":1: not a pkmfe sweep partial file (bad first line)");
  }
  std::map<std::string, std::string> keys;
  for (;;) {
    if (!lines.next(line)) throw InputError(lines.where() + "partial file ends inside its header");
    if (line.rfind("# ", 0) != 0) break;
    const std::size_t colon = line.find(": ");
    if (colon == std::string::npos)
      throw InputError(lines.where() + "bad header line '" + line + "'");
    keys[line.substr(2, colon - 2)] = line.substr(colon + 2);
  }
  const int header_line = lines.lineno();
  for (const char* k : {"pkmfe_version", "input_sha256", "parameters", "grid", "modes",
                        "formulation", "mass", "beam"})
    if (!keys.count(k))
      throw InputError(path + ":" + std::to_string(header_line) + ": header key '" + k +
                       "' missing");
  h.version = keys["pkmfe_version"];
  h.parameters = keys["parameters"];
  h.input = keys["input"];
  h.input_sha256 = keys["input_sha256"];
  h.grid = keys["grid"];
  h.formulation = keys["formulation"];
  h.mass = keys["mass"];
  h.beam = keys["beam"];
  try {
    std::size_t used = 0;
    h.modes = std::stoi(keys["modes"], &used);
    if (used != keys["modes"].size() || h.modes < 1) throw std::invalid_argument("modes");
  } catch (const std::exception&) {
    throw InputError(path + ": header key 'modes': expected an integer >= 1, got '" +
                     keys["modes"] + "'");
  }
  if (line != column_header(h.modes))
    throw InputError(lines.where() + "bad column header (expected '" + column_header(h.modes) +
                     "')");
}

/// A finite number field ("where" is "PATH:LINE: "); empty gives NaN when allowed.
double partial_number(const std::string& where, const std::string& s, const char* what,
                      bool allow_empty) {
  if (s.empty()) {
    if (allow_empty) return std::numeric_limits<double>::quiet_NaN();
    throw InputError(where + what + ": missing value");
  }
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || !std::isfinite(v))
    throw InputError(where + what + ": bad number '" + s + "'");
  return v;
}

/// A 0/1 field.
bool partial_flag(const std::string& where, const std::string& s, const char* what) {
  if (s != "0" && s != "1") throw InputError(where + what + ": expected 0 or 1");
  return s == "1";
}

/// The point of a row's fields (row_fields(modes) of them, the checksum checked), its pose from
/// the grid; throws InputError for an index outside the grid, a pose not the grid's, or a row
/// that contradicts itself (frequencies at an unreachable or failed pose, none at a computed
/// one).
SweepPoint partial_point(const std::string& where, const std::vector<std::string>& f,
                         const SweepGrid& grid, int modes) {
  const int n = grid.size();
  const double idx = partial_number(where, f[0], "index", false);
  if (idx != std::floor(idx) || idx < 0 || idx >= n)
    throw InputError(where + "index '" + f[0] + "' outside the grid (" + std::to_string(n) +
                     " poses)");
  SweepPoint p;
  p.index = static_cast<int>(idx);
  p.pose = grid.pose(p.index);
  p.rotation_z = grid.rotation_z(p.index);
  const double x[4] = {
      partial_number(where, f[1], "x", false), partial_number(where, f[2], "y", false),
      partial_number(where, f[3], "z", false), partial_number(where, f[4], "rot_z", false)};
  const double g[4] = {p.pose.position.x(), p.pose.position.y(), p.pose.position.z(), p.rotation_z};
  for (int k = 0; k < 4; ++k)
    if (std::abs(x[k] - g[k]) > 1e-9)
      throw InputError(where + "pose of index " + f[0] + " is not the grid's (another grid?)");
  p.reachable = partial_flag(where, f[5], "reachable");
  p.status = partial_flag(where, f[6], "ok") ? Status::ok : Status::failed;
  p.singular = partial_flag(where, f[7], "singular");
  int nf = 0;
  while (nf < modes && !f[8 + nf].empty()) ++nf;
  for (int k = nf; k < modes; ++k)
    if (!f[8 + k].empty()) throw InputError(where + "f" + std::to_string(k + 1) + " after a gap");
  p.frequencies_hz.resize(nf);
  for (int k = 0; k < nf; ++k) p.frequencies_hz(k) = partial_number(where, f[8 + k], "f", false);
  p.kmin = partial_number(where, f[8 + modes], "kmin", true);
  int c = 9 + modes;
  bool any_kinematics = false;
  for (const KinematicMeasureField& k : kinematic_measure_fields()) {
    p.kinematics.*k.value = partial_number(where, f[c++], k.name, true);
    any_kinematics = any_kinematics || !std::isnan(p.kinematics.*k.value);
  }
  p.kinematics.direct_singular = partial_flag(where, f[c++], "direct_singular");
  p.kinematics.inverse_singular = partial_flag(where, f[c++], "inverse_singular");
  p.kinematics.constraint_singular = partial_flag(where, f[c++], "constraint_singular");
  p.reason = f[c++];
  p.message = f[c];
  if (!p.reachable && (nf > 0 || !p.ok() || p.singular || !std::isnan(p.kmin) || any_kinematics ||
                       p.kinematics.singular()))
    throw InputError(where + "an unreachable pose with results");
  if (p.reachable && !p.ok() && nf > 0) throw InputError(where + "a failed pose with frequencies");
  if (p.reachable && p.ok() && nf == 0) throw InputError(where + "a computed pose without f1");
  return p;
}

/// Opens a partial file for reading: a regular file (not a symbolic link, device, FIFO or
/// directory) of at most `limit` bytes; its contents. Throws InputError.
std::string read_bounded_regular_file(const std::string& path, std::uint64_t limit) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0)
    throw InputError(path + ": cannot open sweep partial file: " + std::strerror(errno));
  if (!S_ISREG(st.st_mode))
    throw InputError(path + ": not a regular file (" +
                     (S_ISLNK(st.st_mode)   ? "a symbolic link"
                      : S_ISDIR(st.st_mode) ? "a directory"
                                            : "a device, FIFO or socket") +
                     "): refusing to resume from it; delete it to start again");
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": cannot open sweep partial file: " + std::strerror(errno));
  std::string text;
  try {
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
      throw InputError(path + ": not a regular file: refusing to resume from it");
    if (static_cast<std::uint64_t>(st.st_size) > limit)
      throw InputError(path + ": " + std::to_string(st.st_size) +
                       " bytes, more than a partial file of this grid can hold (" +
                       std::to_string(limit) + "): refusing to resume from it");
    text.resize(static_cast<std::size_t>(st.st_size));
    std::size_t got = 0;
    while (got < text.size()) {
      const ssize_t r = ::read(fd, &text[got], text.size() - got);
      if (r < 0 && errno == EINTR) continue;
      if (r < 0) throw InputError(path + ": cannot read: " + std::strerror(errno));
      if (r == 0) break;  // shrank meanwhile
      got += static_cast<std::size_t>(r);
    }
    text.resize(got);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  return text;
}

/// Does the row's last field hold the CRC-32 of the text before it?
bool row_checksum_ok(const std::string& line) {
  const std::size_t comma = line.rfind(',');
  if (comma == std::string::npos || line.size() - comma - 1 != 8) return false;
  return line.compare(comma + 1, 8, hex8(crc32_of(line.substr(0, comma)))) == 0;
}

}  // namespace

std::uint64_t sweep_partial_size_limit(const SweepGrid& grid, int modes) {
  return kPartialHeaderBytes + static_cast<std::uint64_t>(grid.size()) *
                                   (kPartialRowBytes + 32u * static_cast<std::uint64_t>(modes));
}

SweepPartial read_sweep_partial(const std::string& path, const SweepGrid& grid, int modes) {
  const std::string text =
      read_bounded_regular_file(path, sweep_partial_size_limit(grid, std::max(modes, 1)));

  SweepPartial out;
  std::size_t end = text.size();
  if (!text.empty() && text.back() != '\n') {
    end = text.rfind('\n');
    end = end == std::string::npos ? 0 : end + 1;
    out.truncated_tail = true;  // the fragment after the last '\n' is ignored
  }
  PartialLines lines(path, text, end);
  std::string line;
  read_partial_header(lines, out.header, line);

  const int nmodes = out.header.modes;
  const int ncols = row_fields(nmodes);
  std::set<int> seen;
  std::vector<std::string> f;
  while (lines.next(line)) {
    if (line.empty()) continue;
    try {
      if (!row_checksum_ok(line)) throw InputError(lines.where() + "bad checksum");
      if (!split_csv(line, f) || static_cast<int>(f.size()) != ncols)
        throw InputError(lines.where() + "bad row: expected " + std::to_string(ncols) + " fields");
      SweepPoint p = partial_point(lines.where(), f, grid, nmodes);
      if (!seen.insert(p.index).second)
        throw InputError(lines.where() + "index " + f[0] + " appears twice");
      out.points.push_back(std::move(p));
    } catch (const InputError& e) {
      if (out.bad_rows == 0) out.first_bad = e.what();
      ++out.bad_rows;  // skipped: its pose is computed again
    }
  }
  return out;
}

SweepPartialWriter::SweepPartialWriter(const std::string& path, const SweepPartialHeader& h,
                                       const std::vector<SweepPoint>& points)
    : path_(path), modes_(h.modes) {
  std::string text = std::string(kMagic) + "\n";
  text += "# pkmfe_version: " + h.version + "\n";
  text += "# input: " + h.input + "\n";
  text += "# input_sha256: " + h.input_sha256 + "\n";
  text += "# parameters: " + h.parameters + "\n";
  text += "# grid: " + h.grid + "\n";
  text += "# modes: " + std::to_string(h.modes) + "\n";
  text += "# formulation: " + h.formulation + "\n";
  text += "# mass: " + h.mass + "\n";
  text += "# beam: " + h.beam + "\n";
  text += column_header(h.modes) + "\n";
  for (const SweepPoint& p : points) text += sweep_partial_row(p, modes_);
  write_file_atomic(path_, text);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) throw InputError(path_ + ": cannot write: " + std::strerror(errno));
  last_sync_ = now_s();
}

SweepPartialWriter::~SweepPartialWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void SweepPartialWriter::append(const SweepPoint& p) {
  if (fd_ < 0) throw InputError(path_ + ": cannot write: the partial file is closed");
  const std::string row = sweep_partial_row(p, modes_);
  // O_APPEND + one write: the row lands whole at the end (a short write on a full disk is
  // completed by the loop, or reported).
  const char* data = row.data();
  std::size_t left = row.size();
  while (left > 0) {
    const ssize_t w = ::write(fd_, data, left);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw InputError(path_ + ": cannot write: " + std::strerror(errno));
    }
    data += w;
    left -= static_cast<std::size_t>(w);
  }
  const double t = now_s();
  if (t - last_sync_ > 1.0) {
    ::fdatasync(fd_);
    last_sync_ = t;
  }
}

void SweepPartialWriter::close() {
  if (fd_ < 0) return;
  ::fdatasync(fd_);
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0) throw InputError(path_ + ": cannot write: " + std::strerror(errno));
}

}  // namespace pkmfe
