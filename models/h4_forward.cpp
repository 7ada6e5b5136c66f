/// \file h4_forward.cpp
/// Forward kinematics of the H4 by the method of Ch.20 sec 3.2 (re-derived): a univariate
/// polynomial in T = tan(theta / 2), its real roots, the position by Cramer's rule, Newton
/// polishing on the four sphere equations.
///
/// Derivation. With (c, s) = (cos theta, sin theta), B = p = (x, y, z), the ball-joint centre
/// of chain i is B_i = p + (P_i c, P_i s + Q_i, 0), P_i = h E1_i, Q_i = d E2_i, and its
/// carriage is A_i = (a_i, b_i, q_i). With g_i = B_i - p - A_i, the sphere equation (eq 15)
/// |B_i - A_i|^2 = M_i^2 reads
///   |p|^2 + 2 p . g_i + k_i = 0,   k_i = |g_i|^2 - M_i^2,
/// where g_i is linear in (c, s) and so is k_i once c^2 + s^2 = 1 is used:
///   k_i = P_i^2 + (Q_i - b_i)^2 + a_i^2 + q_i^2 - M_i^2 - 2 P_i a_i c + 2 P_i (Q_i - b_i) s.
/// The difference of two sphere equations is linear in p: 2 (g_i - g_j) . p = k_j - k_i. We take
/// the pairs (2, 1), (4, 3), (3, 1): chains on the same lateral bar have the same P (E1 = -1, -1
/// and +1, +1), so the first two rows are constant and only the third depends on theta. For
/// the 3 x 3 system G p = r, Cramer's rule gives p = N / D with D = det G of degree 1 in (c, s)
/// and N of degree 2. Sphere 1 multiplied by D^2,
///   F = |N|^2 + 2 D N . g_1 + D^2 k_1 = 0,
/// has degree 4 in (c, s); with c = (1 - T^2)/(1 + T^2), s = 2T/(1 + T^2) and the factor
/// (1 + T^2)^4 cleared it is a polynomial of degree eight in T, the degree of the chapter's
/// eq 24. The construction tracks each entry's true degree in (c, s) (a constant is not
/// written over (1 + T^2)): treating every entry as linear would multiply F by spurious powers
/// of (1 + T^2) (roots T = +-i) and raise the degree. D^2 is not a factor of F: where D = 0
/// and F = 0 with T real, N = 0 too; those are the poses where the three linear equations leave
/// z free (e.g. all q_i equal, G's z column zero), then p is the least-squares point plus the
/// null direction of G scaled by the two roots of sphere 1.
/// The leading coefficient is F at theta = pi: it vanishes when theta = pi solves the system
/// (T infinite), which is then tried as a candidate of its own.
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/h4.hpp>
#include <pkmfe/models/kinematic_indices.hpp>
#include <unsupported/Eigen/Polynomials>

