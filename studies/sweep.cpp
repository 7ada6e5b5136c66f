#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/solver/blas_threads.hpp>
#include <pkmfe/studies/sweep.hpp>
#include <pkmfe/studies/sweep_kinematics.hpp>
#include <sstream>
#include <thread>

namespace pkmfe {

namespace {

void check_range(const SweepRange& r, const char* name) {
  if (!std::isfinite(r.min) || !std::isfinite(r.max) || !std::isfinite(r.step))
    throw InputError(std::string("sweep grid ") + name + ": non-finite bound or step");
  if (!(r.step > 0.0)) throw InputError(std::string("sweep grid ") + name + ": step must be > 0");
  if (r.max < r.min) throw InputError(std::string("sweep grid ") + name + ": max < min");
  if ((r.max - r.min) / r.step > 1e7)
    throw InputError(std::string("sweep grid ") + name + ": too many values");
}

/// Computes one pose on the thread's model/system. The System is always built at the same
/// canonical pose (SweepOptions-independent: the family's home pose, or the grid's first
/// reachable pose) and refilled at the pose to compute, so that a pose's result is a function
/// of the pose alone, not of the poses the thread computed before: the elimination tape
/// (pivot choices) depends on the pose it was built at. A refill that had to rebuild the tape
/// (a pivot vanished at this pose) computes the pose on the rebuilt System, which is then
/// discarded, as is a System whose refill threw.
struct Worker {
  Worker(const Family& f, const SweepOptions& o, const Pose& c)
      : family(f), options(o), canonical(c) {}
  const Family& family;
  const SweepOptions& options;
  const Pose canonical;
  std::unique_ptr<Model> model;
  std::unique_ptr<System> system;
  int platform = -1;
  int systems_built = 0;
  int rebuilds_done = 0;  ///< rebuilds of systems already discarded

  void discard() {
    if (system) rebuilds_done += system->rebuilds();
    system.reset();
    model.reset();
  }

  int rebuilds() const { return rebuilds_done + (system ? system->rebuilds() : 0); }

  /// The Model and System at the canonical pose, moved to `pose`.
  void place(const Pose& pose) {
    if (!system) {
      model = std::make_unique<Model>(family.build(canonical));
      system = std::make_unique<System>(*model, options.system);
      platform = family.platform_body(*model);
      ++systems_built;
    }
    family.update(*model, pose);
    system->refill(*model);
  }

