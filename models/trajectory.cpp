#include <algorithm>
#include <cmath>
#include <cstdio>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/trajectory.hpp>
#include <vector>

namespace pkmfe {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string vec(const Vec3& v) {
  return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]";
}

void require_positive(const char* where, const char* name, double v) {
  if (!(std::isfinite(v) && v > 0.0))
    throw InputError(std::string(where) + ": " + name + " must be positive and finite (got " +
                     num(v) + ")");
}

void require_finite(const char* where, const char* name, double v) {
  if (!std::isfinite(v))
    throw InputError(std::string(where) + ": " + name + " must be finite (got " + num(v) + ")");
}

void require_pose(const char* where, const char* name, const Pose& p) {
  if (!p.position.allFinite() || !p.rotation.allFinite())
    throw InputError(std::string(where) + ": " + name + " has a non-finite entry");
  const double orth = (p.rotation.transpose() * p.rotation - Mat3::Identity()).norm();
  if (orth > 1e-6 || p.rotation.determinant() < 0.0)
    throw InputError(std::string(where) + ": " + name +
                     ".rotation is not a rotation matrix (|R^T R - I| = " + num(orth) + ")");
}

void require_law(const char* where, const std::unique_ptr<MotionLaw>& law) {
  if (!law) throw InputError(std::string(where) + ": law is null");
}

/// exp([phi]x), exact for any angle.
Mat3 rotation_exp(const Vec3& phi) {
  const double a = phi.norm();
  if (a == 0.0) return Mat3::Identity();
  return Eigen::AngleAxisd(a, phi / a).toRotationMatrix();
}

