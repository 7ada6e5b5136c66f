#pragma once
/// \file trajectory.hpp
/// Rigid-body trajectories of a PKM platform (docs/trajectories.md): a normalised scalar motion
/// law s(t) (trapezoidal and jerk-limited S-curve velocity profiles, Kane's transition function,
/// constant speed) drives a geometric path (straight line with a rotation, circle, the butterfly
/// of Ch.1) and gives the platform's pose, twist and acceleration at any time.
///
/// Conventions: SI units (m, rad, s). The twist is [v; w] as in models/family.hpp: v the
/// velocity of the platform reference point (Pose::position), w the angular velocity with
/// [w]x = R' R^T, both in global axes. The acceleration is the time derivative of the twist,
/// [a; alpha] = [v'; w'] (a the acceleration of the reference point).
///
/// Sources: the S-curve follows Biagiotti & Melchiorri, "Trajectory Planning for Automatic
/// Machines and Robots", Springer 2008, Sec. 3.2 (trapezoid) and 3.4 (double S), with the test
/// moves of Ch.12 (Serial and Parallel Robot Manipulators, ed. S. Kucuk, InTech 2012, CC BY
/// 3.0); Kane's transition function is Ch.10 eq 6 of that book; the butterfly is Ch.1 eqs 57-58.
#include <memory>
#include <optional>
#include <pkmfe/elements/types.hpp>
#include <pkmfe/models/family.hpp>
#include <string>

namespace pkmfe {

// ---- motion laws ----------------------------------------------------------------------------

/// Normalised scalar motion law: s(t) from 0 at t = 0 to 1 at t = duration(), with s' (1/s)
/// and s'' (1/s^2).
struct MotionSample {
  double s = 0, ds = 0, dds = 0;
};

class MotionLaw {
 public:
  virtual ~MotionLaw() = default;
  /// T (s), > 0.
  virtual double duration() const = 0;
  /// s, s', s'' at time t. Clamps: t < 0 gives the start at rest {0, 0, 0}, t > T the end at
  /// rest {1, 0, 0}, a NaN t the start. Inside [0, T] the law's own values (constant speed: s' =
  /// 1/T at t = 0 and t = T, the velocity jumps there).
  virtual MotionSample at(double t) const = 0;
  /// One line: the law, its parameters and derived times.
  virtual std::string describe() const = 0;
};

/// Trapezoidal velocity profile for a path of length `distance` (m or rad, > 0) with path
/// speed <= vmax and |acceleration| <= amax (all > 0, finite): accelerate at amax, cruise at
/// vmax, decelerate at amax. T = d/vmax + vmax/amax when vmax is reached (d >= vmax^2/amax),
/// else the triangular profile T = 2 sqrt(d/amax). Throws InputError naming the parameter.
std::unique_ptr<MotionLaw> make_trapezoid(double distance, double vmax, double amax);

/// Jerk-limited "double S" profile (7 phases of constant jerk +-jmax or 0) for a path of length
/// `distance` with |s'''| <= jmax, |s''| <= amax, |s'| <= vmax (times the distance), rest to
/// rest, minimum time for these limits. Degenerate cases are handled: amax not reached
/// (vmax jmax < amax^2, or a short move), vmax not reached (no cruise), neither (four jerk
/// phases, T = 4 cbrt(d / (2 jmax))). Biagiotti & Melchiorri 2008 Sec. 3.4; Ch.12 of the seed
/// uses it for its line moves. Throws InputError naming the parameter.
std::unique_ptr<MotionLaw> make_scurve(double distance, double vmax, double amax, double jmax);

/// Kane's transition function (Ch.10 eq 6, after Reckdahl 1996), tau = t/T:
/// s = tau - sin(2 pi tau)/(2 pi), s' = (1 - cos 2 pi tau)/T, s'' = 2 pi sin(2 pi tau)/T^2.
/// Starts and stops with zero velocity and acceleration; peak s' = 2/T at T/2, peak |s''| =
/// 2 pi/T^2 at T/4 and 3T/4; the jerk 4 pi^2/T^3 jumps at both ends. duration > 0.
std::unique_ptr<MotionLaw> make_kane(double duration);

/// s = t/T on [0, T]: constant speed, velocity jumps at the start and the end. duration > 0.
std::unique_ptr<MotionLaw> make_constant_speed(double duration);

// ---- trajectories ---------------------------------------------------------------------------

struct TrajectorySample {
  Pose pose;                         ///< models/family.hpp
  Vec6 twist = Vec6::Zero();         ///< [v; w], v of the platform reference point, global axes
  Vec6 acceleration = Vec6::Zero();  ///< time derivative of twist: [a; alpha]
};

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  /// T (s), >= 0 (0 for a line of zero length).
  virtual double duration() const = 0;
  /// Pose, twist and acceleration at t: the start pose at rest for t < 0, the end pose at rest
  /// after duration().
  virtual TrajectorySample at(double t) const = 0;
  /// One line: the path, its parameters and the law's describe().
  virtual std::string describe() const = 0;
};

