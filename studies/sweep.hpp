#pragma once
/// \file sweep.hpp
/// Workspace maps: natural frequencies and translational stiffness of a family's
/// platform over a grid of poses, computed in parallel with one Model + one System per thread,
/// and the global indices of Ch.5 eq 51. Every thread builds its System at the same canonical
/// pose (the family's home pose if reachable, else the grid's first reachable pose) and moves
/// it to each pose with Family::update() and System::refill(); a refill that had to rebuild
/// the elimination (a pivot vanished at that pose) computes the pose and is then discarded.
/// So a pose's result is a function of the pose alone, bit for bit, whatever the number of
/// threads, the schedule, or the poses skipped by a resume.
#include <functional>
#include <pkmfe/models/family.hpp>
#include <pkmfe/models/kinematic_indices.hpp>
#include <pkmfe/solver/eigen_solver.hpp>
#include <pkmfe/solver/status.hpp>
#include <pkmfe/solver/system.hpp>
#include <set>
#include <string>
#include <vector>

namespace pkmfe {

/// Values min, min + step, ... up to max inclusive (a value is kept while it is <= max +
/// step/2, so round-off in max - min never drops the last value). Metres.
struct SweepRange {
  double min = 0.0;
  double max = 0.0;
  double step = 1.0;  ///< > 0

  /// Number of values: floor((max - min) / step + 0.5) + 1.
  int count() const;
  /// Value k (0 <= k < count()): min + k step.
  double value(int k) const;
};

/// A regular grid of platform poses: positions x, y, z (m, global axes, the family's platform
/// reference point) times a list of rotations about z (rad). The platform rotation of a pose is
/// Rz(rotation_z) * orientation: Schoenflies families sweep rotations_z with the default
/// identity orientation; 6-dof families keep rotations_z = {0} and give a fixed orientation.
///
/// Index order: rotation fastest, then x, then y, then z:
/// index = ir + nr (ix + nx (iy + ny iz)).
struct SweepGrid {
  SweepRange x, y, z;
  std::vector<double> rotations_z{0.0};  ///< rad, at least one
  Mat3 orientation = Mat3::Identity();   ///< fixed platform orientation (6-dof families)