/// log of a rotation matrix as a rotation vector (angle in [0, pi]).
Vec3 rotation_log(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// ---- motion laws --------------------------------------------------------------------------

/// A symmetric rest-to-rest profile given by its first half as segments of constant jerk, in
/// path units (distance h); the second half is the mirror image s(t) = h - s(T - t).
class PiecewiseLaw : public MotionLaw {
 public:
  struct Segment {
    double t0, s0, v0, a0, j;
  };

  PiecewiseLaw(double distance, double duration, std::string text)
      : h_(distance), T_(duration), text_(std::move(text)) {}

  /// Appends a segment of `length` seconds starting at acceleration a0 with jerk j; position
  /// and velocity continue from the previous segment.
  void push(double length, double a0, double j) {
    Segment seg{0.0, 0.0, 0.0, a0, j};
    if (!segs_.empty()) {
      const Segment& p = segs_.back();
      const double d = t_end_ - p.t0;
      seg.t0 = t_end_;
      seg.s0 = p.s0 + p.v0 * d + p.a0 * d * d / 2.0 + p.j * d * d * d / 6.0;
      seg.v0 = p.v0 + p.a0 * d + p.j * d * d / 2.0;
    }
    segs_.push_back(seg);
    t_end_ += length;
  }

  double duration() const override { return T_; }

  MotionSample at(double t) const override {
    if (!(t > 0.0)) return {0.0, 0.0, 0.0};
    if (t >= T_) return {1.0, 0.0, 0.0};
    const bool mirror = t > T_ / 2.0;
    const double tt = mirror ? T_ - t : t;
    std::size_t k = 0;
    while (k + 1 < segs_.size() && tt >= segs_[k + 1].t0) ++k;
    const Segment& g = segs_[k];
    const double d = tt - g.t0;
    const double s = g.s0 + g.v0 * d + g.a0 * d * d / 2.0 + g.j * d * d * d / 6.0;
    const double v = g.v0 + g.a0 * d + g.j * d * d / 2.0;
    const double a = g.a0 + g.j * d;
    if (mirror) return {1.0 - s / h_, v / h_, -a / h_};
    return {s / h_, v / h_, a / h_};
  }

  std::string describe() const override { return text_; }

 private:
  double h_, T_;
  std::string text_;
  std::vector<Segment> segs_;
  double t_end_ = 0.0;
};

class KaneLaw : public MotionLaw {
 public:
  explicit KaneLaw(double T) : T_(T) {}
  double duration() const override { return T_; }
  MotionSample at(double t) const override {
    if (!(t > 0.0)) return {0.0, 0.0, 0.0};
    if (t >= T_) return {1.0, 0.0, 0.0};
    const double tau = t / T_;
    const double w = 2.0 * kPi * tau;
    return {tau - std::sin(w) / (2.0 * kPi), (1.0 - std::cos(w)) / T_,
            2.0 * kPi * std::sin(w) / (T_ * T_)};
  }
  std::string describe() const override {
    return "kane: T = " + num(T_) + " s, s = t/T - sin(2 pi t/T)/(2 pi) (Ch.10 eq 6)";
  }

 private:
  double T_;
};

class ConstantSpeedLaw : public MotionLaw {
 public:
  explicit ConstantSpeedLaw(double T) : T_(T) {}
  double duration() const override { return T_; }
  MotionSample at(double t) const override {
    if (!(t >= 0.0)) return {0.0, 0.0, 0.0};  // also NaN: the start, as the other laws
    if (t > T_) return {1.0, 0.0, 0.0};
    return {t / T_, 1.0 / T_, 0.0};
  }
  std::string describe() const override { return "constant_speed: T = " + num(T_) + " s, s = t/T"; }

 private:
  double T_;
};

// ---- trajectories -------------------------------------------------------------------------

class LineTrajectory : public Trajectory {
 public:
  LineTrajectory(const Pose& from, const Vec3& to, const Vec3& phi, std::unique_ptr<MotionLaw> law)
      : from_(from), dp_(to - from.position), phi_(phi), law_(std::move(law)) {}

  double duration() const override { return law_ ? law_->duration() : 0.0; }

  TrajectorySample at(double t) const override {
    TrajectorySample out;
    const MotionSample m = law_ ? law_->at(t) : MotionSample{};
    out.pose.position = from_.position + m.s * dp_;
    out.pose.rotation = rotation_exp(m.s * phi_) * from_.rotation;
    out.twist << m.ds * dp_, m.ds * phi_;
    out.acceleration << m.dds * dp_, m.dds * phi_;
    return out;
  }

  std::string describe() const override {
    if (!law_) return "line at rest at " + vec(from_.position) + " (zero distance, duration 0)";
    return "line from " + vec(from_.position) + " to " + vec(from_.position + dp_) + " (length " +
           num(dp_.norm()) + " m), rotation " + vec(phi_) + " rad (" + num(phi_.norm()) +
           " rad); law " + law_->describe();
  }

 private:
  Pose from_;
  Vec3 dp_, phi_;
  std::unique_ptr<MotionLaw> law_;  ///< null: at rest
};

/// In-plane axes (u, v) of a circle of normal n (unit): u = global x projected on the plane
/// (global y when n is within 8 degrees of x), v = n x u.
void circle_axes(const Vec3& n, Vec3& u, Vec3& v) {
  const Vec3 e = std::abs(n.x()) > std::cos(8.0 * kPi / 180.0) ? Vec3::UnitY() : Vec3::UnitX();
  u = (e - e.dot(n) * n).normalized();
  v = n.cross(u);
}

class CircleTrajectory : public Trajectory {
 public:
  CircleTrajectory(const Pose& centre, double r, const Vec3& n, double a0, double turns,
                   std::unique_ptr<MotionLaw> law)
      : c_(centre), r_(r), n_(n), a0_(a0), turns_(turns), law_(std::move(law)) {
    circle_axes(n_, u_, v_);
  }

  double duration() const override { return law_->duration(); }

  TrajectorySample at(double t) const override {
    const MotionSample m = law_->at(t);
    const double k = 2.0 * kPi * turns_;
    const double th = a0_ + k * m.s, dth = k * m.ds, ddth = k * m.dds;
    const Vec3 er = std::cos(th) * u_ + std::sin(th) * v_;
    const Vec3 et = -std::sin(th) * u_ + std::cos(th) * v_;
    TrajectorySample out;
    out.pose.position = c_.position + r_ * er;
    out.pose.rotation = c_.rotation;
    out.twist.head<3>() = r_ * dth * et;
    out.acceleration.head<3>() = r_ * ddth * et - r_ * dth * dth * er;
    return out;
  }

  std::string describe() const override {
    return "circle about " + vec(c_.position) + ", radius " + num(r_) + " m, normal " + vec(n_) +
           ", start angle " + num(a0_) + " rad, " + num(turns_) + " turns (arc " +
           num(2.0 * kPi * r_ * std::abs(turns_)) + " m); law " + law_->describe();
  }

 private:
  Pose c_;
  double r_;
  Vec3 n_, u_, v_;
  double a0_, turns_;
  std::unique_ptr<MotionLaw> law_;
};

class ButterflyTrajectory : public Trajectory {
 public:
  ButterflyTrajectory(const Pose& centre, double size, std::unique_ptr<MotionLaw> law)
      : c_(centre), a_(size), law_(std::move(law)) {}

  double duration() const override { return law_->duration(); }

  TrajectorySample at(double t) const override {
    const MotionSample m = law_->at(t);
    const double th = 2.0 * kPi * m.s, dth = 2.0 * kPi * m.ds, ddth = 2.0 * kPi * m.dds;
    const Vec3 p(std::cos(th), std::sin(2.0 * th), 0.0);
    const Vec3 dp(-std::sin(th), 2.0 * std::cos(2.0 * th), 0.0);
    const Vec3 ddp(-std::cos(th), -4.0 * std::sin(2.0 * th), 0.0);
    TrajectorySample out;
    out.pose.position = c_.position + a_ * p;
    out.pose.rotation = c_.rotation;
    out.twist.head<3>() = a_ * dth * dp;
    out.acceleration.head<3>() = a_ * (ddth * dp + dth * dth * ddp);
    return out;
  }

  std::string describe() const override {
    return "butterfly about " + vec(c_.position) + ", size " + num(a_) +
           " m (x = a cos 2 pi s, y = a sin 4 pi s; Ch.1 eqs 57-58), length " +
           num(butterfly_length(a_)) + " m; law " + law_->describe();
  }

 private:
  Pose c_;
  double a_;
  std::unique_ptr<MotionLaw> law_;
};

}  // namespace