/// Straight line from `from` to `to`, the rotation interpolated along the geodesic with the
/// same law: R(s) = exp(s [phi]x) R_from, phi = log(R_to R_from^T) (global axes, |phi| <= pi).
/// For Schoenflies poses this is the rotation about z from rz_from to rz_to (the shorter way;
/// use make_line_rotating() to turn by more than pi). `law` runs over the normalised path
/// s in [0, 1]: give a trapezoid or S-curve the path length |to - from| (or the angle |phi| for
/// a pure rotation) to make its limits physical. A zero-distance line (same position and
/// orientation to 1e-12) is a valid trajectory at rest with duration 0; the law is then
/// ignored and may be null. Throws InputError for non-finite poses or a null law.
std::unique_ptr<Trajectory> make_line(const Pose& from, const Pose& to,
                                      std::unique_ptr<MotionLaw> law);

/// Straight line from `from` to `to_position` while turning by the rotation vector `rotation`
/// (rad, global axes, any magnitude: e.g. (0, 0, 3 pi) is one and a half turns about z):
/// R(s) = exp(s [rotation]x) R_from. Same law and zero-distance rules as make_line().
std::unique_ptr<Trajectory> make_line_rotating(const Pose& from, const Vec3& to_position,
                                               const Vec3& rotation,
                                               std::unique_ptr<MotionLaw> law);

/// Circle of `radius` (> 0) about centre.position in the plane through it normal to `normal`
/// (nonzero; normalised), orientation fixed at centre.rotation. The angle is measured from the
/// in-plane axis u = global x projected on the plane (global y when the normal is within 8
/// degrees of x), v = n x u: p = c + r (cos theta u + sin theta v), theta = start_angle +
/// 2 pi turns s(t); turns != 0, negative turns run clockwise about n. The law runs over the
/// normalised arc (length 2 pi r |turns|): make_constant_speed gives constant speed, i.e. a
/// velocity jump at the start and the end. Speed r |theta'|, centripetal acceleration
/// r theta'^2 = v^2/r.
std::unique_ptr<Trajectory> make_circle(const Pose& centre, double radius, const Vec3& normal,
                                        double start_angle, double turns,
                                        std::unique_ptr<MotionLaw> law);
/// Same with the default normal +z.
std::unique_ptr<Trajectory> make_circle(const Pose& centre, double radius, double start_angle,
                                        double turns, std::unique_ptr<MotionLaw> law);

/// The butterfly (figure-eight) test path of Ch.1 eqs 57-58, x = x0 + a cos(0.4 pi t),
/// y = y0 + a sin(0.8 pi t), 0 <= t <= 5 s, re-written over the normalised parameter
/// s = t/5: p(s) = centre.position + size [cos 2 pi s, sin 4 pi s, 0] in global axes,
/// orientation fixed at centre.rotation (the chapter holds phi = 30 deg). The path starts and
/// ends at centre + (size, 0, 0) and crosses the centre at s = 1/4 and 3/4. `law` runs over s;
/// make_constant_speed(5) with size 0.5 at (15, 15) reproduces the chapter's path in time
/// (with its velocity jump at t = 0); make_kane gives a rest-to-rest version. size > 0.
std::unique_ptr<Trajectory> make_butterfly(const Pose& centre, double size,
                                           std::unique_ptr<MotionLaw> law);

/// Length of the butterfly curve of make_butterfly() for size a: a times
/// int_0^1 |(-2 pi sin 2 pi s, 4 pi cos 4 pi s)| ds = 9.42943 a (periodic trapezoidal rule,
/// spectrally accurate: the integrand is smooth and never zero). size > 0.
double butterfly_length(double size);

// ---- model-file specification ---------------------------------------------------------------

/// A trajectory as written in a family file (docs/trajectories.md, "Model-file syntax"): the
/// plain data a reader fills in, turned into a Trajectory by trajectory_from_spec(). Keys not
/// given stay empty (std::nullopt).
struct TrajectorySpec {
  std::string type;  ///< "line", "circle" or "butterfly"

  // line: the target; what is not given keeps the start pose's value
  std::optional<Vec3> to_position;    ///< to.position (m)
  std::optional<double> to_rotation;  ///< to.rotation_z (rad): turn about global z by
                                      ///< to_rotation - start.rotation_z(), any magnitude
  std::optional<Vec3> to_rpy;         ///< to.rpy = [roll, pitch, yaw] (rad): geodesic rotation

  // circle
  std::optional<double> radius;       ///< (m) > 0
  std::optional<Vec3> normal;         ///< default +z
  std::optional<double> start_angle;  ///< (rad) default 0
  std::optional<double> turns;        ///< default 1, != 0
  // butterfly
  std::optional<double> size;  ///< (m) > 0
  /// circle, butterfly: the centre (m). Default: placed so that the path starts at the start
  /// pose; when given, the path must start there (to 1e-9 m).
  std::optional<Vec3> centre;

  // law: "trapezoid" (vmax, amax), "scurve" (vmax, amax, jmax), "kane" or "constant_speed"
  // (duration)
  std::string law;
  std::optional<double> duration;  ///< (s)
  std::optional<double> vmax;      ///< path speed limit (m/s; rad/s for a pure rotation)
  std::optional<double> amax;      ///< (m/s^2)
  std::optional<double> jmax;      ///< (m/s^3)
};

/// The trajectory of a spec, starting at `start` (the family file's `pose`). The path length
/// given to trapezoid and S-curve laws is: the line's |to - from| (its rotation angle if it
/// does not translate), the circle's arc 2 pi r |turns|, the butterfly's butterfly_length().
/// Throws InputError "trajectory.KEY: what is wrong" for a missing, superfluous or bad key.
std::unique_ptr<Trajectory> trajectory_from_spec(const TrajectorySpec& spec, const Pose& start);

}  // namespace pkmfe
