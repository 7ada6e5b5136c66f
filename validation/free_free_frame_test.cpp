/// A free-free random 3D frame: exactly six rigid-body modes at zero frequency, all other
/// frequencies positive.
///
/// Source: rigid-body kinematics. An unsupported connected elastic structure stores no strain
/// energy exactly in the rigid motions u(r) = a + theta x r, rotation theta at every node; they
/// form a 6-dimensional space (mobility 6), and every elastic mode is mass-orthogonal to it
/// (e.g. M. Geradin, D. J. Rixen, Mechanical Vibrations, 3rd ed., Wiley, 2015, rigid-body
/// modes).
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <random>
#include <set>
#include <string>
#include <utility>

#include "report.hpp"

namespace pkmfe {
namespace {

using validation::check;
using validation::ReportRow;

/// Ten nodes at random in a 2 m box, a random spanning tree (so the frame is connected) plus
/// eight random extra members, random rectangular sections and rolls, 4 elements per member.
/// Deterministic (fixed seed): the same frame on every run.
Model random_frame() {
  std::mt19937 rng(20240611u);
  std::uniform_real_distribution<double> box(0.0, 2.0), dim(0.02, 0.06), roll(0.0, 3.0);
  Model m;
  m.name = "random_free_frame";
  const int nodes = 10;
  for (int i = 0; i < nodes; ++i)
    m.add_node("n" + std::to_string(i), Vec3(box(rng), box(rng), box(rng)));
  std::set<std::pair<int, int>> edges;
  for (int i = 1; i < nodes; ++i) {
    std::uniform_int_distribution<int> pick(0, i - 1);
    edges.insert({pick(rng), i});
  }
  std::uniform_int_distribution<int> any(0, nodes - 1);
  while (static_cast<int>(edges.size()) < nodes - 1 + 8) {
    int a = any(rng), b = any(rng);
    if (a == b) continue;
    if (a > b) std::swap(a, b);
    edges.insert({a, b});
  }
  const Material steel = Material::from_nu(210e9, 0.3, 7850.0);
  int k = 0;
  for (const auto& [a, b] : edges) {
    BeamOrientation o;
    o.roll = roll(rng);
    m.add_beam("m" + std::to_string(k++), a, b, Section::rectangle(dim(rng), dim(rng)), steel, 4,
               o);
  }
  return m;
}

/// The six rigid motions over the full unknowns x (6 per node): translations along X, Y, Z and
/// rotations about X, Y, Z through the origin (u = theta x r, rotation theta).
MatX rigid_motions(const Model& m, const System& sys) {
  MatX R = MatX::Zero(sys.full_dofs(), 6);
  for (int i = 0; i < static_cast<int>(m.nodes().size()); ++i) {
    const Vec3& r = m.nodes()[i].x;
    for (int j = 0; j < 3; ++j) {
      const Vec3 e = Vec3::Unit(j);
      for (int d = 0; d < 3; ++d) {
        R(sys.dof(DofOwner::node(i), d), j) = e(d);
        R(sys.dof(DofOwner::node(i), d), 3 + j) = e.cross(r)(d);
        R(sys.dof(DofOwner::node(i), 3 + d), 3 + j) = e(d);
      }
    }
  }
  return R;
}

void run_free_frame(MassModel mass, bool dense) {
  const Model m = random_frame();
  SystemOptions so;
  so.mass = mass;
  System sys(m, so);
  ASSERT_EQ(sys.reduced_dofs(), sys.full_dofs());  // nothing is constrained

  const std::string case_name = std::string("free-free random frame, 17 members, ") +
                                (mass == MassModel::consistent ? "consistent" : "lumped") + ", " +
                                (dense ? "dense" : "sparse");
  const MobilityResult mob = analyse_mobility(sys);
  ReportRow mrow;
  mrow.case_name = case_name;
  mrow.quantity = "mobility (zero-stiffness modes)";
  mrow.reference = 6;
  mrow.value = mob.mobility;
  mrow.tolerance = 0.5;
  mrow.absolute = true;
  mrow.source = validation::kRigidBody;
  check(mrow);

  EigenOptions eo;
  eo.modes = 12;
  eo.force_dense = dense;
  eo.force_sparse = !dense;
  const ModalResult r = solve_modal(sys, eo);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.frequencies_hz.size(), 12);
  const double f7 = r.frequencies_hz(6);
  EXPECT_GT(f7, 0.0);

  // Six zero frequencies: relative to the first elastic one.
  double worst_zero = 0.0;
  for (int k = 0; k < 6; ++k) worst_zero = std::max(worst_zero, r.frequencies_hz(k) / f7);
  ReportRow zrow;
  zrow.case_name = case_name;
  zrow.quantity = "max(f1..f6) / f7";
  zrow.reference = 0.0;
  zrow.value = worst_zero;
  zrow.tolerance = 1e-4;
  zrow.absolute = true;
  zrow.source = validation::kRigidBody;
  check(zrow);
  // The rest positive and increasing, well separated from the zero modes.
  for (int k = 6; k < 12; ++k) {
    EXPECT_GT(r.frequencies_hz(k), 1e3 * worst_zero * f7) << "mode " << k + 1;
    if (k > 6) {
      EXPECT_GE(r.frequencies_hz(k), r.frequencies_hz(k - 1)) << "mode " << k + 1;
    }
  }

  // The six zero modes span exactly the rigid motions: the rigid motions R are reproduced by
  // their M-projection onto the zero modes Phi0 (mass-normalised), and are M-orthogonal to the
  // elastic modes.
  const SparseMat Mf = sys.M_full();
  const MatX R = rigid_motions(m, sys);
  const MatX phi0 = r.modes.leftCols(6);
  const MatX phie = r.modes.rightCols(6);
  const MatX MR = Mf * R;
  const MatX residual = R - phi0 * (phi0.transpose() * MR);
  double span_error = 0.0, orthogonality = 0.0;
  for (int j = 0; j < 6; ++j) {
    const double norm_m = std::sqrt(R.col(j).dot(MR.col(j)));
    span_error =
        std::max(span_error, std::sqrt(residual.col(j).dot(Mf * residual.col(j))) / norm_m);
    orthogonality = std::max(orthogonality, (phie.transpose() * MR.col(j)).norm() / norm_m);
  }
  ReportRow srow;
  srow.case_name = case_name;
  srow.quantity = "rigid motions outside span(zero modes), M-norm";
  srow.reference = 0.0;
  srow.value = span_error;
  srow.tolerance = 1e-6;
  srow.absolute = true;
  srow.source = validation::kRigidBody;
  check(srow);
  ReportRow orow = srow;
  orow.quantity = "elastic modes' M-projection on rigid motions";
  orow.value = orthogonality;
  check(orow);
}

TEST(FreeFreeFrame, SixRigidBodyModesConsistentSparse) {
  run_free_frame(MassModel::consistent, false);
}
TEST(FreeFreeFrame, SixRigidBodyModesConsistentDense) {
  run_free_frame(MassModel::consistent, true);
}
TEST(FreeFreeFrame, SixRigidBodyModesLumpedSparse) { run_free_frame(MassModel::lumped, false); }

}  // namespace
}  // namespace pkmfe
