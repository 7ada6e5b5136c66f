#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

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
  const int fd = ::mkstemp(name.data());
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
