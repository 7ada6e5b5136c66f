/// \file trajectory_response.cpp
/// Elastic response of a PKM moving along a trajectory (see trajectory_response.hpp): the
/// set-up of the poses and the integrator, per update interval the new K, M and rigid-motion
/// load and the SUNDIALS run over it, then the platform's deviation and its settling.
#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/solver/detail/linear_dynamics.hpp>
#include <pkmfe/solver/detail/modal_superposition.hpp>
#include <pkmfe/solver/detail/recorder.hpp>
#include <pkmfe/solver/detail/segment_load.hpp>
#include <pkmfe/solver/detail/sundials_driver.hpp>
#include <pkmfe/studies/trajectory_response.hpp>
#include <sstream>

namespace pkmfe {

namespace {

using Clock = std::chrono::steady_clock;

/// Rotation vector of the rigid rotation that best maps points a (centred) onto points b
/// (centred), Kabsch; for (nearly) collinear points the smallest rotation turning the line.
Vec3 fitted_rotation(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  const std::size_t n = a.size();
  if (n < 2) return Vec3::Zero();
  Vec3 ca = Vec3::Zero(), cb = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    ca += a[i];
    cb += b[i];
  }
  ca /= static_cast<double>(n);
  cb /= static_cast<double>(n);
  Mat3 H = Mat3::Zero();
  for (std::size_t i = 0; i < n; ++i) H += (a[i] - ca) * (b[i] - cb).transpose();
  Eigen::JacobiSVD<Mat3> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec3 s = svd.singularValues();
  if (!(s(0) > 0.0)) return Vec3::Zero();
  if (s(1) < 1e-9 * s(0)) {
    // Collinear: rotate the principal direction only.
    const Vec3 da = svd.matrixU().col(0);
    Vec3 db = svd.matrixV().col(0);
    if (da.dot(db) < 0) db = -db;
    const Eigen::AngleAxisd aa(Eigen::Quaterniond::FromTwoVectors(da, db));
    return aa.angle() * aa.axis();
  }
  Mat3 D = Mat3::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Mat3 R = svd.matrixV() * D * svd.matrixU().transpose();
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

/// Points whose motion defines a body's rotation: its centre of mass and attached nodes.
std::vector<Vec3> body_points(const Model& m, int b) {
  std::vector<Vec3> p{m.bodies()[b].com};
  for (int i : m.bodies()[b].nodes) p.push_back(m.nodes()[i].x);
  return p;
}

/// g on the translations of every node and free body (full unknowns), m/s^2.
VecX gravity_field(const Model& model, const System& system, const Vec3& g) {
  VecX grav = VecX::Zero(system.full_dofs());
  for (int i = 0; i < static_cast<int>(model.nodes().size()); ++i)
    for (int d = 0; d < 3; ++d) grav(system.dof(DofOwner::node(i), d)) = g(d);
  for (int b = 0; b < static_cast<int>(model.bodies().size()); ++b)
    if (!model.bodies()[b].fixed)
      for (int d = 0; d < 3; ++d) grav(system.dof(DofOwner::body(b), d)) = g(d);
  return grav;
}

}  // namespace

VecX rigid_motion_load(const Family& family, const Trajectory& trajectory, const Model& model,
                       const System& system, double t, const TrajectoryResponseOptions& o) {
  const int nfull = system.full_dofs();
  VecX acc = VecX::Zero(nfull);
  const double T = trajectory.duration();
  const double h = o.fd_step;
  const int nn = static_cast<int>(model.nodes().size());
  const int nb = static_cast<int>(model.bodies().size());
  std::vector<Vec3> omega(nb, Vec3::Zero());
  if (t < T && T > 0.0) {
    // Central differences on a stencil inside the move (one-sided at its ends).
    const double tc = T > 2 * h ? std::min(std::max(t, h), T - h) : 0.5 * T;
    const double hh = T > 2 * h ? h : 0.5 * T;
    Model m0 = model, mm = model, mp = model;
    family.update(m0, trajectory.at(tc).pose);
    family.update(mm, trajectory.at(tc - hh).pose);
    family.update(mp, trajectory.at(tc + hh).pose);
    const double ih2 = 1.0 / (hh * hh);
    for (int i = 0; i < nn; ++i) {
      const Vec3 a = (mp.nodes()[i].x - 2.0 * m0.nodes()[i].x + mm.nodes()[i].x) * ih2;
      for (int d = 0; d < 3; ++d) acc(system.dof(DofOwner::node(i), d)) = a(d);
    }
    for (int b = 0; b < nb; ++b) {
      if (model.bodies()[b].fixed) continue;
      const Vec3 a = (mp.bodies()[b].com - 2.0 * m0.bodies()[b].com + mm.bodies()[b].com) * ih2;
      const auto p0 = body_points(m0, b);
      const Vec3 fp = fitted_rotation(p0, body_points(mp, b));
      const Vec3 fm = fitted_rotation(p0, body_points(mm, b));
      const Vec3 alpha = (fp + fm) * ih2;
      omega[b] = (fp - fm) / (2.0 * hh);
      for (int d = 0; d < 3; ++d) {
        acc(system.dof(DofOwner::body(b), d)) = a(d);
        acc(system.dof(DofOwner::body(b), 3 + d)) = alpha(d);
      }
    }
  }
  const VecX grav = gravity_field(model, system, o.gravity);
  VecX f = system.M_full() * (grav - acc);
  if (o.gyroscopic)
    for (int b = 0; b < nb; ++b) {
      const Vec3 w = omega[b];
      const Vec3 g = w.cross(model.bodies()[b].inertia * w);
      for (int d = 0; d < 3; ++d) f(system.dof(DofOwner::body(b), 3 + d)) -= g(d);
    }
  return f;
}

namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

TransientOptions TrajectoryResponseOptions::default_integrator() {
  TransientOptions o;
  o.dt_out = 1e-3;
  o.rtol = 1e-6;
  o.atol = 1e-10;
  o.modes = 10;
  return o;
}

void TrajectoryResponseOptions::validate() const {
  auto reject = [](const char* key, const std::string& what, const std::string& value) {
    throw InputError(std::string(key) + ": " + what + " (got " + value + ")");
  };
  if (integrator.method == TransientMethod::modal)
    reject("method", "modal is not available along a trajectory (K and M change): use ida or cvode",
           to_string(integrator.method));
  if (!(integrator.dt_out > 0.0)) reject("dt_out", "must be > 0 s", number_text(integrator.dt_out));
  if (!(settle_window >= 0.0))
    reject("settle_window", "must be >= 0 s", number_text(settle_window));
  if (!(update_interval >= 0.0))
    reject("update_interval", "must be >= 0 s", number_text(update_interval));
  if (!(update_tolerance >= 0.0) || !std::isfinite(update_tolerance))
    reject("update_tolerance", "must be >= 0 (m or rad; 0: fixed updates)",
           number_text(update_tolerance));
  if (!(fd_step > 0.0)) reject("fd_step", "must be > 0 s", number_text(fd_step));
  if (!(settle_tolerance > 0.0))
    reject("settle_tolerance", "must be > 0 m", number_text(settle_tolerance));
  if (!gravity.allFinite())
    reject("gravity", "must be finite",
           "[" + number_text(gravity.x()) + ", " + number_text(gravity.y()) + ", " +
               number_text(gravity.z()) + "]");
  if (integrator.snapshot_every < 0)
    reject("snapshot_every", "must be >= 0", std::to_string(integrator.snapshot_every));
}

namespace {

/// Checks the options (TrajectoryResponseOptions::validate, then the integrator's
/// TransientOptions::validate over the whole run; InputError naming the option); returns the
/// end time, s.
double checked_end_time(const Trajectory& trajectory, const TrajectoryResponseOptions& o) {
  auto bad = [](const std::string& w) { throw InputError("trajectory response: " + w); };
  try {
    o.validate();
  } catch (const InputError& e) {
    bad(e.what());
  }
  const double T = trajectory.duration();
  const double t_end = T + o.settle_window;
  if (!(t_end > 0.0)) bad("the trajectory has zero duration and settle_window is 0");
  if (t_end / o.integrator.dt_out > 1e7) bad("more than 10 million output times: raise dt_out");
  TransientOptions to = o.integrator;
  to.t_end = t_end;
  try {
    to.validate();
  } catch (const InputError& e) {
    bad(e.what());
  }
  return t_end;
}

/// Update times: the grid of interval ui over [0, t_end), the stop T and the end; with
/// `adaptive`, none after the stop (the pose and the load are constant there).
std::vector<double> update_times(double T, double t_end, double ui, bool adaptive) {
  std::vector<double> up;
  const double last = adaptive ? std::min(T, t_end) : t_end;
  for (long k = 0; k * ui < last - 1e-12 * t_end; ++k) up.push_back(k * ui);
  up.push_back(T);
  up.push_back(t_end);
  std::sort(up.begin(), up.end());
  up.erase(std::unique(up.begin(), up.end(),
                       [&](double a, double b) { return std::abs(a - b) <= 1e-12 * t_end; }),
           up.end());
  if (up.size() > 1 && up[0] > 0.0) up.insert(up.begin(), 0.0);
  return up;
}

/// The options of the interval runs: the integrator's, to t_end, the platform body's 6
/// unknowns recorded.
TransientOptions interval_options(const TrajectoryResponseOptions& o, const System& sys, int pb,
                                  double t_end) {
  TransientOptions to = o.integrator;
  to.t_end = t_end;
  to.record.clear();
  for (int d = 0; d < 6; ++d) to.record.push_back(sys.dof(DofOwner::body(pb), d));
  return to;
}

/// One run along the trajectory: the moving model and its System, the integrator state and
/// the transient record of the platform body. Methods that return false have set the result's
/// status and message.
struct TrajectoryRun {
  const Family& family;
  const Trajectory& trajectory;
  const SystemOptions& so;
  const TrajectoryResponseOptions& o;
  TrajectoryResponseResult& res;
  const double T, t_end;
  const Pose start;
  Model model;
  System sys;
  const int pb;  ///< the platform body
  const TransientOptions to;
  const Vec3 com0_minus_p0;
  const Mat3 R0;
  const std::vector<double> up;    ///< update times (load re-evaluations)
  const std::vector<double> outs;  ///< output times
  TransientResult tr;
  detail::Recorder rec;
  VecX z, v;  ///< reduced elastic state
  int rebuilds0 = 0;
  std::size_t next_out = 0;
  std::unique_ptr<detail::SundialsDriver> driver;
  bool carry_on = false;  // continue with the integrator's history across updates
  /// The matrices of the last evaluation with their factorisations, kept across the update
  /// times that do not re-evaluate them (adaptive updates); its counters already added.
  std::unique_ptr<detail::LinearDynamics> ld;
  long ld_setups = 0, ld_solves = 0;
  Pose evaluated;  ///< the pose of the last evaluation of K, M and T
  /// The rigid-motion load (reduced) at time f_next_t with the current matrices, for the next
  /// interval when they are kept.
  VecX f_next;
  double f_next_t = -1.0;

