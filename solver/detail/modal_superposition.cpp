/// \file modal_superposition.cpp
/// Modal superposition with exact oscillator steps and the static correction of the truncated
/// modes; the reduced modes it (and modal damping) uses (see modal_superposition.hpp).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <pkmfe/solver/cholmod_factor.hpp>
#include <pkmfe/solver/detail/modal_superposition.hpp>
#include <pkmfe/solver/eigen_solver.hpp>
#include <pkmfe/solver/system.hpp>

namespace pkmfe {
namespace detail {

namespace {

/// Exact step of q'' + 2 zeta w q' + w^2 q = p0 + s tau over [0, h] (load linear in tau).
struct Oscillator {
  double w = 0.0, zeta = 0.0;
  double h = -1.0;
  double H11 = 1, H12 = 0, H21 = 0, H22 = 1;

  void set_step(double hh) {
    if (hh == h) return;
    h = hh;
    const double zw = zeta * w;
    const double d = zeta * zeta - 1.0;
    double E_C, E_S;  // e^{-zw h} C(h) and e^{-zw h} S(h)
    const double beta = w * std::sqrt(std::abs(d));
    const double bh = beta * h;
    if (bh < 1e-4) {
      // C = 1 -/+ (bh)^2/2, S = h (1 -/+ (bh)^2 / 6): under- (d < 0) or over-damped
      const double sg = d < 0 ? -1.0 : 1.0;
      const double e = std::exp(-zw * h);
      E_C = e * (1.0 + sg * bh * bh / 2.0);
      E_S = e * h * (1.0 + sg * bh * bh / 6.0);
    } else if (d < 0) {
      const double e = std::exp(-zw * h);
      E_C = e * std::cos(bh);
      E_S = e * std::sin(bh) / beta;
    } else {
      const double e1 = std::exp((-zw + beta) * h), e2 = std::exp((-zw - beta) * h);
      E_C = 0.5 * (e1 + e2);
      E_S = 0.5 * (e1 - e2) / beta;
    }
    H11 = E_C + zw * E_S;
    H12 = E_S;
    H21 = -w * w * E_S;
    H22 = E_C - zw * E_S;
  }
  /// Advances (q, qd) over the current h under p(tau) = p0 + (p1 - p0) tau / h.
  void advance(double& q, double& qd, double p0, double p1) const {
    const double w2 = w * w;
    const double s = (p1 - p0) / h;
    const double qp0 = p0 / w2 - 2.0 * zeta * s / (w2 * w);
    const double vp = s / w2;
    const double x0 = q - qp0, v0 = qd - vp;
    q = qp0 + s * h / w2 + H11 * x0 + H12 * v0;
    qd = vp + H21 * x0 + H22 * v0;
  }
};

/// One modal superposition run: the oscillators, the modal load patterns, the static
/// correction and the modal state (q, qd) with its physical image (z, v, f).
class ModalIntegration {
 public:
  ModalIntegration(const MatX& Phi, SegmentLoad& load, Recorder& rec, TransientResult& res)
      : Phi_(Phi), load_(load), rec_(rec), res_(res), k_(static_cast<int>(Phi.cols())) {}

  /// Oscillators, modal loads and static correction; false with the result's status set.
  bool prepare(System& system, const VecX& omega, const TransientOptions& o) {
    const SparseMat& K = system.K();
    if (omega(0) < 1e-6 * std::max(1.0, omega(k_ - 1))) {
      res_.status = Status::mechanism;
      res_.message =
          "transient: modal: mode 1 has zero frequency (a mechanism or a free body): use "
          "method ida or cvode";
      return false;
    }
    osc_.resize(k_);
    for (int i = 0; i < k_; ++i) {
      osc_[i].w = omega(i);
      osc_[i].zeta = o.damping.zeta(omega(i));
    }
    PhiT_F_ = Phi_.transpose() * load_.F();  // modal load patterns, k x L
    // Static correction of the truncated modes: R F = (K^-1 - Phi W^-2 Phi') F.
    correct_ = o.static_correction && k_ < K.rows() && load_.F().cols() > 0;
    if (correct_) {
      CholmodFactor& kf = system.stiffness_factor();
      if (!kf.ok() && !kf.compute(K)) {
        res_.status = Status::not_positive_definite;
        res_.message = "transient: modal: K is not positive definite (static correction)";
        return false;
      }
      RF_ = kf.solve(load_.F());
      RF_.noalias() -= Phi_ * (omega.array().square().inverse().matrix().asDiagonal() * PhiT_F_);
    }
    // Sample times: outputs and segment bounds; harmonic loads sampled at least 32 per period.
    hmax_ = load_.has_harmonic() ? 1.0 / (32.0 * load_.max_harmonic_hz()) : 0.0;
    return true;
  }

