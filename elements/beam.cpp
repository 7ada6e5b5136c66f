#include <Eigen/Geometry>
#include <cmath>
#include <pkmfe/elements/beam.hpp>
#include <pkmfe/elements/error.hpp>
#include <sstream>

namespace pkmfe {

namespace {

using Mat4 = Eigen::Matrix4d;

/// Angle (rad) below which a beam counts as vertical for the default reference vector, and below
/// which a user `up` counts as parallel to the beam axis.
constexpr double kParallelAngle = 1e-6;

/// Dof indices [translation 1, rotation 1, translation 2, rotation 2] of the two bending planes,
/// and the sign s of the rotation dof with respect to the slope: x-y plane (v, rz), rz = +dv/dx;
/// x-z plane (w, ry), ry = -dw/dx (right-handed local axes).
constexpr int kPlaneXY[4] = {1, 5, 7, 11};
constexpr int kPlaneXZ[4] = {2, 4, 8, 10};

void check_length(double L) {
  if (L > 0.0 && std::isfinite(L)) return;
  std::ostringstream os;
  os << "beam: element length must be positive and finite (got " << L << ")";
  throw InputError(os.str());
}

/// Shear-flexibility parameter Phi = 12 E I / (G As L^2) (Przemieniecki 1968, sec 5.6);
/// 0 for Euler-Bernoulli theory or a zero shear area (rigid in shear).
double shear_parameter(double L, double I, double As, const Material& m, BeamTheory theory) {
  if (theory != BeamTheory::timoshenko || As == 0.0) return 0.0;
  if (!(m.G > 0.0) || !(As > 0.0)) {
    std::ostringstream os;
    os << "beam: Timoshenko theory needs G > 0 and a shear area >= 0 (got G = " << m.G
       << ", As = " << As << ")";
    throw InputError(os.str());
  }
  return 12.0 * m.E * I / (m.G * As * L * L);
}

/// Adds the 4x4 block B (written for [v1, theta1, v2, theta2] with theta = dv/dx) to the dofs
/// `idx` of K, the rotation dofs with sign s: K += S B S, S = diag(1, s, 1, s).
void add_plane(Mat12& K, const Mat4& B, const int (&idx)[4], double s) {
  const double sg[4] = {1.0, s, 1.0, s};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) K(idx[i], idx[j]) += sg[i] * sg[j] * B(i, j);
}

/// Bending stiffness of one plane for [v1, theta1, v2, theta2], theta = dv/dx, with shear
/// parameter Phi (Przemieniecki 1968, eq 5.139; Phi = 0 is the Euler-Bernoulli eq 5.116):
///   EI / ((1 + Phi) L^3) [ 12    6L          -12   6L
///                          6L   (4+Phi)L^2  -6L   (2-Phi)L^2
///                         -12  -6L           12  -6L
///                          6L   (2-Phi)L^2  -6L   (4+Phi)L^2 ].
Mat4 bending_stiffness(double L, double EI, double phi) {
  const double c = EI / ((1.0 + phi) * L * L * L);
  const double a = 12.0 * c, b = 6.0 * c * L;
  const double d = (4.0 + phi) * c * L * L, e = (2.0 - phi) * c * L * L;
  Mat4 B;
  B << a, b, -a, b,   //
      b, d, -b, e,    //
      -a, -b, a, -b,  //
      b, e, -b, d;
  return B;
}

/// Consistent bending mass of one plane for [v1, theta1, v2, theta2], theta = dv/dx, including
/// shear deformation (Przemieniecki 1968, eq 11.53; Phi = 0 gives the Euler-Bernoulli eq 11.41):
/// translational inertia rho A L / (1 + Phi)^2 times
///   m11 = 13/35 + 7/10 Phi + 1/3 Phi^2,            m12 = (11/210 + 11/120 Phi + 1/24 Phi^2) L,
///   m13 = 9/70 + 3/10 Phi + 1/6 Phi^2,             m14 = -(13/420 + 3/40 Phi + 1/24 Phi^2) L,
///   m22 = (1/105 + 1/60 Phi + 1/120 Phi^2) L^2,    m24 = -(1/140 + 1/60 Phi + 1/120 Phi^2) L^2,
/// plus rotary inertia rho I / ((1 + Phi)^2 L) times
///   r11 = 6/5, r12 = (1/10 - 1/2 Phi) L, r13 = -6/5, r14 = r12,
///   r22 = (2/15 + 1/6 Phi + 1/3 Phi^2) L^2,        r24 = (-1/30 - 1/6 Phi + 1/6 Phi^2) L^2,
/// completed by symmetry about both diagonals (m33 = m11, m34 = -m12, m23 = -m14, ...).
/// rhoA, rhoI: mass and rotary inertia per unit length (kg/m, kg m).
Mat4 bending_mass(double L, double rhoA, double rhoI, double phi) {
  const double p = phi, p2 = phi * phi, q = 1.0 / ((1.0 + phi) * (1.0 + phi));
  const double ct = rhoA * L * q;
  const double m11 = ct * (13.0 / 35.0 + 7.0 / 10.0 * p + 1.0 / 3.0 * p2);
  const double m12 = ct * L * (11.0 / 210.0 + 11.0 / 120.0 * p + 1.0 / 24.0 * p2);
  const double m13 = ct * (9.0 / 70.0 + 3.0 / 10.0 * p + 1.0 / 6.0 * p2);
  const double m14 = -ct * L * (13.0 / 420.0 + 3.0 / 40.0 * p + 1.0 / 24.0 * p2);
  const double m22 = ct * L * L * (1.0 / 105.0 + 1.0 / 60.0 * p + 1.0 / 120.0 * p2);
  const double m24 = -ct * L * L * (1.0 / 140.0 + 1.0 / 60.0 * p + 1.0 / 120.0 * p2);
  Mat4 Mt;
  Mt << m11, m12, m13, m14,  //
      m12, m22, -m14, m24,   //
      m13, -m14, m11, -m12,  //
      m14, m24, -m12, m22;
  const double cr = rhoI * q / L;
  const double r11 = cr * 6.0 / 5.0;
  const double r12 = cr * L * (1.0 / 10.0 - 0.5 * p);
  const double r22 = cr * L * L * (2.0 / 15.0 + 1.0 / 6.0 * p + 1.0 / 3.0 * p2);
  const double r24 = cr * L * L * (-1.0 / 30.0 - 1.0 / 6.0 * p + 1.0 / 6.0 * p2);
  Mat4 Mr;
  Mr << r11, r12, -r11, r12,  //
      r12, r22, -r12, r24,    //
      -r11, -r12, r11, -r12,  //
      r12, r24, -r12, r22;
  return Mt + Mr;
}

}  // namespace