  TrajectoryRun(const Family& family_, const Trajectory& trajectory_, const SystemOptions& so_,
                const TrajectoryResponseOptions& o_, double t_end_, TrajectoryResponseResult& res_)
      : family(family_),
        trajectory(trajectory_),
        so(so_),
        o(o_),
        res(res_),
        T(trajectory_.duration()),
        t_end(t_end_),
        start(trajectory_.at(0.0).pose),
        model(family_.build(start)),
        sys(model, so_),
        pb(family_.platform_body(model)),
        to(interval_options(o_, sys, pb, t_end_)),
        com0_minus_p0(model.bodies()[pb].com - start.position),
        R0(start.rotation),
        up(update_times(T, t_end_,
                        o_.update_interval > 0.0 ? o_.update_interval : o_.integrator.dt_out,
                        o_.update_tolerance > 0.0)),
        outs(detail::output_times(t_end_, o_.integrator.dt_out)),
        rec(to, tr, static_cast<int>(outs.size())),
        z(VecX::Zero(sys.reduced_dofs())),
        v(VecX::Zero(sys.reduced_dofs())),
        evaluated(start) {}

  bool fail(Status status, const std::string& message) {
    res.status = status;
    res.message = message;
    return false;
  }

  /// At rest in the static deflection under gravity (the load of the integration at rest).
  bool initial_state() {
    if (!(o.initial_static && o.gravity.norm() > 0.0)) return true;
    const VecX grav = gravity_field(model, sys, o.gravity);
    CholmodFactor& K = sys.stiffness_factor();
    if (!K.ok())
      return fail(Status::not_positive_definite,
                  "trajectory response: static deflection at the start pose: the stiffness "
                  "matrix is not positive definite");
    z = K.solve(sys.reduce(sys.M_full() * grav));
    return true;
  }

