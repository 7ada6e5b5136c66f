#pragma once
/// \file transient_detail.hpp
/// Building blocks of solver/transient.cpp shared with solver/trajectory_response.cpp (not a
/// stable API): the segment-wise load, the frozen-configuration dynamics with its CHOLMOD
/// factorisations, the output recorder and the SUNDIALS driver.
#include <Eigen/Dense>
#include <memory>
#include <pkmfe/solver/cholmod_factor.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/solver/transient.hpp>
#include <string>
#include <vector>

namespace pkmfe {
namespace detail {

constexpr double kPi = 3.14159265358979323846;

/// Loads over the reduced unknowns, f(t) = F g(t), with g linear inside a segment between two
/// consecutive breakpoints (the segment's one-sided limits), or harmonic.
class SegmentLoad {
 public:
  SegmentLoad(MatX F, std::vector<LoadHistory> h) : F_(std::move(F)), h_(std::move(h)) {
    const int L = static_cast<int>(h_.size());
    ga_ = VecX::Zero(L);
    slope_ = VecX::Zero(L);
    g_ = VecX::Zero(L);
  }
  int n() const { return static_cast<int>(F_.rows()); }
  const MatX& F() const { return F_; }
  void set_segment(double a, double b) {
    a_ = a;
    b_ = b;
    const double m = 0.5 * (a + b);
    for (std::size_t i = 0; i < h_.size(); ++i) {
      const double ga = h_[i].value(a);
      ga_(i) = ga;
      slope_(i) = b > a ? 2.0 * (h_[i].value(m) - ga) / (b - a) : 0.0;
    }
  }
  /// Factors g(t) in the current segment (t clamped to it).
  const VecX& g(double t) {
    t = std::min(std::max(t, a_), b_);
    for (std::size_t i = 0; i < h_.size(); ++i) {
      const LoadHistory& h = h_[i];
      if (h.kind == LoadHistory::Kind::harmonic)
        g_(i) = a_ >= h.t0 ? std::sin(2.0 * kPi * h.frequency_hz * (t - h.t0) + h.phase) : 0.0;
      else
        g_(i) = ga_(i) + (t - a_) * slope_(i);
    }
    return g_;
  }
  /// dg/dt in the current segment.
  VecX dg(double t) const {
    VecX d = slope_;
    t = std::min(std::max(t, a_), b_);
    for (std::size_t i = 0; i < h_.size(); ++i) {
      const LoadHistory& h = h_[i];
      if (h.kind == LoadHistory::Kind::harmonic)
        d(i) = a_ >= h.t0 ? 2.0 * kPi * h.frequency_hz *
                                std::cos(2.0 * kPi * h.frequency_hz * (t - h.t0) + h.phase)
                          : 0.0;
    }
    return d;
  }
  void f(double t, Eigen::Ref<VecX> out) {
    if (F_.cols() == 0) {
      out.setZero();
      return;
    }
    out.noalias() = F_ * g(t);
  }
  bool has_harmonic() const {
    for (const auto& h : h_)
      if (h.kind == LoadHistory::Kind::harmonic) return true;
    return false;
  }
  double max_harmonic_hz() const {
    double f = 0.0;
    for (const auto& h : h_)
      if (h.kind == LoadHistory::Kind::harmonic) f = std::max(f, h.frequency_hz);
    return f;
  }

 private:
  MatX F_;
  std::vector<LoadHistory> h_;
  double a_ = 0.0, b_ = 0.0;
  VecX ga_, slope_, g_;
};

/// K, M, C at a frozen configuration and the factorisations the integrators need:
/// M (consistent initial accelerations, CVODE's right-hand side) and A = a K + b M + e C.
class LinearDynamics {
 public:
  LinearDynamics(const SparseMat& K, const SparseMat& M, const Damping& d, const MatX& modes,
                 const VecX& omega)
      : K_(K), M_(M), damping_(d) {
    if (d.kind == Damping::Kind::modal) {
      U_ = M * modes;
      dc_.resize(omega.size());
      for (int i = 0; i < omega.size(); ++i) dc_(i) = 2.0 * d.zeta(omega(i)) * omega(i);
    }
  }

  /// Factorises M; returns false with a message naming the first massless unknown.
  bool factor_mass(std::string& message, const System& system) {
    if (!Mf_.compute(M_)) {
      const int j = Mf_.failed_dof();
      std::string who = "unknown " + std::to_string(j);
      if (j >= 0) {
        // The reduced unknown's largest entry in T names it.
        const SparseMat& T = system.T();
        int best = -1;
        double bv = 0.0;
        for (SparseMat::InnerIterator it(T, j); it; ++it)
          if (std::abs(it.value()) > bv) {
            bv = std::abs(it.value());
            best = static_cast<int>(it.row());
          }
        if (best >= 0) who = system.describe(best);
      }
      message = "transient: the reduced mass matrix is not positive definite (" + who +
                " carries no mass); use mass: consistent or lumped (lumped_translational leaves "
                "rotations massless), or add mass to that unknown";
      return false;
    }
    return true;
  }

  void apply_C(const Eigen::Ref<const VecX>& v, Eigen::Ref<VecX> out) const {
    switch (damping_.kind) {
      case Damping::Kind::none:
        out.setZero();
        break;
      case Damping::Kind::rayleigh:
        out.noalias() = damping_.alpha * (M_ * v);
        out.noalias() += damping_.beta * (K_ * v);
        break;
      case Damping::Kind::modal:
        out.noalias() = U_ * (dc_.asDiagonal() * (U_.transpose() * v));
        break;
    }
  }