  /// Throws InputError for a non-finite bound, step <= 0, max < min or no rotations.
  void validate() const;
  int nx() const { return x.count(); }
  int ny() const { return y.count(); }
  int nz() const { return z.count(); }
  int nr() const { return static_cast<int>(rotations_z.size()); }
  /// Total number of poses nx ny nz nr.
  int size() const;
  /// Grid coordinates (ix, iy, iz, ir) of an index.
  void coordinates(int index, int& ix, int& iy, int& iz, int& ir) const;
  int index(int ix, int iy, int iz, int ir) const;
  /// Pose of an index.
  Pose pose(int index) const;
  /// Rotation about z of an index (rad).
  double rotation_z(int index) const;
  /// Volume W_i of the cell of a pose (Ch.5 eq 51): the product of the steps of the
  /// dimensions with more than one value (m^k). All cells of a regular grid are equal.
  double cell_volume(int index) const;
};

struct SweepPoint;

struct SweepOptions {
  /// Worker threads; 0 = std::thread::hardware_concurrency(). With more than one worker,
  /// OpenBLAS runs one thread per worker during the sweep (solver/blas_threads.hpp), unless
  /// OPENBLAS_NUM_THREADS is set (measured before that rule: 2 workers gave 1.05x with the
  /// default BLAS threads, 2.05x with one).
  int threads = 0;
  int modes = 3;  ///< natural frequencies per pose (>= 1)
  /// The eigensolver's shift sigma, rad^2/s^2 (analysis.modal.shift; EigenOptions::shift):
  /// finite, below the lowest eigenvalue at every pose (a pose where K - sigma M is not
  /// positive definite fails with that message).
  double shift = EigenOptions().shift;
  /// At a pose where K is positive definite (its factor, made for the Cartesian stiffness,
  /// reliable), the modes at shift 0 on that factor instead of `shift`: one numeric
  /// factorisation per pose fewer (EigenOptions::reuse_stiffness_factor). false: `shift` at
  /// every pose (`pkmfe sweep` when the file sets analysis.modal.shift).
  bool reuse_stiffness_factor = true;
  SystemOptions system;
  /// Called after each computed pose with the number done, the number to compute (grid size
  /// minus skipped) and the rate so far (poses per second). Called from the worker threads,
  /// serialised by a mutex (never concurrently); it must not throw.
  std::function<void(int done, int total, double poses_per_s)> progress;
  /// Called after each computed pose with the point as computed (before the post-pass
  /// singularity flags of finish_sweep()), e.g. to append it to a partial file
  /// (io/pipelines/sweep_partial.hpp). Serialised with `progress` (never concurrently). If it
  /// throws, the other threads stop after their current pose and run_sweep() rethrows the
  /// exception.
  std::function<void(const SweepPoint& point)> on_point;
  /// Cancellation: polled by every worker thread before it starts a pose (concurrently: it
  /// must be thread-safe, e.g. read a std::atomic set by a signal handler). Once it returns
  /// true no new pose is started; the poses in flight are completed (and passed to on_point),
  /// and run_sweep() returns normally with SweepResult::stopped set.
  std::function<bool()> cancel;
  /// Compute at most this many poses (0 = no limit), then stop as if cancelled: a time slice of
  /// a long sweep, continued later with `skip` (see SweepResult::stopped).
  int max_poses = 0;
  /// Indices already computed (e.g. read back from a partial file): not computed again,
  /// reported with SweepPoint::skipped (merge_sweep_points() puts the earlier results back).
  std::set<int> skip;
  /// Post-pass singularity flag: a computed pose is flagged singular when f1 < singular_ratio
  /// * (max f1 over the sweep) or kmin < singular_ratio * (max kmin) (Ch.5 sec 6: the lowest
  /// frequency and the stiffness tend to zero near a singular configuration). 0 disables it.
  double singular_ratio = 0.05;
  /// Kinematic indices of each reachable pose (SweepPoint::kinematics, studies/
  /// sweep_kinematics.hpp): the tolerance of the kinematic singularity flags.
  KinematicIndexOptions kinematics;

  /// Throws InputError for threads < 0, modes < 1, a shift that is not finite, max_poses < 0,
  /// singular_ratio outside [0, 1) or invalid kinematics options.
  void validate() const;
};

/// The result at one pose.
struct SweepPoint {
  int index = -1;
  Pose pose;
  double rotation_z = 0.0;  ///< rad (the grid value)
  /// Nothing computed: in SweepOptions::skip, or not reached before the sweep was stopped
  /// (SweepResult::stopped).
  bool skipped = false;
  bool reachable = false;
  std::string reason;  ///< why not reachable (inverse kinematics)
  /// Status::ok: computed (an unreachable pose is ok: nothing to compute there). failed: the
  /// build or refill threw, or the eigensolver failed (see message). ill_conditioned,
  /// non_finite: the Cartesian stiffness is not reliable (see message), no frequency computed.
  /// not_run: skipped. A singular stiffness is not a failure.
  Status status = Status::not_run;
  std::string message;
  /// Singular: the Cartesian stiffness could not be computed (mechanism, K not positive
  /// definite), or f1 / kmin below singular_ratio of their maxima (see SweepOptions).
  bool singular = false;
  VecX frequencies_hz;  ///< lowest SweepOptions::modes natural frequencies, Hz, ascending
  /// Smallest eigenvalue of the translational 3x3 block K_tt of the platform body's 6x6
  /// Cartesian stiffness (at its reference, its centre of mass, global axes), N/m; 0 when the
  /// stiffness is singular, NaN when not computed.
  double kmin = 0.0;
  /// Kinematic indices and singularity distances (NaN where not computed: unreachable, or no
  /// kinematic reference); their flags are independent of `singular` (the elastic one).
  KinematicMeasures kinematics;