  /// Moves the model to the pose at time a and refills the System; if the independent unknowns
  /// changed, carries the state over through x and restarts the integrator.
  bool move_to(double a) {
    const VecX x = sys.expand(z), xv = sys.expand(v);
    try {
      family.update(model, trajectory.at(a).pose);
    } catch (const InputError& e) {
      std::ostringstream s;
      s << "trajectory response: at t = " << a << " s: " << e.what();
      throw InputError(s.str());
    }
    sys.refill(model);
    if (sys.rebuilds() != rebuilds0) {
      // The independent unknowns changed: carry the state over through x.
      rebuilds0 = sys.rebuilds();
      if (so.formulation != Formulation::exact)
        return fail(Status::invalid_input,
                    "trajectory response: the elimination pivots changed along the path; use "
                    "the exact formulation");
      z.resize(sys.reduced_dofs());
      v.resize(sys.reduced_dofs());
      for (int j = 0; j < sys.reduced_dofs(); ++j) {
        z(j) = x(sys.full_index_of_exact(j));
        v(j) = xv(sys.full_index_of_exact(j));
      }
      ++res.rebuilds;
      carry_on = false;  // other unknowns: restart the integrator
    }
    return true;
  }

  /// Whether K, M and T must be re-evaluated at time a: always with fixed updates, else when
  /// the pose has moved by more than update_tolerance since their last evaluation.
  /// At the stop any motion since the last evaluation counts (the settling keeps the matrices).
  bool needs_update(double a) const {
    if (!(o.update_tolerance > 0.0)) return true;
    const Pose p = trajectory.at(a).pose;
    const double moved = (p.position - evaluated.position).norm();
    const double turned = Eigen::AngleAxisd(evaluated.rotation.transpose() * p.rotation).angle();
    const double tol = a >= T - 1e-12 * t_end ? 0.0 : o.update_tolerance;
    return moved > tol || turned > tol;
  }

