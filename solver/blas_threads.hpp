#pragma once
/// \file blas_threads.hpp
/// The thread count of the BLAS under CHOLMOD's supernodal kernels, set explicitly.
///
/// pkmfe links the reference BLAS interface (libblas.so.3); Debian's alternatives pick the
/// implementation at run time: the reference (netlib) BLAS, single threaded, or OpenBLAS
/// (libopenblas0-pthread, scripts/install-deps.sh), which by default starts one thread per core
/// in every large enough BLAS call. The policy (docs/architecture.md, "BLAS and threads"):
/// - a single analysis (`pkmfe solve`, one large factorisation): all cores;
/// - a sweep or a batch of design evaluations on W > 1 worker threads: one BLAS thread, so the
///   W workers do not start W x cores threads, and each pose is computed by the same sequence of
///   single-threaded BLAS calls whatever the schedule;
/// - OPENBLAS_NUM_THREADS, when the user set it, wins over both (it is never overridden).
/// The controls are OpenBLAS's `openblas_set_num_threads` / `openblas_get_num_threads`, looked up
/// at run time with dlsym(RTLD_DEFAULT): with another BLAS they are absent and every function
/// here does nothing (no link-time dependency on OpenBLAS). OpenBLAS's count is process-wide:
/// change it only from one thread, outside the parallel region (ScopedBlasThreads).
#include <string>

namespace pkmfe {

/// Whether the loaded BLAS lets us set its thread count (OpenBLAS).
bool blas_threads_controllable();
/// Threads the BLAS uses per call now: OpenBLAS's count, 1 for any other BLAS.
int blas_threads();
/// Whether OPENBLAS_NUM_THREADS is set in the environment (non-empty): then the functions
/// below leave the count alone.
bool blas_threads_set_by_user();
/// Sets the BLAS thread count to `threads` (>= 1) unless the BLAS cannot take it or the user
/// set OPENBLAS_NUM_THREADS; returns whether it changed the setting.
bool set_blas_threads(int threads);
/// set_blas_threads(number of cores): for a single large factorisation (`pkmfe solve`).
void use_all_cores_for_blas();
/// A description of the BLAS, e.g. "OpenBLAS 0.3.21 ... (2 threads)" or "reference BLAS".
std::string blas_description();

/// One BLAS thread for the lifetime of the object when `workers` > 1 (the worker threads of a
/// sweep or an optimisation batch); the previous count is restored by the destructor. Construct
/// it on the thread that starts the workers, before starting them; with workers <= 1 it does
/// nothing.
class ScopedBlasThreads {
 public:
  explicit ScopedBlasThreads(int workers);
  ~ScopedBlasThreads();
  ScopedBlasThreads(const ScopedBlasThreads&) = delete;
  ScopedBlasThreads& operator=(const ScopedBlasThreads&) = delete;

 private:
  int previous_ = 0;  ///< count to restore, 0 when nothing was changed
};

}  // namespace pkmfe
