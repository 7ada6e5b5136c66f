#pragma once
/// \file modal_superposition.hpp
/// Modal superposition of M z'' + C z' + K z = f(t) (private; the method `modal` of
/// solve_transient): the first k mass-normalised modes, each oscillator q_i'' + 2 zeta_i w_i q_i'
/// + w_i^2 q_i = phi_i' f(t) stepped exactly for loads linear between consecutive sample times,
/// plus (optionally) the static correction of the truncated modes (mode-acceleration method):
/// z = Phi q + (K^-1 - Phi W^-2 Phi') f(t).
#include <pkmfe/elements/types.hpp>
#include <pkmfe/solver/detail/recorder.hpp>
#include <pkmfe/solver/detail/segment_load.hpp>
#include <pkmfe/solver/status.hpp>
#include <pkmfe/solver/transient.hpp>
#include <string>
#include <vector>

namespace pkmfe {

class System;

namespace detail {

/// Lowest `k` mass-normalised modes of (K, M) over z (n reduced unknowns): dense for k >= n,
/// else Lanczos. Phi is n x min(k, n), omega (rad/s) the circular frequencies, ascending.
/// Returns Status::ok, or the failure with `message` set.
Status reduced_modes(System& system, const SparseMat& K, const SparseMat& M, int k, MatX& Phi,
                     VecX& omega, std::string& message);

/// Integrates from (z0, v0) at bounds.front() over the segments of `bounds` with the modes
/// (Phi, omega) of the system's K and M, recording every output time. Returns false with
/// res.status (mechanism: a zero-frequency mode; not_positive_definite: K for the static
/// correction) and res.message set; else res.z_end, res.v_end and res.stats.steps are set.
bool integrate_modal(System& system, const MatX& Phi, const VecX& omega, SegmentLoad& load,
                     const std::vector<double>& bounds, const std::vector<double>& outs,
                     const VecX& z0, const VecX& v0, const TransientOptions& o, Recorder& rec,
                     TransientResult& res);

}  // namespace detail
}  // namespace pkmfe