/// Local frame of a beam, as documented in beam.hpp: x = (xb - xa) / L; z = the component of the
/// reference vector normal to x, normalised; y = z x x; then a roll r about x:
/// y' = cos(r) y + sin(r) z, z' = -sin(r) y + cos(r) z.
Mat3 beam_frame(const Vec3& xa, const Vec3& xb, const BeamOrientation& orientation) {
  if (!xa.allFinite() || !xb.allFinite())
    throw InputError("beam: end node coordinates are not finite");
  if (!orientation.up.allFinite() || !std::isfinite(orientation.roll))
    throw InputError("beam: orientation (up vector or roll) is not finite");
  const Vec3 d = xb - xa;
  const double L = d.norm();
  if (L <= 1e-12 * (1.0 + xa.norm())) {
    std::ostringstream os;
    os << "beam: zero length (|xb - xa| = " << L << ")";
    throw InputError(os.str());
  }
  const Vec3 x = d / L;

  Vec3 ref = orientation.up;
  const double up_norm = ref.norm();
  if (up_norm > 0.0) {
    // |x cross u| = sin(angle between axis and up).
    if (x.cross(ref / up_norm).norm() < std::sin(kParallelAngle))
      throw InputError("beam: the 'up' reference vector is parallel to the beam axis");
  } else {
    ref = Vec3::UnitZ();
    if (x.cross(ref).norm() < std::sin(kParallelAngle)) ref = Vec3::UnitX();
  }
  const Vec3 z0 = (ref - ref.dot(x) * x).normalized();
  const Vec3 y0 = z0.cross(x);

  const double c = std::cos(orientation.roll), s = std::sin(orientation.roll);
  Mat3 R;
  R.row(0) = x.transpose();
  R.row(1) = (c * y0 + s * z0).transpose();
  R.row(2) = (-s * y0 + c * z0).transpose();
  return R;
}

Mat12 beam_transformation(const Mat3& R) {
  Mat12 T = Mat12::Zero();
  for (int k = 0; k < 4; ++k) T.block<3, 3>(3 * k, 3 * k) = R;
  return T;
}

Mat12 beam_to_global(const Mat3& R, const Mat12& A) {
  Mat12 G;
  for (int J = 0; J < 4; ++J) {
    for (int I = 0; I < 4; ++I) {
      const Mat3 AR = A.block<3, 3>(3 * I, 3 * J) * R;
      G.block<3, 3>(3 * I, 3 * J).noalias() = R.transpose() * AR;
    }
  }
  return G;
}