// ---- law factories --------------------------------------------------------------------------

std::unique_ptr<MotionLaw> make_trapezoid(double distance, double vmax, double amax) {
  const char* fn = "make_trapezoid";
  require_positive(fn, "distance", distance);
  require_positive(fn, "vmax", vmax);
  require_positive(fn, "amax", amax);
  double Ta, Tv, vpeak;
  if (distance >= vmax * vmax / amax) {  // vmax reached
    Ta = vmax / amax;
    Tv = distance / vmax - Ta;
    vpeak = vmax;
  } else {  // triangular
    Ta = std::sqrt(distance / amax);
    Tv = 0.0;
    vpeak = amax * Ta;
  }
  const double T = 2.0 * Ta + Tv;
  auto law = std::make_unique<PiecewiseLaw>(
      distance, T,
      "trapezoid: distance " + num(distance) + ", vmax " + num(vmax) + ", amax " + num(amax) +
          "; T = " + num(T) + " s (accelerate " + num(Ta) + " s, cruise " + num(Tv) +
          " s), peak speed " + num(vpeak) + (Tv > 0.0 ? "" : " (triangular)"));
  law->push(Ta, amax, 0.0);
  law->push(Tv / 2.0, 0.0, 0.0);
  return law;
}

namespace {

/// Phase durations of a rest-to-rest S-curve (s) and which limits it reaches.
struct ScurveTimes {
  double Tj, Ta, Tv;  ///< jerk phase, acceleration phase (>= 2 Tj), cruise
  const char* which;
};

// Biagiotti & Melchiorri 2008, Sec. 3.4.1, rest to rest (v0 = v1 = 0, Ta = Td):
// Tj: jerk phase, Ta: acceleration phase (>= 2 Tj), Tv: cruise; alim = jmax Tj,
// vlim = alim (Ta - Tj), h = vlim (Ta + Tv).
ScurveTimes scurve_times(double h, double vmax, double amax, double jmax) {
  double Tj, Ta, Tv;
  const char* which;
  // 1. Reach vmax, with or without reaching amax.
  if (vmax * jmax >= amax * amax) {
    Tj = amax / jmax;
    Ta = Tj + vmax / amax;
  } else {
    Tj = std::sqrt(vmax / jmax);
    Ta = 2.0 * Tj;
  }
  if (h >= vmax * Ta) {
    Tv = h / vmax - Ta;
    which = Ta > 2.0 * Tj ? "vmax and amax reached" : "vmax reached, amax not";
  } else {
    Tv = 0.0;
    // 2. No cruise; amax reached: amax Ta^2 - amax Tj Ta - h = 0.
    Tj = amax / jmax;
    Ta = 0.5 * (Tj + std::sqrt(Tj * Tj + 4.0 * h / amax));
    which = "amax reached, vmax not";
    if (Ta < 2.0 * Tj) {
      // 3. Neither: four jerk phases, h = 2 jmax Tj^3.
      Tj = std::cbrt(h / (2.0 * jmax));
      Ta = 2.0 * Tj;
      which = "neither vmax nor amax reached";
    }
  }
  return {Tj, Ta, Tv, which};
}

}  // namespace