  /// The rigid-motion load over [a, b], linear between its values at a and b (reduced); the
  /// value at a is the previous interval's at its end when the matrices were kept (`kept`).
  detail::SegmentLoad interval_load(double a, double b, bool kept) {
    const VecX fa = kept && f_next_t == a
                        ? f_next
                        : sys.reduce(rigid_motion_load(family, trajectory, model, sys, a, o));
    MatX F(sys.reduced_dofs(), 2);
    F.col(0) = fa;
    F.col(1) = sys.reduce(rigid_motion_load(family, trajectory, model, sys, b, o));
    f_next = F.col(1);
    f_next_t = b;
    return detail::SegmentLoad(F, {LoadHistory::make_table({a, b}, {1.0, 0.0}),
                                   LoadHistory::make_table({a, b}, {0.0, 1.0})});
  }

  /// Runs the integrator over [a, b] (update k) through the output times `local`, with its
  /// history carried on where allowed; an interval where that fails is redone from a restart.
  bool drive(detail::LinearDynamics& ld, detail::SegmentLoad& load, std::size_t k, double a,
             double b, const std::vector<double>& local) {
    if (!driver || !carry_on)
      driver =
          std::make_unique<detail::SundialsDriver>(o.integrator.method, sys.reduced_dofs(), to);
    const bool carry = carry_on && o.keep_history && o.integrator.method == TransientMethod::ida;
    const VecX z0 = z, v0 = v;
    const int count0 = rec.count;
    const std::size_t snaps0 = tr.snapshots.size();
    bool ok = driver->run(ld, load, {a, b}, local, z, v, rec, tr, k == 0, carry);
    if (!ok && carry) {
      // The history did not survive the change of the matrices (seen with CVODE at tight
      // tolerances): redo the interval from a restart.
      z = z0;
      v = v0;
      rec.count = count0;
      tr.snapshots.resize(snaps0);
      tr.snapshot_time.conservativeResize(static_cast<Eigen::Index>(snaps0));
      tr.status = Status::not_run;
      tr.message.clear();
      driver =
          std::make_unique<detail::SundialsDriver>(o.integrator.method, sys.reduced_dofs(), to);
      ok = driver->run(ld, load, {a, b}, local, z, v, rec, tr, k == 0, false);
    }
    return ok;
  }