namespace pkmfe {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// Largest accepted residual of a polished solution (m).
constexpr double kResidualTol = 1e-10;
/// Newton steps at most: a root's T is accurate to ~1e-8 (a double root) or better, and two or
/// three steps reach rounding; a wrong root must not be rescued from afar.
constexpr int kNewtonSteps = 4;
/// Roots with |Im T| below this times (1 + |T|) are tried as real (Newton decides).
constexpr double kRealTol = 1e-5;

using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;

/// A polynomial of degree k in (c, s), stored as n(T) / (1 + T^2)^k: n holds the 2k + 1
/// coefficients of ascending powers of T.
struct CsPoly {
  VecX n = VecX::Zero(1);
  int k = 0;
};

VecX convolve(const VecX& a, const VecX& b) {
  VecX out = VecX::Zero(a.size() + b.size() - 1);
  for (int i = 0; i < a.size(); ++i) out.segment(i, b.size()) += a(i) * b;
  return out;
}

/// The same value written over (1 + T^2)^k, k >= a.k.
CsPoly lifted(const CsPoly& a, int k) {
  CsPoly out = a;
  const VecX one_plus_t2 = (VecX(3) << 1, 0, 1).finished();
  for (; out.k < k; ++out.k) out.n = convolve(out.n, one_plus_t2);
  return out;
}

CsPoly operator+(const CsPoly& a, const CsPoly& b) {
  const int k = std::max(a.k, b.k);
  CsPoly out = lifted(a, k);
  out.n += lifted(b, k).n;
  return out;
}

CsPoly operator*(const CsPoly& a, const CsPoly& b) { return {convolve(a.n, b.n), a.k + b.k}; }

CsPoly operator*(double w, const CsPoly& a) { return {w * a.n, a.k}; }

CsPoly operator-(const CsPoly& a, const CsPoly& b) { return a + (-1.0) * b; }

/// A linear form a0 + ac c + as s of (c, s).
struct Linear {
  double a0 = 0, ac = 0, as = 0;
  Linear operator-(const Linear& o) const { return {a0 - o.a0, ac - o.ac, as - o.as}; }
  Linear operator*(double w) const { return {w * a0, w * ac, w * as}; }
  double at(double c, double s) const { return a0 + ac * c + as * s; }
  /// As a CsPoly: degree 0 when it is a constant (exactly), else a0 (1 + T^2) + ac (1 - T^2)
  /// + 2 as T over (1 + T^2).
  CsPoly poly() const {
    if (ac == 0.0 && as == 0.0) return {(VecX(1) << a0).finished(), 0};
    return {(VecX(3) << a0 + ac, 2 * as, a0 - ac).finished(), 1};
  }
};

/// The four chains' data: B_i = p + (P c, P s + Q, 0), A_i = (a, b, q).
struct Chains {
  std::array<Vec3, 4> guide;        ///< P_i = (a_i, b_i, 0) (m)
  std::array<double, 4> P, Q, rod;  ///< h E1_i, d E2_i, M_i (m)
};

Chains chains_of(const H4& f) {
  Chains g;
  const Pose zero = Pose::from_rotation_z(Vec3::Zero(), 0.0);
  for (int i = 0; i < 4; ++i) {
    g.guide[i] = f.guide_points()[i];
    const Vec3 offset = f.solve_chain(i, zero).B;  // (h E1_i, d E2_i, 0): B_i at p = 0
    g.P[i] = offset.x();
    g.Q[i] = offset.y();
    g.rod[i] = f.parameter(i < 2 ? "rod_length_12" : "rod_length_34");
  }
  return g;
}

/// g_i = B_i - p - A_i as three linear forms, and k_i = |g_i|^2 - M_i^2.
struct Sphere {
  std::array<Linear, 3> g;
  Linear k;
};

Sphere sphere(const Chains& ch, int i, double q) {
  const double a = ch.guide[i].x(), b = ch.guide[i].y(), P = ch.P[i], Q = ch.Q[i];
  Sphere s;
  s.g = {Linear{-a, P, 0}, Linear{Q - b, 0, P}, Linear{-q, 0, 0}};
  s.k = {P * P + (Q - b) * (Q - b) + a * a + q * q - ch.rod[i] * ch.rod[i], -2 * P * a,
         2 * P * (Q - b)};
  return s;
}

/// The linear system G p = r from the sphere pairs (2, 1), (4, 3), (3, 1) (0-based below).
struct LinearSystem {
  std::array<std::array<Linear, 3>, 3> G;
  std::array<Linear, 3> r;
};

LinearSystem differences(const std::array<Sphere, 4>& sp) {
  const int pairs[3][2] = {{1, 0}, {3, 2}, {2, 0}};
  LinearSystem ls;
  for (int row = 0; row < 3; ++row) {
    const Sphere &i = sp[pairs[row][0]], &j = sp[pairs[row][1]];
    for (int col = 0; col < 3; ++col) ls.G[row][col] = (i.g[col] - j.g[col]) * 2.0;
    ls.r[row] = j.k - i.k;
  }
  return ls;
}

std::array<Sphere, 4> spheres(const Chains& ch, const VecX& q) {
  return {sphere(ch, 0, q(0)), sphere(ch, 1, q(1)), sphere(ch, 2, q(2)), sphere(ch, 3, q(3))};
}

using CsMat = std::array<std::array<CsPoly, 3>, 3>;

CsPoly det3(const CsMat& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/// F (header comment) as a polynomial in T, size 9 (degree 4 in (c, s)), unscaled.
VecX polynomial(const Chains& ch, const VecX& q) {
  const std::array<Sphere, 4> sp = spheres(ch, q);
  const LinearSystem ls = differences(sp);
  CsMat G;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) G[r][c] = ls.G[r][c].poly();
  const CsPoly D = det3(G);
  std::array<CsPoly, 3> N;
  for (int col = 0; col < 3; ++col) {
    CsMat Gc = G;
    for (int r = 0; r < 3; ++r) Gc[r][col] = ls.r[r].poly();
    N[col] = det3(Gc);
  }
  CsPoly F = D * D * sp[0].k.poly();
  for (int col = 0; col < 3; ++col)
    F = F + N[col] * N[col] + 2.0 * (D * N[col] * sp[0].g[col].poly());
  return lifted(F, 4).n;
}

void require_q(const VecX& q) {
  if (q.size() != 4 || !q.allFinite())
    throw InputError("h4 forward kinematics: q must hold 4 finite carriage positions (got size " +
                     std::to_string(q.size()) + (q.allFinite() ? ")" : ", not finite)"));
}

/// theta values to try: the near-real roots of F, and pi when F's leading coefficient vanishes.
std::vector<double> candidate_angles(const VecX& F) {
  const double scale = F.cwiseAbs().maxCoeff();
  std::vector<double> out;
  if (!(scale > 0.0) || !std::isfinite(scale)) return out;
  int deg = static_cast<int>(F.size()) - 1;
  while (deg > 0 && std::abs(F(deg)) <= 1e-10 * scale) --deg;
  if (deg < static_cast<int>(F.size()) - 1) out.push_back(kPi);  // T = infinity
  if (deg < 1) return out;
  Eigen::PolynomialSolver<double, Eigen::Dynamic> solver(VecX(F.head(deg + 1) / scale));
  for (const std::complex<double>& T : solver.roots())
    if (std::abs(T.imag()) <= kRealTol * (1.0 + std::abs(T)))
      out.push_back(2 * std::atan(T.real()));
  return out;
}

/// Positions p solving the three linear equations at theta (one, or two when G leaves z free:
/// then the two points of the null line on sphere 1).
std::vector<Vec3> positions_at(const std::array<Sphere, 4>& sp, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  const LinearSystem ls = differences(sp);
  Mat3 G;
  Vec3 r, g1;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) G(row, col) = ls.G[row][col].at(c, s);
    r(row) = ls.r[row].at(c, s);
    g1(row) = sp[0].g[row].at(c, s);
  }
  Eigen::JacobiSVD<Mat3> svd(G, Eigen::ComputeFullU | Eigen::ComputeFullV);
  svd.setThreshold(1e-8);  // below: z free, p0 the minimum-norm least-squares point
  const Vec3 sv = svd.singularValues();
  const Vec3 p0 = svd.solve(r);
  if (sv(2) > 1e-8 * sv(0)) return {p0};
  // |p0 + t n|^2 + 2 (p0 + t n) . g1 + k1 = 0 with |n| = 1: t^2 + 2 b t + e = 0.
  const Vec3 n = svd.matrixV().col(2);
  const double b = n.dot(p0 + g1), e = p0.squaredNorm() + 2 * p0.dot(g1) + sp[0].k.at(c, s);
  const double disc = b * b - e;
  const double root = std::sqrt(std::max(disc, 0.0));
  return {p0 + (-b + root) * n, p0 + (-b - root) * n};
}