std::unique_ptr<MotionLaw> make_scurve(double distance, double vmax, double amax, double jmax) {
  const char* fn = "make_scurve";
  require_positive(fn, "distance", distance);
  require_positive(fn, "vmax", vmax);
  require_positive(fn, "amax", amax);
  require_positive(fn, "jmax", jmax);
  const double h = distance;
  const ScurveTimes t = scurve_times(h, vmax, amax, jmax);
  const double Tj = t.Tj, Ta = t.Ta, Tv = t.Tv;
  const double alim = jmax * Tj;
  const double vlim = alim * (Ta - Tj);
  const double T = 2.0 * Ta + Tv;
  auto law = std::make_unique<PiecewiseLaw>(
      h, T,
      "scurve: distance " + num(h) + ", vmax " + num(vmax) + ", amax " + num(amax) + ", jmax " +
          num(jmax) + "; T = " + num(T) + " s (Tj " + num(Tj) + ", Ta " + num(Ta) + ", Tv " +
          num(Tv) + " s), peak speed " + num(vlim) + ", peak acceleration " + num(alim) + " (" +
          t.which + ")");
  law->push(Tj, 0.0, jmax);
  law->push(Ta - 2.0 * Tj, alim, 0.0);
  law->push(Tj, alim, -jmax);
  law->push(Tv / 2.0, 0.0, 0.0);
  return law;
}

std::unique_ptr<MotionLaw> make_kane(double duration) {
  require_positive("make_kane", "duration", duration);
  return std::make_unique<KaneLaw>(duration);
}

std::unique_ptr<MotionLaw> make_constant_speed(double duration) {
  require_positive("make_constant_speed", "duration", duration);
  return std::make_unique<ConstantSpeedLaw>(duration);
}

// ---- trajectory factories -------------------------------------------------------------------

std::unique_ptr<Trajectory> make_line_rotating(const Pose& from, const Vec3& to_position,
                                               const Vec3& rotation,
                                               std::unique_ptr<MotionLaw> law) {
  const char* fn = "make_line";
  require_pose(fn, "from", from);
  if (!to_position.allFinite()) throw InputError("make_line: to.position has a non-finite entry");
  if (!rotation.allFinite()) throw InputError("make_line: rotation has a non-finite entry");
  const double scale = std::max(1.0, from.position.norm());
  const bool at_rest =
      (to_position - from.position).norm() <= 1e-12 * scale && rotation.norm() <= 1e-12;
  if (at_rest) return std::make_unique<LineTrajectory>(from, from.position, Vec3::Zero(), nullptr);
  require_law(fn, law);
  return std::make_unique<LineTrajectory>(from, to_position, rotation, std::move(law));
}

std::unique_ptr<Trajectory> make_line(const Pose& from, const Pose& to,
                                      std::unique_ptr<MotionLaw> law) {
  require_pose("make_line", "from", from);
  require_pose("make_line", "to", to);
  return make_line_rotating(from, to.position,
                            rotation_log(to.rotation * from.rotation.transpose()), std::move(law));
}

std::unique_ptr<Trajectory> make_circle(const Pose& centre, double radius, const Vec3& normal,
                                        double start_angle, double turns,
                                        std::unique_ptr<MotionLaw> law) {
  const char* fn = "make_circle";
  require_pose(fn, "centre", centre);
  require_positive(fn, "radius", radius);
  if (!normal.allFinite() || !(normal.norm() > 0.0))
    throw InputError("make_circle: normal must be a finite nonzero vector (got " + vec(normal) +
                     ")");
  require_finite(fn, "start_angle", start_angle);
  require_finite(fn, "turns", turns);
  if (turns == 0.0) throw InputError("make_circle: turns must be nonzero");
  require_law(fn, law);
  return std::make_unique<CircleTrajectory>(centre, radius, normal.normalized(), start_angle, turns,
                                            std::move(law));
}

std::unique_ptr<Trajectory> make_circle(const Pose& centre, double radius, double start_angle,
                                        double turns, std::unique_ptr<MotionLaw> law) {
  return make_circle(centre, radius, Vec3::UnitZ(), start_angle, turns, std::move(law));
}

