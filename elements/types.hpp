#pragma once
/// \file types.hpp
/// Fixed-size Eigen aliases used throughout pkmfe.
///
/// Conventions (see docs/conventions.md): SI units; a nodal displacement array is
/// u = [ux uy uz rx ry rz] (small displacements, rotation vector), in the global frame unless a
/// name says "local".
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SparseCore>

namespace pkmfe {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat12 = Eigen::Matrix<double, 12, 12>;
using Vec12 = Eigen::Matrix<double, 12, 1>;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
/// 6 x m joint matrix (m <= 6 free joint coordinates), eq 1-3 of Ch.5.
using Mat6X = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
using SparseMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// Skew-symmetric matrix [a]x with [a]x b = a x b.
inline Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

}  // namespace pkmfe