/// Ball-joint centre B_i and carriage A_i at task coordinates x = (p, theta).
Vec3 ball(const Chains& ch, int i, const Vec4& x) {
  return Vec3(x(0) + ch.P[i] * std::cos(x(3)), x(1) + ch.P[i] * std::sin(x(3)) + ch.Q[i], x(2));
}

Vec3 carriage(const Chains& ch, int i, const VecX& q) { return ch.guide[i] + q(i) * Vec3::UnitZ(); }

/// |B_i - A_i| - M_i (m).
Vec4 sphere_residuals(const Chains& ch, const VecX& q, const Vec4& x) {
  Vec4 f;
  for (int i = 0; i < 4; ++i) f(i) = (ball(ch, i, x) - carriage(ch, i, q)).norm() - ch.rod[i];
  return f;
}

/// Newton's method on sphere_residuals (row i: u_i^T [I, dB_i/dtheta], u_i the unit rod).
Vec4 polished(const Chains& ch, const VecX& q, Vec4 x) {
  for (int it = 0; it < kNewtonSteps; ++it) {
    const Vec4 f = sphere_residuals(ch, q, x);
    if (!f.allFinite() || f.cwiseAbs().maxCoeff() < 1e-15) break;
    Mat4 J;
    for (int i = 0; i < 4; ++i) {
      const Vec3 u = (ball(ch, i, x) - carriage(ch, i, q)).normalized();
      const Vec3 dB(-ch.P[i] * std::sin(x(3)), ch.P[i] * std::cos(x(3)), 0.0);
      J.row(i) << u.transpose(), u.dot(dB);
    }
    const Vec4 dx = J.fullPivLu().solve(-f);
    if (!dx.allFinite()) break;
    x += dx;
    if (dx.norm() < 1e-15) break;
  }
  x(3) = std::remainder(x(3), 2 * kPi);
  return x;
}

