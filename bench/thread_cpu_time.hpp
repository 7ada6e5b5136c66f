#pragma once
/// \file thread_cpu_time.hpp
/// CPU time of the calling thread for the benchmarks: the machine is shared, so wall-clock time
/// would count the other processes.
#include <ctime>

namespace pkmfe::bench {

/// CPU time of this thread, s.
inline double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace pkmfe::bench