  void compute(SweepPoint& pt) {
    const IkResult ik = family.inverse_kinematics(pt.pose);
    pt.reachable = ik.reachable;
    if (!ik.reachable) {
      pt.reason = ik.reason.empty() ? "unreachable" : ik.reason;
      pt.status = Status::ok;
      pt.kmin = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    try {
      place(pt.pose);
    } catch (const std::exception& e) {
      discard();  // the model may be half-updated: start afresh at the next pose
      pt.status = Status::failed;
      pt.message = e.what();
      pt.kmin = std::numeric_limits<double>::quiet_NaN();
      return;
    }

    try {
      analyse(pt);
    } catch (const std::exception& e) {  // a solver threw instead of reporting a status
      pt.status = Status::failed;
      pt.message = e.what();
    }
    if (system && system->rebuilds() > 0) discard();  // its tape is this pose's, not canonical
  }

  /// Cartesian stiffness and natural frequencies on the refilled system.
  void analyse(SweepPoint& pt) {
    const CartesianStiffnessResult ks = cartesian_stiffness(*system, DofOwner::body(platform));
    if (ks.ok()) {
      const Mat3 Ktt = 0.5 * (ks.K.topLeftCorner<3, 3>() + ks.K.topLeftCorner<3, 3>().transpose());
      Eigen::SelfAdjointEigenSolver<Mat3> es(Ktt, Eigen::EigenvaluesOnly);
      pt.kmin = es.eigenvalues()(0);
    } else if (ks.status == Status::mechanism || ks.status == Status::not_positive_definite ||
               ks.status == Status::invalid_input) {
      // invalid_input: some directions at the target are rigidly constrained (a singular
      // compliance); flagged with the reason, as a stiffness that cannot be mapped.
      pt.singular = true;
      pt.kmin = 0.0;
      pt.message = "singular stiffness: " + ks.message;
    } else {  // ill-conditioned, not finite: no answer, not a singularity (f1 = 0)
      pt.status = ks.status;
      pt.message = "cartesian stiffness: " + ks.message;
      return;
    }

    EigenOptions eo;
    eo.modes = options.modes;
    eo.shift = options.shift;
    eo.reuse_stiffness_factor = options.reuse_stiffness_factor;
    const ModalResult mr = solve_modal(*system, eo);
    if (mr.ok()) {
      pt.frequencies_hz = mr.frequencies_hz;
      pt.status = Status::ok;
    } else if (pt.singular) {
      pt.status = Status::ok;  // a mechanism: f1 = 0 by definition, not an error
      pt.frequencies_hz = VecX::Zero(1);
    } else {
      pt.status = Status::failed;
      // The eigensolver's message may already name the analysis.
      pt.message = mr.message.rfind("modal:", 0) == 0 ? mr.message : "modal: " + mr.message;
    }
  }
};

}  // namespace

int SweepRange::count() const { return static_cast<int>(std::floor((max - min) / step + 0.5)) + 1; }

double SweepRange::value(int k) const { return min + k * step; }

void SweepGrid::validate() const {
  check_range(x, "x");
  check_range(y, "y");
  check_range(z, "z");
  if (rotations_z.empty()) throw InputError("sweep grid: no rotations_z");
  for (double r : rotations_z)
    if (!std::isfinite(r)) throw InputError("sweep grid: non-finite rotation_z");
  if (!orientation.allFinite() ||
      (orientation.transpose() * orientation - Mat3::Identity()).norm() > 1e-9)
    throw InputError("sweep grid: orientation is not a rotation matrix");
  const double n = static_cast<double>(nx()) * ny() * nz() * nr();
  if (n > 1e8) throw InputError("sweep grid: too many poses");
}

int SweepGrid::size() const { return nx() * ny() * nz() * nr(); }

void SweepGrid::coordinates(int index, int& ix, int& iy, int& iz, int& ir) const {
  ir = index % nr();
  index /= nr();
  ix = index % nx();
  index /= nx();
  iy = index % ny();
  iz = index / ny();
}

int SweepGrid::index(int ix, int iy, int iz, int ir) const {
  return ir + nr() * (ix + nx() * (iy + ny() * iz));
}

Pose SweepGrid::pose(int index) const {
  int ix, iy, iz, ir;
  coordinates(index, ix, iy, iz, ir);
  Pose p = Pose::from_rotation_z(Vec3(x.value(ix), y.value(iy), z.value(iz)), rotations_z[ir]);
  p.rotation = p.rotation * orientation;
  return p;
}

double SweepGrid::rotation_z(int index) const { return rotations_z[index % nr()]; }

double SweepGrid::cell_volume(int /*index*/) const {
  double w = 1.0;
  for (const SweepRange* r : {&x, &y, &z})
    if (r->count() > 1) w *= r->step;
  return w;
}

void SweepOptions::validate() const {
  if (threads < 0) throw InputError("sweep options: threads must be >= 0");
  if (modes < 1) throw InputError("sweep options: modes must be >= 1");
  if (!std::isfinite(shift)) throw InputError("sweep options: shift must be finite");
  if (max_poses < 0) throw InputError("sweep options: max_poses must be >= 0");
  if (!(singular_ratio >= 0.0 && singular_ratio < 1.0))
    throw InputError("sweep options: singular_ratio must be in [0, 1)");
  kinematics.validate();
}

std::string SweepResult::summary() const {
  std::ostringstream os;
  os << computed << " poses (" << reachable << " reachable, " << singular << " singular, " << failed
     << " failed) in " << seconds << " s on " << threads << " threads (" << poses_per_s
     << " poses/s)";
  if (stopped) os << ", stopped with " << pending << " poses pending";
  return os.str();
}

namespace {

/// Fills res.points with the grid's poses (kmin NaN; skipped when in options.skip); returns
/// the indices to compute, ascending.
std::vector<int> init_points(SweepResult& res, const SweepGrid& grid, const SweepOptions& options) {
  const int n = grid.size();
  res.points.resize(n);
  std::vector<int> todo;
  todo.reserve(n);
  for (int i = 0; i < n; ++i) {
    SweepPoint& pt = res.points[i];
    pt.index = i;
    pt.pose = grid.pose(i);
    pt.rotation_z = grid.rotation_z(i);
    pt.kmin = std::numeric_limits<double>::quiet_NaN();
    if (options.skip.count(i))
      pt.skipped = true;
    else
      todo.push_back(i);
  }
  return todo;
}

/// The pose every worker builds its System at: the family's home pose if reachable, else the
/// grid's first reachable pose (else the home pose: nothing will be built anyway).
Pose canonical_pose(const Family& family, const SweepGrid& grid) {
  const Pose home = family.home_pose();
  if (family.inverse_kinematics(home).reachable) return home;
  for (int i = 0, n = grid.size(); i < n; ++i) {
    const Pose p = grid.pose(i);
    if (family.inverse_kinematics(p).reachable) return p;
  }
  return home;
}

/// The worker threads: as requested (0: the hardware's), at least 1, at most one per pose.
int thread_count(int requested, int limit) {
  int threads = requested;
  if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(threads, std::max(limit, 1)));
}

/// Runs `work` on `threads` threads (on this one when 1) and joins them.
template <class Work>
void run_on_threads(int threads, Work& work) {
  if (threads == 1) {
    work();
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(threads);
  for (int t = 0; t < threads; ++t) pool.emplace_back(std::ref(work));
  for (auto& th : pool) th.join();
}

}  // namespace

SweepResult run_sweep(const Family& family, const SweepGrid& grid, const SweepOptions& options) {
  grid.validate();
  options.validate();

  SweepResult res;
  res.grid = grid;
  res.modes = options.modes;
  const std::vector<int> todo = init_points(res, grid, options);
  const int total = static_cast<int>(todo.size());
  // Poses this run may start: a prefix of todo (indices are handed out in order).
  const int limit = options.max_poses > 0 ? std::min(total, options.max_poses) : total;
  const int threads = thread_count(options.threads, limit);
  res.threads = threads;
  const Pose canonical = canonical_pose(family, grid);
  res.kinematic_reference = sweep_kinematic_reference(family, canonical);

  std::atomic<int> next{0};       // next position in todo to hand out
  std::atomic<bool> stop{false};  // cancelled: hand out no more poses
  std::mutex mutex;               // guards done, progress, error and the totals
  int done = 0;
  std::exception_ptr error;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&t0] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  auto work = [&] {
    Worker w(family, options, canonical);
    try {
      for (;;) {
        if (!stop.load() && options.cancel && options.cancel()) stop.store(true);
        if (stop.load()) break;
        const int k = next.fetch_add(1);
        if (k >= limit) break;
        SweepPoint& pt = res.points[todo[k]];  // each point is written by one thread only
        w.compute(pt);
        add_point_kinematics(family, res.kinematic_reference, options.kinematics, pt);
        std::lock_guard<std::mutex> lock(mutex);
        ++done;
        if (options.on_point) options.on_point(pt);
        if (options.progress) {
          const double s = elapsed();
          options.progress(done, limit, s > 0.0 ? done / s : 0.0);
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      stop.store(true);  // stop the other threads
    }
    std::lock_guard<std::mutex> lock(mutex);
    res.systems_built += w.systems_built;
    res.rebuilds += w.rebuilds();
  };

  {
    const ScopedBlasThreads blas(threads);  // one BLAS thread per worker when threads > 1
    run_on_threads(threads, work);
  }
  if (error) std::rethrow_exception(error);

  res.seconds = elapsed();
  // Every position handed out below the limit was computed (the threads finish their pose
  // before looking at the stop flag); the rest of todo was not reached.
  const int started = std::min(next.load(), limit);
  for (int k = started; k < total; ++k) res.points[todo[k]].skipped = true;
  res.stopped = started < total;
  res.pending = total - started;
  res.poses_per_s = res.seconds > 0.0 ? started / res.seconds : 0.0;
  finish_sweep(res, options.singular_ratio);
  return res;
}

void finish_sweep(SweepResult& res, double singular_ratio) {
  res.computed = res.reachable = res.failed = res.singular = 0;
  res.max_f1 = res.max_kmin = 0.0;
  // Post-pass (Ch.5 sec 6): f1 and the stiffness tend to zero near singular configurations.
  for (const SweepPoint& pt : res.points) {
    if (!pt.valid()) continue;
    res.max_f1 = std::max(res.max_f1, pt.f1());
    if (std::isfinite(pt.kmin)) res.max_kmin = std::max(res.max_kmin, pt.kmin);
  }
  for (SweepPoint& pt : res.points) {
    if (pt.skipped) continue;
    ++res.computed;
    if (pt.reachable) ++res.reachable;
    if (pt.reachable && !pt.ok()) ++res.failed;
    if (!pt.valid()) continue;
    if (!pt.singular && singular_ratio > 0.0) {
      if (pt.f1() < singular_ratio * res.max_f1) {
        pt.singular = true;
        pt.message = "near-singular: f1 below singular_ratio of the maximum";
      } else if (pt.kmin < singular_ratio * res.max_kmin) {
        pt.singular = true;
        pt.message = "near-singular: kmin below singular_ratio of the maximum";
      }
    }
    if (pt.singular) ++res.singular;
  }
}

void merge_sweep_points(SweepResult& result, const std::vector<SweepPoint>& earlier,
                        double singular_ratio) {
  const int n = static_cast<int>(result.points.size());
  for (const SweepPoint& e : earlier) {
    if (e.index < 0 || e.index >= n)
      throw InputError("merge_sweep_points: index " + std::to_string(e.index) +
                       " outside the grid (" + std::to_string(n) + " poses)");
    SweepPoint& pt = result.points[e.index];
    if (!pt.skipped)
      throw InputError("merge_sweep_points: pose " + std::to_string(e.index) +
                       " was computed by this run as well");
    const Pose pose = pt.pose;
    const double rot = pt.rotation_z;
    pt = e;
    pt.pose = pose;
    pt.rotation_z = rot;
    pt.skipped = false;
  }
  finish_sweep(result, singular_ratio);
}

double global_index(const SweepResult& result,
                    const std::function<double(const SweepPoint&)>& measure) {
  double sw = 0.0, swm = 0.0;
  for (const SweepPoint& pt : result.points) {
    if (!pt.valid()) continue;
    const double m = measure(pt);
    if (std::isnan(m)) continue;
    const double w = result.grid.cell_volume(pt.index);
    sw += w;
    swm += w * m;
  }
  return sw > 0.0 ? swm / sw : std::numeric_limits<double>::quiet_NaN();
}

double global_index_f1(const SweepResult& result) {
  return global_index(result, [](const SweepPoint& p) { return p.f1(); });
}

double global_index_kmin(const SweepResult& result) {
  return global_index(result, [](const SweepPoint& p) { return p.kmin; });
}

}  // namespace pkmfe