  /// The matrices of the current pose (K, M, C, the mass factorisation) for the integrator.
  bool new_matrices() {
    MatX Phi;
    VecX omega;
    if (o.integrator.damping.kind == Damping::Kind::modal) {
      const Status modes = detail::reduced_modes(sys, sys.K(), sys.M(),
                                                 std::min(o.integrator.modes, sys.reduced_dofs()),
                                                 Phi, omega, res.message);
      if (modes != Status::ok) return fail(modes, res.message);
    }
    ld = std::make_unique<detail::LinearDynamics>(sys.K(), sys.M(), o.integrator.damping, Phi,
                                                  omega);
    ld_setups = ld_solves = 0;
    if (!ld->factor_mass(res.message, sys)) return fail(Status::not_positive_definite, res.message);
    rec.set_matrices(sys.T(), sys.K(), sys.M());
    return true;
  }

  /// Integrates update interval k, [a, b], with the load of the current pose and the matrices
  /// of the last evaluation (new ones if `refilled`).
  bool integrate_interval(std::size_t k, double a, double b, bool refilled) {
    detail::SegmentLoad load = interval_load(a, b, !refilled);
    if (refilled && !new_matrices()) return false;
    std::vector<double> local;
    while (next_out < outs.size() && outs[next_out] <= b + 1e-12 * t_end)
      local.push_back(outs[next_out++]);
    bool ok = false;
    try {
      ok = drive(*ld, load, k, a, b, local);
      carry_on = true;
    } catch (const NumericalError& e) {
      tr.status = Status::failed;
      tr.message = std::string("transient: ") + e.what();
    }
    tr.stats.setups += ld->setups() - ld_setups;
    tr.stats.solves += ld->solves() - ld_solves;
    ld_setups = ld->setups();
    ld_solves = ld->solves();
    if (!ok) return fail(tr.status, tr.message);
    return true;
  }

  /// Every update interval: the new pose, its matrices and load, the integration over it.
  bool run_intervals() {
    rebuilds0 = sys.rebuilds();
    for (std::size_t k = 0; k + 1 < up.size(); ++k) {
      const double a = up[k], b = up[k + 1];
      const bool refill = k == 0 || needs_update(a);
      if (k > 0 && refill) {
        if (!move_to(a)) return false;
        evaluated = trajectory.at(a).pose;
      }
      res.updates += refill ? 1 : 0;
      ++res.intervals;
      if (!integrate_interval(k, a, b, refill)) return false;
    }
    if (rec.count != static_cast<int>(outs.size()))
      return fail(Status::failed, "trajectory response: internal error: missing output times");
    const int bad = rec.first_non_finite();
    if (bad >= 0) {
      std::ostringstream s;
      s << "trajectory response: the response is not finite from t = " << tr.time(bad) << " s";
      return fail(Status::non_finite, s.str());
    }
    return true;
  }