/// Przemieniecki 1968, eq 5.116 (Euler-Bernoulli) and eq 5.139 (Timoshenko): axial EA/L,
/// torsion GJ/L, bending in x-y (v, rz) with Iz and Phi_y = 12 E Iz / (G Asy L^2), bending in x-z
/// (w, ry) with Iy and Phi_z = 12 E Iy / (G Asz L^2); the w-ry couplings carry the opposite sign
/// of the v-rz ones because ry = -dw/dx.
Mat12 beam_stiffness_local(double L, const Section& s, const Material& m, BeamTheory theory) {
  check_length(L);
  Mat12 K = Mat12::Zero();
  const double ka = m.E * s.A / L;
  K(0, 0) = K(6, 6) = ka;
  K(0, 6) = K(6, 0) = -ka;
  const double kt = m.G * s.J / L;
  K(3, 3) = K(9, 9) = kt;
  K(3, 9) = K(9, 3) = -kt;
  const double phi_y = shear_parameter(L, s.Iz, s.Asy, m, theory);
  const double phi_z = shear_parameter(L, s.Iy, s.Asz, m, theory);
  add_plane(K, bending_stiffness(L, m.E * s.Iz, phi_y), kPlaneXY, 1.0);
  add_plane(K, bending_stiffness(L, m.E * s.Iy, phi_z), kPlaneXZ, -1.0);
  return K;
}

/// consistent: Przemieniecki 1968, eq 11.41 (Euler-Bernoulli, with rotary inertia rho Iy, rho Iz
/// per length) or eq 11.53 (Timoshenko); axial rho A L [1/3 1/6; 1/6 1/3]; torsion
/// rho Ip L [1/3 1/6; 1/6 1/3] with the polar moment Ip = Iy + Iz (docs/book-notes.md: reading
/// the chapter's I_x as rho J is the rotary inertia only for circular sections, where J = Ip:
/// the torsion constant J governs stiffness, Ip inertia).
/// lumped: Ch.5 eqs 35-36 — each end node carries half the mass m = rho A L in each translation
/// and the mass dyad's inertia of its half-beam about the half's own centre of mass (eq 35 is a
/// dyad about the centre of mass; the offset to the node is what a diagonal matrix cannot hold):
/// rho Ip L/2 about x (Ip = Iy + Iz), rho A (L/2)^3 / 12 + rho Iy L/2 about y, rho A (L/2)^3 / 12 +
/// rho Iz L/2 about z. (The inertia about the node, (L/2)^3/3, over-weights the rotations fourfold
/// and slows convergence.) lumped_translational: the same translations, no rotational inertia.
Mat12 beam_mass_local(double L, const Section& s, const Material& m, MassModel mass,
                      BeamTheory theory) {
  check_length(L);
  Mat12 M = Mat12::Zero();
  const double rho = m.rho;
  const double mt = rho * s.A * L;
  if (mass == MassModel::consistent) {
    M(0, 0) = M(6, 6) = mt / 3.0;
    M(0, 6) = M(6, 0) = mt / 6.0;
    const double jt = rho * (s.Iy + s.Iz) * L;  // polar moment Ip = Iy + Iz, not J
    M(3, 3) = M(9, 9) = jt / 3.0;
    M(3, 9) = M(9, 3) = jt / 6.0;
    const double phi_y = shear_parameter(L, s.Iz, s.Asy, m, theory);
    const double phi_z = shear_parameter(L, s.Iy, s.Asz, m, theory);
    add_plane(M, bending_mass(L, rho * s.A, rho * s.Iz, phi_y), kPlaneXY, 1.0);
    add_plane(M, bending_mass(L, rho * s.A, rho * s.Iy, phi_z), kPlaneXZ, -1.0);
    return M;
  }
  const double h = 0.5 * L;
  for (int n = 0; n < 2; ++n) {
    const int o = 6 * n;
    M(o, o) = M(o + 1, o + 1) = M(o + 2, o + 2) = 0.5 * mt;
    if (mass == MassModel::lumped) {
      M(o + 3, o + 3) = rho * (s.Iy + s.Iz) * h;
      M(o + 4, o + 4) = rho * s.A * h * h * h / 12.0 + rho * s.Iy * h;
      M(o + 5, o + 5) = rho * s.A * h * h * h / 12.0 + rho * s.Iz * h;
    }
  }
  return M;
}

Vec12 beam_end_forces_local(const Mat12& K_local, const Mat3& R, const Vec12& u_global) {
  Vec12 u_local;
  for (int k = 0; k < 4; ++k) u_local.segment<3>(3 * k) = R * u_global.segment<3>(3 * k);
  return K_local * u_local;
}

const char* to_string(BeamTheory theory) {
  switch (theory) {
    case BeamTheory::euler_bernoulli:
      return "euler-bernoulli";
    case BeamTheory::timoshenko:
      return "timoshenko";
  }
  return "?";
}

std::optional<BeamTheory> parse_beam_theory(const std::string& name) {
  for (const BeamTheory b : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko})
    if (name == to_string(b)) return b;
  return std::nullopt;
}

const char* to_string(MassModel mass) {
  switch (mass) {
    case MassModel::consistent:
      return "consistent";
    case MassModel::lumped:
      return "lumped";
    case MassModel::lumped_translational:
      return "lumped_translational";
  }
  return "?";
}

std::optional<MassModel> parse_mass_model(const std::string& name) {
  for (const MassModel m :
       {MassModel::consistent, MassModel::lumped, MassModel::lumped_translational})
    if (name == to_string(m)) return m;
  return std::nullopt;
}

}  // namespace pkmfe
