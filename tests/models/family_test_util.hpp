#pragma once
/// Helpers shared by the family tests: matrix comparisons, platform twists of mobility modes,
/// forward kinematics by Newton iteration on the family's own inverse kinematics.
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "models/family.hpp"
#include "solver/analysis.hpp"

namespace pkmfe::testing {

/// ||A - B||_F / ||B||_F.
inline double rel_diff(const SparseMat& A, const SparseMat& B) {
  return (A - B).norm() / std::max(B.norm(), 1e-300);
}

inline double rel_diff(const MatX& A, const MatX& B) {
  return (A - B).norm() / std::max(B.norm(), 1e-300);
}

/// Platform twist [v; w] at the pose's reference point from a full-unknowns vector x (the
/// platform body's dofs are at its centre of mass).
inline Vec6 platform_twist(const System& sys, const Model& m, int body, const Vec3& ref,
                           const VecX& x) {
  Vec6 t;
  for (int d = 0; d < 6; ++d) t(d) = x(sys.dof(DofOwner::body(body), d));
  const Vec3 com = m.bodies()[body].com;
  t.head<3>() += t.tail<3>().cross(ref - com);
  return t;
}

/// Numerical rank of a matrix (singular values above tol times the largest).
inline int rank_of(const MatX& A, double tol) {
  Eigen::JacobiSVD<MatX> svd(A);
  const VecX s = svd.singularValues();
  int r = 0;
  for (int i = 0; i < s.size(); ++i)
    if (s(i) > tol * s(0)) ++r;
  return r;
}

/// Forward kinematics: the pose whose inverse kinematics gives q, by Newton's method on the
/// task coordinates starting at `start`. Returns false if it does not converge.
inline bool forward_kinematics(const Family& f, const VecX& q, const Pose& start, Pose& out) {
  Pose x = start;
  for (int it = 0; it < 50; ++it) {
    const IkResult ik = f.inverse_kinematics(x);
    const VecX dq = q - ik.q;
    if (dq.norm() < 1e-13) {
      out = x;
      return true;
    }
    const MatX J = f.jacobian(x);
    x = f.displaced(x, J * dq);
  }
  return false;
}

}  // namespace pkmfe::testing