  /// The platform reference point: u_P = u_G + theta x (P - G), and the rigid path.
  void platform_deviation() {
    const int nt = static_cast<int>(tr.time.size());
    res.time = tr.time;
    res.kinetic = tr.kinetic;
    res.strain = tr.strain;
    res.snapshots = std::move(tr.snapshots);
    res.snapshot_time = tr.snapshot_time;
    res.deviation.resize(6, nt);
    res.path.resize(3, nt);
    for (int k = 0; k < nt; ++k) {
      const Pose p = trajectory.at(tr.time(k)).pose;
      const Vec3 g_minus_p = p.rotation * R0.transpose() * com0_minus_p0;
      const Vec3 uG = tr.recorded.col(k).head<3>(), th = tr.recorded.col(k).tail<3>();
      res.deviation.col(k).head<3>() = uG + th.cross(-g_minus_p);
      res.deviation.col(k).tail<3>() = th;
      res.path.col(k) = p.position;
    }
  }

  /// The static deflection at the end pose (gravity), centre of the residual vibration.
  bool end_static() {
    if (!(o.gravity.norm() > 0.0)) return true;
    family.update(model, trajectory.at(T).pose);
    sys.refill(model);
    LoadCase lc;
    lc.name = "gravity";
    lc.gravity = o.gravity;
    const StaticResult st = solve_static(sys, lc);
    if (!st.ok())
      return fail(Status::failed,
                  "trajectory response: static deflection at the end pose: " + st.message);
    const Vec6 ub = st.displacement(sys, DofOwner::body(pb));
    const Pose p = trajectory.at(T).pose;
    const Vec3 g_minus_p = p.rotation * R0.transpose() * com0_minus_p0;
    res.end_static = ub.head<3>() + ub.tail<3>().cross(-g_minus_p);
    return true;
  }

  /// Peak deviation during the move, residual amplitude and settling time after it.
  void settling() {
    const int nt = static_cast<int>(res.time.size());
    int last_out = -1;
    for (int k = 0; k < nt; ++k) {
      const double t = res.time(k);
      const Vec3 u = res.deviation.col(k).head<3>();
      if (t <= T + 1e-12 * t_end) {
        if (u.norm() > res.peak_deviation) {
          res.peak_deviation = u.norm();
          res.peak_time = t;
        }
      } else {
        const double r = (u - res.end_static).norm();
        res.residual_amplitude = std::max(res.residual_amplitude, r);
        if (r > o.settle_tolerance) last_out = k;
      }
    }
    if (last_out < 0)
      res.settling_time = 0.0;
    else if (last_out + 1 < nt)
      res.settling_time = res.time(last_out + 1) - T;
    else
      res.settling_time = -1.0;
  }
};

}  // namespace

TrajectoryResponseResult solve_trajectory_response(const Family& family,
                                                   const Trajectory& trajectory,
                                                   const SystemOptions& so,
                                                   const TrajectoryResponseOptions& o) {
  const auto t_start = Clock::now();
  const double t_end = checked_end_time(trajectory, o);
  TrajectoryResponseResult res;
  res.move_end = trajectory.duration();
  TrajectoryRun run(family, trajectory, so, o, t_end, res);
  if (!run.initial_state() || !run.run_intervals()) return res;
  run.platform_deviation();
  if (!run.end_static()) return res;
  run.settling();
  res.stats = run.tr.stats;
  res.stats.wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  res.status = Status::ok;
  return res;
}

}  // namespace pkmfe
