#pragma once
/// \file sundials_driver.hpp
/// The SUNDIALS integrators (IDA, CVODE) of M z'' + C z' + K z = f(t) on one frozen
/// configuration or on a sequence of them (private; used by solver/transient.cpp and
/// studies/trajectory_response.cpp).
#include <memory>
#include <pkmfe/elements/types.hpp>
#include <pkmfe/solver/detail/linear_dynamics.hpp>
#include <pkmfe/solver/detail/recorder.hpp>
#include <pkmfe/solver/detail/segment_load.hpp>
#include <pkmfe/solver/transient.hpp>
#include <vector>

namespace pkmfe {
namespace detail {

/// Integrates from the state (z, v) at bounds.front() to bounds.back(), restarting at every
/// bound, recording the output times in (front, back] (and front itself if record_start).
/// Returns false on failure with res.status (failed: the integrator could not be set up;
/// not_converged: it gave up) and res.message set; z, v are the reduced state at the end.
bool integrate_sundials(TransientMethod method, LinearDynamics& ld, SegmentLoad& load,
                        const std::vector<double>& bounds, const std::vector<double>& outs, VecX& z,
                        VecX& v, const TransientOptions& o, Recorder& rec, TransientResult& res,
                        bool record_start);

/// A SUNDIALS integrator kept across calls: run() integrates over bounds like
/// integrate_sundials(); with carry_on it continues from where the previous run() stopped, with
/// its BDF history (z, v must be that run's end state), the new matrices and load swapped in,
/// instead of restarting at order 1: for configurations that change by small steps. The
/// statistics of res.stats are accumulated (steps, evaluations, test failures).
class SundialsDriver {
 public:
  /// `method` ida or cvode over n reduced unknowns; `o` must outlive the driver.
  SundialsDriver(TransientMethod method, int n, const TransientOptions& o);
  ~SundialsDriver();
  SundialsDriver(const SundialsDriver&) = delete;
  SundialsDriver& operator=(const SundialsDriver&) = delete;
  bool run(LinearDynamics& ld, SegmentLoad& load, const std::vector<double>& bounds,
           const std::vector<double>& outs, VecX& z, VecX& v, Recorder& rec, TransientResult& res,
           bool record_start, bool carry_on);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace detail
}  // namespace pkmfe
