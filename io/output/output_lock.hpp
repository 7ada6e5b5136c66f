#pragma once
/// \file output_lock.hpp
/// One run at a time per output directory: every command that writes into --out DIR takes an
/// advisory lock (flock(2), exclusive, non-blocking) on DIR/.pkmfe.lock and writes its pid
/// there. A second run on the same directory fails at once instead of interleaving its files
/// with the first one's. Under the lock, the temporaries left in DIR by a killed earlier run
/// (".NAME.tmp.XXXXXX" of write_file_atomic(), ".pkmfe-probe.XXXXXX") are removed.
#include <string>

namespace pkmfe {

/// The lock of an output directory, held for the lifetime of the object (the kernel releases
/// it when the process ends, however it ends). The lock file itself stays.
class OutputLock {
 public:
  /// prepare_output_dir(dir), then takes the lock and removes stale temporaries. Throws
  /// InputError("DIR/.pkmfe.lock: in use by pid N (another pkmfe run writes into DIR)") when
  /// another process holds it, InputError("DIR/.pkmfe.lock: cannot lock: reason") otherwise.
  explicit OutputLock(const std::string& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

/// Removes the temporaries of write_file_atomic() and of the directory probe left in `dir`
/// (by a run that was killed); returns how many were removed. Only for a directory this
/// process has locked (OutputLock does it).
int remove_stale_temporaries(const std::string& dir);

}  // namespace pkmfe