  /// The modal initial state of (z0, v0): q = Phi' M z0, qd = Phi' M v0.
  void start(const SparseMat& M, const VecX& z0, const VecX& v0) {
    q_ = Phi_.transpose() * (M * z0);
    qd_ = Phi_.transpose() * (M * v0);
    z_.resize(M.rows());
    v_.resize(M.rows());
    f_.resize(M.rows());
  }

  void run(const std::vector<double>& bounds, const std::vector<double>& outs) {
    std::size_t next_out = 0;
    for (std::size_t s = 0; s + 1 < bounds.size(); ++s) {
      const double b = bounds[s + 1];
      sample_segment(bounds[s], b, outs, next_out);
      if (s + 2 == bounds.size()) {
        physical(b);
        while (next_out < outs.size()) {
          rec_.record(outs[next_out], z_, v_, f_);
          ++next_out;
        }
      }
    }
    res_.z_end = z_;
    res_.v_end = v_;
  }

 private:
  /// z, v and f at time t of the current segment.
  void physical(double t) {
    z_.noalias() = Phi_ * q_;
    v_.noalias() = Phi_ * qd_;
    if (correct_) {
      z_.noalias() += RF_ * load_.g(t);
      v_.noalias() += RF_ * load_.dg(t);
    }
    load_.f(t, f_);
  }

  /// Steps the oscillators from a to b, through the output times in (a, b).
  void sample_segment(double a, double b, const std::vector<double>& outs, std::size_t& next_out) {
    load_.set_segment(a, b);
    double t = a;
    physical(t);
    while (next_out < outs.size() && outs[next_out] <= a + 1e-12 * std::max(1.0, b)) {
      if (rec_.count <= static_cast<int>(next_out)) rec_.record(outs[next_out], z_, v_, f_);
      ++next_out;
    }
    VecX p0 = PhiT_F_ * load_.g(t);
    while (t < b) {
      double tn = b;
      bool is_out = false;
      if (next_out < outs.size() && outs[next_out] < b - 1e-12 * std::max(1.0, b)) {
        tn = outs[next_out];
        is_out = true;
      }
      if (hmax_ > 0.0 && tn - t > hmax_) {
        tn = t + hmax_;
        is_out = false;
      }
      const double h = tn - t;
      const VecX p1 = PhiT_F_ * load_.g(tn);
      for (int i = 0; i < k_; ++i) {
        osc_[i].set_step(h);
        osc_[i].advance(q_(i), qd_(i), p0(i), p1(i));
      }
      ++res_.stats.steps;
      p0 = p1;
      t = tn;
      if (is_out) {
        physical(t);
        rec_.record(t, z_, v_, f_);
        ++next_out;
      }
    }
  }

  const MatX& Phi_;
  SegmentLoad& load_;
  Recorder& rec_;
  TransientResult& res_;
  int k_;
  std::vector<Oscillator> osc_;
  MatX PhiT_F_;  ///< modal load patterns, k x L
  MatX RF_;      ///< static correction of the load patterns, n x L
  bool correct_ = false;
  double hmax_ = 0.0;  ///< largest sample interval (harmonic loads), 0 = none
  VecX q_, qd_, z_, v_, f_;
};

}  // namespace

Status reduced_modes(System& system, const SparseMat& K, const SparseMat& M, int k, MatX& Phi,
                     VecX& omega, std::string& message) {
  const int n = static_cast<int>(K.rows());
  if (k >= n) {
    const MatX Kd(K), Md(M);
    Eigen::GeneralizedSelfAdjointEigenSolver<MatX> es(Kd, Md);
    if (es.info() != Eigen::Success) {
      message = "transient: dense eigen solve failed (is M positive definite?)";
      return Status::failed;
    }
    Phi = es.eigenvectors();
    omega = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  } else {
    EigenOptions eo;
    eo.modes = k;
    const EigenResult er = solve_generalized_eigs(K, M, eo, system.shifted_factor());
    if (!er.ok()) {
      message = "transient: modes: " + er.message;
      return Status::failed;
    }
    Phi = er.eigenvectors;
    omega = er.eigenvalues.cwiseMax(0.0).cwiseSqrt();
  }
  return Status::ok;
}

bool integrate_modal(System& system, const MatX& Phi, const VecX& omega, SegmentLoad& load,
                     const std::vector<double>& bounds, const std::vector<double>& outs,
                     const VecX& z0, const VecX& v0, const TransientOptions& o, Recorder& rec,
                     TransientResult& res) {
  ModalIntegration mi(Phi, load, rec, res);
  if (!mi.prepare(system, omega, o)) return false;
  mi.start(system.M(), z0, v0);
  mi.run(bounds, outs);
  return true;
}

}  // namespace detail
}  // namespace pkmfe