double wrapped(double angle) { return std::remainder(angle, 2 * kPi); }

bool same_solution(const H4::ForwardSolution& a, const Vec4& x) {
  return (a.pose.position - x.head<3>()).norm() < 1e-9 &&
         std::abs(wrapped(a.pose.rotation_z() - x(3))) < 1e-9;
}

/// Branch and reachability of a polished solution x.
H4::ForwardSolution classified(const H4& f, const Chains& ch, const VecX& q, const Vec4& x,
                               double residual) {
  H4::ForwardSolution s;
  s.pose = Pose::from_rotation_z(x.head<3>(), x(3));
  s.residual = residual;
  s.on_branch = true;
  for (int i = 0; i < 4 && s.on_branch; ++i)
    if (q(i) < ball(ch, i, x).z() - 1e-9) {
      s.on_branch = false;
      s.reason = "chain" + std::to_string(i + 1) +
                 ": carriage below its ball joints (the other root of the inverse kinematics)";
    }
  if (!s.on_branch) return s;
  const IkResult ik = f.inverse_kinematics(s.pose);
  s.reachable = ik.reachable;
  s.reason = ik.reason;
  return s;
}

/// The family's characteristic length (m) for the distance between poses.
double pose_length(const H4& f) {
  const Pose home = f.home_pose();
  if (f.inverse_kinematics(home).reachable) {
    const std::vector<ActuatorKind> kinds(4, ActuatorKind::linear);
    const double L = characteristic_length(f.inverse_jacobian(home), f.task_basis(), kinds);
    if (std::isfinite(L) && L > 0.0) return L;
  }
  return f.parameter("h");
}

}  // namespace

VecX H4::forward_polynomial(const VecX& q) const {
  require_q(q);
  const VecX F = polynomial(chains_of(*this), q);
  const double scale = F.cwiseAbs().maxCoeff();
  return scale > 0.0 ? VecX(F / scale) : F;
}

std::vector<H4::ForwardSolution> H4::forward_kinematics_all(const VecX& q) const {
  require_q(q);
  const Chains ch = chains_of(*this);
  const std::array<Sphere, 4> sp = spheres(ch, q);
  std::vector<ForwardSolution> out;
  for (double theta : candidate_angles(polynomial(ch, q)))
    for (const Vec3& p : positions_at(sp, theta)) {
      const Vec4 x = polished(ch, q, (Vec4() << p, theta).finished());
      const double residual = sphere_residuals(ch, q, x).cwiseAbs().maxCoeff();
      if (!(residual <= kResidualTol)) continue;
      if (std::any_of(out.begin(), out.end(),
                      [&](const ForwardSolution& s) { return same_solution(s, x); }))
        continue;
      out.push_back(classified(*this, ch, q, x, residual));
    }
  std::sort(out.begin(), out.end(), [](const ForwardSolution& a, const ForwardSolution& b) {
    return a.pose.rotation_z() < b.pose.rotation_z();
  });
  return out;
}

std::optional<Pose> H4::forward_kinematics(const VecX& q, const Pose& near) const {
  const std::vector<ForwardSolution> all = forward_kinematics_all(q);
  const double L = pose_length(*this);
  std::optional<Pose> best;
  double best_distance = 0.0;
  for (const ForwardSolution& s : all) {
    if (!s.reachable) continue;
    const double dtheta = wrapped(s.pose.rotation_z() - near.rotation_z());
    const double distance = std::hypot((s.pose.position - near.position).norm(), L * dtheta);
    if (!best || distance < best_distance) {
      best = s.pose;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace pkmfe