  /// The computation succeeded (status == Status::ok).
  bool ok() const { return status == Status::ok; }
  /// Computed and usable for indices: reachable, ok and not skipped.
  bool valid() const { return !skipped && reachable && ok(); }
  /// f1 in Hz (0 if no frequency could be computed).
  double f1() const { return frequencies_hz.size() > 0 ? frequencies_hz(0) : 0.0; }
};

struct SweepResult {
  SweepGrid grid;
  int modes = 0;
  std::vector<SweepPoint> points;  ///< grid order, one per grid index
  int computed = 0;                ///< poses with results (grid size minus skipped)
  /// Stopped before every pose was computed (SweepOptions::cancel or max_poses): the poses not
  /// reached are `skipped`, and `pending` of them remain (grid size minus options.skip minus
  /// the poses computed by this run).
  bool stopped = false;
  int pending = 0;
  int reachable = 0;         ///< computed poses that were reachable
  int failed = 0;            ///< reachable poses that are not ok()
  int singular = 0;          ///< poses flagged singular (both criteria)
  int threads = 0;           ///< worker threads used
  int systems_built = 0;     ///< System constructions over all threads
  int rebuilds = 0;          ///< sum of System::rebuilds() over all systems
  double seconds = 0.0;      ///< wall time of the sweep
  double poses_per_s = 0.0;  ///< poses computed by run_sweep() / seconds
  double max_f1 = 0.0;       ///< Hz, over valid points
  double max_kmin = 0.0;     ///< N/m, over valid points
  /// The kinematic indices' reference (homogenising length, actuator kinds) at the canonical
  /// pose; not ok: no point has kinematic indices (see its message).
  KinematicReference kinematic_reference;
  /// "N poses (R reachable, S singular, F failed) in T s on P threads (X poses/s)", and
  /// ", stopped with K poses pending" when stopped.
  std::string summary() const;
};

/// Computes every pose of the grid not in options.skip. Throws InputError for an invalid grid
/// or options; per-pose outcomes (unreachable, singular, failed) are reported in the points.
SweepResult run_sweep(const Family& family, const SweepGrid& grid, const SweepOptions& options);

/// The post-pass of run_sweep(), on points as computed (SweepOptions::on_point): recomputes
/// computed, reachable, failed, singular, max_f1 and max_kmin from result.points and flags the
/// near-singular points (f1 or kmin below singular_ratio of the maxima, Ch.5 sec 6). The
/// maxima are over all valid points, so a sweep computed in several runs and merged gets the
/// same flags as one run. Not for points already post-passed (their flags would stay).
void finish_sweep(SweepResult& result, double singular_ratio);

/// Puts points computed by an earlier run (as computed: SweepOptions::on_point, or read back
/// with read_sweep_partial()) into a result whose run skipped them, then finish_sweep(). The
/// positions and rotations are taken from result.grid. Throws InputError for an index outside
/// the grid or a point the result has computed itself.
void merge_sweep_points(SweepResult& result, const std::vector<SweepPoint>& earlier,
                        double singular_ratio);

/// Global index Omega = sum W_i m_i / sum W_i over the valid points (reachable, computed, not
/// failed; singular points included) with W_i the cell volume (Ch.5 eq 51); equal cells give
/// the plain mean. NaN measures are left out. NaN if no point qualifies.
double global_index(const SweepResult& result,
                    const std::function<double(const SweepPoint&)>& measure);
/// Omega_1: global_index of f1 (Hz).
double global_index_f1(const SweepResult& result);
/// Omega_k: global_index of kmin (N/m).
double global_index_kmin(const SweepResult& result);

}  // namespace pkmfe
