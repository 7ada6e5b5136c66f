#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/io/output/output_lock.hpp>
#include <string>
#include <system_error>

namespace pkmfe {

namespace fs = std::filesystem;

namespace {

/// The pid written in a lock file by its holder ("?" if it cannot be read).
std::string holder_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string s = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.empty() || s.find_first_not_of("0123456789") != std::string::npos ? "?" : s;
}

/// Is `name` one of the temporaries of this library: ".X.tmp.XXXXXX" or ".pkmfe-probe.XXXXXX"?
bool is_own_temporary(const std::string& name) {
  if (name.size() < 8 || name[0] != '.') return false;
  const std::string tail = name.substr(name.size() - 7);  // ".XXXXXX"
  if (tail[0] != '.') return false;
  const std::string head = name.substr(0, name.size() - 7);
  if (head == ".pkmfe-probe") return true;
  return head.size() > 5 && head.compare(head.size() - 4, 4, ".tmp") == 0;
}

}  // namespace

int remove_stale_temporaries(const std::string& dir) {
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& p = it->path();
    if (!is_own_temporary(p.filename().string())) continue;
    if (!it->is_regular_file(ec) || it->is_symlink(ec)) continue;
    std::error_code rm;
    if (fs::remove(p, rm)) ++removed;
  }
  return removed;
}

OutputLock::OutputLock(const std::string& dir) : path_((fs::path(dir) / ".pkmfe.lock").string()) {
  prepare_output_dir(dir);
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0) throw InputError(path_ + ": cannot lock: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string pid = holder_pid(fd_);
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw InputError(path_ + ": in use by pid " + pid + " (another pkmfe run writes into " + dir +
                       "; wait for it or choose another --out)");
    throw InputError(path_ + ": cannot lock: " + std::strerror(err));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // The lock holds without the pid; a second run then says "pid ?".
  }
  remove_stale_temporaries(dir);
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace pkmfe
