#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/output/output.hpp>
#include <system_error>
#include <vector>

namespace pkmfe {

namespace fs = std::filesystem;

namespace {

/// The names of the temporaries being written, for remove_own_temporaries() (a signal
/// handler). A slot is claimed with `busy`, the template written into it and published with
/// `live`, and only then does mkstemp() create the file, filling in the name in the slot itself:
/// a signal at any moment after the file exists finds its name. (Before, the file was created
/// first and tracked after: a signal in between left it behind, seen once in CI.) A signal
/// before mkstemp() filled the name unlinks the template's "XXXXXX" name, which does not exist;
/// a name mkstemp() tried and found taken is a temporary of this pattern in this run's locked
/// output directory.
constexpr int kTempSlots = 16;
constexpr std::size_t kTempNameMax = 4096;
struct TempSlot {
  std::atomic<bool> busy{false};
  std::atomic<bool> live{false};
  char name[kTempNameMax] = {};
};
TempSlot g_temp_slots[kTempSlots];

/// Creates a temporary file from the mkstemp() template `name` (filled in on return) and tracks
/// it for its lifetime, in a slot when one is free and the name fits, untracked otherwise.
class TrackedTemp {
 public:
  explicit TrackedTemp(std::vector<char>& name) {
    const std::size_t n = std::strlen(name.data());
    if (n < kTempNameMax) {
      for (int i = 0; i < kTempSlots; ++i) {
        bool expected = false;
        if (!g_temp_slots[i].busy.compare_exchange_strong(expected, true)) continue;
        std::memcpy(g_temp_slots[i].name, name.data(), n + 1);
        g_temp_slots[i].live.store(true);
        slot_ = i;
        break;
      }
    }
    if (slot_ < 0) {
      fd_ = ::mkstemp(name.data());
      return;
    }
    fd_ = ::mkstemp(g_temp_slots[slot_].name);
    std::memcpy(name.data(), g_temp_slots[slot_].name, n + 1);
  }
  ~TrackedTemp() {
    if (slot_ < 0) return;
    g_temp_slots[slot_].live.store(false);
    g_temp_slots[slot_].busy.store(false);
  }
  TrackedTemp(const TrackedTemp&) = delete;
  TrackedTemp& operator=(const TrackedTemp&) = delete;
  int fd() const { return fd_; }

 private:
  int slot_ = -1;
  int fd_ = -1;
};

}  // namespace

void remove_own_temporaries() noexcept {
  for (TempSlot& s : g_temp_slots)
    if (s.live.load()) ::unlink(s.name);
}

int remove_series(const std::string& dir, const std::string& prefix, const std::string& suffix) {
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() < prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    if (it->is_symlink(ec) || !it->is_regular_file(ec)) continue;
    std::error_code rm;
    if (fs::remove(it->path(), rm)) ++removed;
  }
  return removed;
}

void prepare_output_dir(const std::string& dir) {
  if (dir.empty()) throw InputError("output directory: empty path");
  std::error_code ec;
  const fs::path p(dir);
  if (fs::exists(p, ec)) {
    if (!fs::is_directory(p, ec))
      throw InputError(dir + ": cannot create output directory: a file of that name exists");
  } else {
    fs::create_directories(p, ec);
    if (ec) throw InputError(dir + ": cannot create output directory: " + ec.message());
  }
  // Probe: can a file be created there? (Permission bits alone say little when running as root,
  // and a read-only file system only shows up here.)
  std::string probe = (p / ".pkmfe-probe.XXXXXX").string();
  std::vector<char> name(probe.begin(), probe.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw InputError(dir + ": cannot write to output directory: " + std::strerror(errno));
  ::close(fd);
  ::unlink(name.data());
}

void write_file_atomic(const std::string& path, const std::string& contents) {
  const fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  const std::string tmpl = (dir / ("." + target.filename().string() + ".tmp.XXXXXX")).string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  const TrackedTemp tracked(name);
  const int fd = tracked.fd();
  if (fd < 0) throw InputError(path + ": cannot write: " + std::strerror(errno));
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(name.data());
      throw InputError(path + ": cannot write: " + why);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  // mkstemp creates the file with mode 0600; results are ordinary readable files.
  // (umask() would be process-global state: not for a library.)
  ::fchmod(fd, 0644);
  if (::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(name.data());
    throw InputError(path + ": cannot write: " + why);
  }
  std::error_code ec;
  fs::rename(fs::path(name.data()), target, ec);
  if (ec) {
    ::unlink(name.data());
    throw InputError(path + ": cannot write: " + ec.message());
  }
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string format_exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string csv_quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"')
      out += "\"\"";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out + "\"";
}

std::string file_safe_name(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_';
    out += ok ? c : '_';
  }
  return out.substr(0, 64);
}

}  // namespace pkmfe