std::unique_ptr<Trajectory> make_butterfly(const Pose& centre, double size,
                                           std::unique_ptr<MotionLaw> law) {
  const char* fn = "make_butterfly";
  require_pose(fn, "centre", centre);
  require_positive(fn, "size", size);
  require_law(fn, law);
  return std::make_unique<ButterflyTrajectory>(centre, size, std::move(law));
}

double butterfly_length(double size) {
  require_positive("butterfly_length", "size", size);
  // Smooth periodic integrand with no zero: the trapezoidal rule converges geometrically.
  const int n = 512;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double th = 2.0 * kPi * i / n;
    sum += std::hypot(std::sin(th), 2.0 * std::cos(2.0 * th));
  }
  return size * 2.0 * kPi * sum / n;
}

// ---- model-file specification ---------------------------------------------------------------

namespace {

[[noreturn]] void spec_error(const std::string& key, const std::string& what) {
  throw InputError("trajectory." + key + ": " + what);
}

double spec_positive(const std::optional<double>& v, const char* key) {
  if (!v) spec_error(key, "missing");
  if (!(std::isfinite(*v) && *v > 0.0))
    spec_error(key, "must be > 0 and finite (got " + num(*v) + ")");
  return *v;
}

void spec_absent(bool given, const char* key, const std::string& context) {
  if (given) spec_error(key, "not a key of " + context);
}

void spec_vec(const std::optional<Vec3>& v, const char* key) {
  if (v && !v->allFinite()) spec_error(key, "has a non-finite entry");
}

void spec_finite(const std::optional<double>& v, const char* key) {
  if (v && !std::isfinite(*v)) spec_error(key, "must be finite (got " + num(*v) + ")");
}

/// Checks the law's keys; builds it for path length `distance` unless that is 0 (a line at
/// rest), returning null then.
std::unique_ptr<MotionLaw> spec_law(const TrajectorySpec& s, double distance) {
  const std::string ctx = "law '" + s.law + "'";
  if (s.law.empty()) spec_error("law", "missing (trapezoid, scurve, kane or constant_speed)");
  if (s.law == "trapezoid" || s.law == "scurve") {
    spec_absent(s.duration.has_value(), "duration",
                ctx + " (its duration follows from the limits)");
    if (s.law == "trapezoid") spec_absent(s.jmax.has_value(), "jmax", ctx);
    const double vmax = spec_positive(s.vmax, "vmax");
    const double amax = spec_positive(s.amax, "amax");
    const double jmax = s.law == "scurve" ? spec_positive(s.jmax, "jmax") : 0.0;
    if (distance == 0.0) return nullptr;
    return s.law == "trapezoid" ? make_trapezoid(distance, vmax, amax)
                                : make_scurve(distance, vmax, amax, jmax);
  }
  if (s.law == "kane" || s.law == "constant_speed") {
    spec_absent(s.vmax.has_value(), "vmax", ctx + " (it takes a duration)");
    spec_absent(s.amax.has_value(), "amax", ctx + " (it takes a duration)");
    spec_absent(s.jmax.has_value(), "jmax", ctx + " (it takes a duration)");
    const double T = spec_positive(s.duration, "duration");
    return s.law == "kane" ? make_kane(T) : make_constant_speed(T);
  }
  spec_error("law", "unknown '" + s.law + "' (trapezoid, scurve, kane or constant_speed)");
}

void spec_check_start(const Vec3& p0, const Pose& start, const char* what) {
  if ((p0 - start.position).norm() > 1e-9 * std::max(1.0, start.position.norm()))
    spec_error("centre", std::string("the ") + what + " starts at " + vec(p0) +
                             ", not at the pose " + vec(start.position) +
                             " (omit centre to start there" +
                             (std::string(what) == "circle" ? ", or change start_angle)" : ")"));
}

/// The spec's given vectors and numbers are finite.
void spec_check_finite(const TrajectorySpec& s) {
  spec_vec(s.to_position, "to.position");
  spec_vec(s.to_rpy, "to.rpy");
  spec_vec(s.normal, "normal");
  spec_vec(s.centre, "centre");
  spec_finite(s.to_rotation, "to.rotation_z");
  spec_finite(s.start_angle, "start_angle");
  spec_finite(s.turns, "turns");
}

/// type: line, from the start pose to `to` (position and/or rotation).
std::unique_ptr<Trajectory> line_from_spec(const TrajectorySpec& s, const Pose& start) {
  const std::string ctx = "a line";
  spec_absent(s.radius.has_value(), "radius", ctx);
  spec_absent(s.normal.has_value(), "normal", ctx);
  spec_absent(s.start_angle.has_value(), "start_angle", ctx);
  spec_absent(s.turns.has_value(), "turns", ctx);
  spec_absent(s.size.has_value(), "size", ctx);
  spec_absent(s.centre.has_value(), "centre", ctx);
  if (!s.to_position && !s.to_rotation && !s.to_rpy)
    spec_error("to", "missing (position, and rotation_z or rpy)");
  if (s.to_rotation && s.to_rpy) spec_error("to.rpy", "give either rotation_z or rpy, not both");
  const Vec3 to = s.to_position ? *s.to_position : start.position;
  Vec3 phi = Vec3::Zero();
  if (s.to_rotation) phi = Vec3(0.0, 0.0, *s.to_rotation - start.rotation_z());
  if (s.to_rpy) {
    const Pose target = Pose::from_rpy(to, s.to_rpy->x(), s.to_rpy->y(), s.to_rpy->z());
    phi = rotation_log(target.rotation * start.rotation.transpose());
  }
  const double length = (to - start.position).norm();
  double distance = length > 1e-12 * std::max(1.0, start.position.norm()) ? length : phi.norm();
  if (distance <= 1e-12) distance = 0.0;
  return make_line_rotating(start, to, phi, spec_law(s, distance));
}

/// type: circle of `radius` about `normal` through the start pose (or about `centre`).
std::unique_ptr<Trajectory> circle_from_spec(const TrajectorySpec& s, const Pose& start) {
  const std::string ctx = "a circle";
  spec_absent(s.to_position || s.to_rotation || s.to_rpy, "to", ctx);
  spec_absent(s.size.has_value(), "size", ctx);
  const double r = spec_positive(s.radius, "radius");
  const Vec3 n = s.normal ? *s.normal : Vec3::UnitZ();
  if (!(n.norm() > 0.0)) spec_error("normal", "must be a nonzero vector");
  const double a0 = s.start_angle ? *s.start_angle : 0.0;
  const double turns = s.turns ? *s.turns : 1.0;
  if (turns == 0.0) spec_error("turns", "must be nonzero");
  Vec3 u, v;
  circle_axes(n.normalized(), u, v);
  const Vec3 radial = r * (std::cos(a0) * u + std::sin(a0) * v);
  Pose centre = start;
  centre.position = s.centre ? *s.centre : Vec3(start.position - radial);
  if (s.centre) spec_check_start(centre.position + radial, start, "circle");
  return make_circle(centre, r, n, a0, turns, spec_law(s, 2.0 * kPi * r * std::abs(turns)));
}

/// type: butterfly of `size` through the start pose (or about `centre`).
std::unique_ptr<Trajectory> butterfly_from_spec(const TrajectorySpec& s, const Pose& start) {
  const std::string ctx = "a butterfly";
  spec_absent(s.to_position || s.to_rotation || s.to_rpy, "to", ctx);
  spec_absent(s.radius.has_value(), "radius", ctx);
  spec_absent(s.normal.has_value(), "normal", ctx);
  spec_absent(s.start_angle.has_value(), "start_angle", ctx);
  spec_absent(s.turns.has_value(), "turns", ctx);
  const double a = spec_positive(s.size, "size");
  Pose centre = start;
  centre.position = s.centre ? *s.centre : Vec3(start.position - Vec3(a, 0.0, 0.0));
  if (s.centre) spec_check_start(centre.position + Vec3(a, 0.0, 0.0), start, "butterfly");
  return make_butterfly(centre, a, spec_law(s, butterfly_length(a)));
}

}  // namespace

std::unique_ptr<Trajectory> trajectory_from_spec(const TrajectorySpec& s, const Pose& start) {
  require_pose("trajectory_from_spec", "start", start);
  spec_check_finite(s);
  if (s.type.empty()) spec_error("type", "missing (line, circle or butterfly)");
  if (s.type == "line") return line_from_spec(s, start);
  if (s.type == "circle") return circle_from_spec(s, start);
  if (s.type == "butterfly") return butterfly_from_spec(s, start);
  spec_error("type", "unknown '" + s.type + "' (line, circle or butterfly)");
}

}  // namespace pkmfe
