/// \file blas_threads.cpp
/// OpenBLAS's thread controls found at run time (dlsym with RTLD_DEFAULT searches the libraries
/// already loaded, i.e. libblas.so.3 and what it depends on); absent for any other BLAS.
#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <pkmfe/solver/blas_threads.hpp>
#include <string>
#include <thread>

namespace pkmfe {

namespace {

using SetThreads = void (*)(int);
using GetThreads = int (*)();
using GetConfig = char* (*)();

/// OpenBLAS's entry points, null when the loaded BLAS has none.
struct OpenBlas {
  SetThreads set = nullptr;
  GetThreads get = nullptr;
  GetConfig config = nullptr;
};

const OpenBlas& openblas() {
  static const OpenBlas o = [] {
    OpenBlas r;
    r.set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    r.get = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    r.config = reinterpret_cast<GetConfig>(dlsym(RTLD_DEFAULT, "openblas_get_config"));
    if (r.set == nullptr || r.get == nullptr) r = OpenBlas{};
    return r;
  }();
  return o;
}

}  // namespace

bool blas_threads_controllable() { return openblas().set != nullptr; }

int blas_threads() { return blas_threads_controllable() ? openblas().get() : 1; }

bool blas_threads_set_by_user() {
  const char* v = std::getenv("OPENBLAS_NUM_THREADS");
  return v != nullptr && *v != '\0';
}

bool set_blas_threads(int threads) {
  if (!blas_threads_controllable() || blas_threads_set_by_user() || threads < 1) return false;
  if (openblas().get() == threads) return false;
  openblas().set(threads);
  return true;
}

void use_all_cores_for_blas() {
  set_blas_threads(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
}

std::string blas_description() {
  if (!blas_threads_controllable()) return "reference BLAS (or another without thread control)";
  std::string s = openblas().config != nullptr ? openblas().config() : "OpenBLAS";
  return s + " (" + std::to_string(blas_threads()) + " threads)";
}

ScopedBlasThreads::ScopedBlasThreads(int workers) {
  if (workers <= 1) return;
  const int before = blas_threads();
  if (set_blas_threads(1)) previous_ = before;
}

ScopedBlasThreads::~ScopedBlasThreads() {
  if (previous_ > 0) set_blas_threads(previous_);
}

}  // namespace pkmfe