  /// Factorises A = a K + b M + e C.
  bool factor(double a, double b, double e) {
    double ak = a, bm = b;
    if (damping_.kind == Damping::Kind::rayleigh) {
      ak += e * damping_.beta;
      bm += e * damping_.alpha;
    }
    A_ = ak * K_ + bm * M_;
    ++setups_;
    if (!Af_.compute(A_)) return false;
    e_ = e;
    if (damping_.kind == Damping::Kind::modal && U_.cols() > 0) {
      W_ = Af_.solve(MatX(U_));
      const int k = static_cast<int>(U_.cols());
      MatX S = MatX::Identity(k, k);
      S.noalias() += (e * dc_).asDiagonal() * (U_.transpose() * W_);
      S_lu_.compute(S);
    }
    return true;
  }

  VecX solve_A(const VecX& r) {
    ++solves_;
    VecX y = Af_.solve(r);
    if (damping_.kind == Damping::Kind::modal && U_.cols() > 0) {
      const VecX s = S_lu_.solve(((e_ * dc_).asDiagonal() * (U_.transpose() * y)).eval());
      y.noalias() -= W_ * s;
    }
    return y;
  }
  VecX solve_M(const VecX& r) const { return Mf_.solve(r); }

  const SparseMat& K() const { return K_; }
  const SparseMat& M() const { return M_; }
  long setups() const { return setups_; }
  long solves() const { return solves_; }

 private:
  const SparseMat& K_;
  const SparseMat& M_;
  Damping damping_;
  MatX U_;
  VecX dc_;
  SparseMat A_;
  CholmodFactor Mf_{CholmodFactor::Kind::llt}, Af_{CholmodFactor::Kind::llt};
  MatX W_;
  Eigen::PartialPivLU<MatX> S_lu_;
  double e_ = 0.0;
  long setups_ = 0, solves_ = 0;
};

/// Output bookkeeping shared by the methods: records at each output time the chosen full
/// unknowns x = T z, the energies and (every k-th time) the whole x. The matrices can change
/// between outputs (set_matrices) when the configuration moves.
struct Recorder {
  const TransientOptions& o;
  TransientResult& r;
  const SparseMat* T = nullptr;
  const SparseMat* K = nullptr;
  const SparseMat* M = nullptr;
  SparseMat Trec;  // record rows of T
  int count = 0;
  double t_end = 0.0;

  Recorder(const TransientOptions& o_, TransientResult& r_, int n_out)
      : o(o_), r(r_), t_end(o_.t_end) {
    const int nr = static_cast<int>(o.record.size());
    r.time.resize(n_out);
    r.recorded.resize(nr, n_out);
    r.recorded_velocity.resize(nr, n_out);
    r.kinetic.resize(n_out);
    r.strain.resize(n_out);
    r.load_power.resize(n_out);
  }

  void set_matrices(const SparseMat& T_, const SparseMat& K_, const SparseMat& M_) {
    T = &T_;
    K = &K_;
    M = &M_;
    const int nr = static_cast<int>(o.record.size());
    std::vector<Eigen::Triplet<double>> trip;
    std::vector<std::vector<int>> rows_of(T_.rows());
    for (int i = 0; i < nr; ++i) rows_of[o.record[i]].push_back(i);
    for (int c = 0; c < T_.outerSize(); ++c)
      for (SparseMat::InnerIterator it(T_, c); it; ++it)
        for (int i : rows_of[it.row()]) trip.emplace_back(i, c, it.value());
    Trec.resize(nr, T_.cols());
    Trec.setFromTriplets(trip.begin(), trip.end());
  }

  void record(double t, const VecX& z, const VecX& v, const VecX& f) {
    if (count >= r.time.size()) return;
    const int k = count++;
    r.time(k) = t;
    r.recorded.col(k) = Trec * z;
    r.recorded_velocity.col(k) = Trec * v;
    r.kinetic(k) = 0.5 * v.dot(*M * v);
    r.strain(k) = 0.5 * z.dot(*K * z);
    r.load_power(k) = f.dot(v);
    if (o.snapshot_every > 0 && k % o.snapshot_every == 0) {
      r.snapshots.push_back(*T * z);
      const int ns = static_cast<int>(r.snapshot_time.size());
      r.snapshot_time.conservativeResize(ns + 1);
      r.snapshot_time(ns) = t;
    }
    if (o.progress) o.progress(t, t_end);
  }
};

/// Integrates from the state (z, v) at bounds.front() to bounds.back(), restarting at every
/// bound, recording the output times in (front, back] (and front itself if record_start).
bool integrate_sundials(TransientMethod method, LinearDynamics& ld, SegmentLoad& load,
                        const std::vector<double>& bounds, const std::vector<double>& outs, VecX& z,
                        VecX& v, const TransientOptions& o, Recorder& rec, TransientResult& res,
                        bool record_start);

/// A SUNDIALS integrator kept across calls: run() integrates over bounds like
/// integrate_sundials(); with carry_on it continues from where the previous run() stopped, with
/// its BDF history (z, v must be that run's end state), the new matrices and load swapped in,
/// instead of restarting at order 1: for configurations that change by small steps.
class SundialsDriver {
 public:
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

/// Lowest `k` mass-normalised modes of (K, M) over z: dense for k >= n, else Lanczos.
bool reduced_modes(System& system, const SparseMat& K, const SparseMat& M, int k, MatX& Phi,
                   VecX& omega, std::string& message);

/// Output times 0, dt_out, ..., t_end.
std::vector<double> output_times(double t_end, double dt_out);

}  // namespace detail

}  // namespace pkmfe
