/// Natural frequencies through Model -> System -> solve_modal against closed forms.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/models/family.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/solver/cholmod_factor.hpp>
#include <string>

#include "test_models.hpp"

namespace pkmfe {
namespace {

using testing::all_fixed;
using testing::cantilever;
using testing::kPi;
using testing::steel;

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

Section square_section() {
  Section s;
  s.A = 1e-4;
  s.Iy = s.Iz = 1e-4 * 1e-4 / 12.0;  // 10 mm square
  s.J = 0.1406 * std::pow(0.01, 4);
  return s;
}

/// Euler-Bernoulli bending frequency (Blevins, Formulas for Natural Frequency and Mode Shape,
/// table 8-1): f = (beta L)^2 / (2 pi L^2) sqrt(E I / (rho A)).
double bending_hz(double betaL, double L, double EI, double rhoA) {
  return betaL * betaL / (2 * kPi * L * L) * std::sqrt(EI / rhoA);
}

// Cantilever: beta L = 1.875104, 4.694091, 7.854757; a square section gives each twice.
// Converged within 0.05%: consistent mass with 40 elements, lumped mass (error O(h^2), 0.4%
// on the third pair at 40) with 160; sparse and dense paths.
TEST(Modal, CantileverBendingFrequencies) {
  const double L = 1.0;
  const Section s = square_section();
  const double EI = steel().E * s.Iy, rhoA = steel().rho * s.A;
  const double betas[3] = {1.875104, 4.694091, 7.854757};
  for (MassModel mass : {MassModel::consistent, MassModel::lumped}) {
    Model m = cantilever(L, mass == MassModel::lumped ? 160 : 40, s);
    for (bool dense : {false, true}) {
      SystemOptions so;
      so.mass = mass;
      System sys(m, so);
      EigenOptions eo;
      eo.modes = 8;
      eo.force_dense = dense;
      eo.force_sparse = !dense;
      const ModalResult r = solve_modal(sys, eo);
      ASSERT_TRUE(r.ok()) << r.message;
      EXPECT_EQ(r.dense, dense);
      EXPECT_LT(r.residuals.maxCoeff(), mass == MassModel::lumped ? 1e-6 : 1e-8);
      // Bending modes picked by their shape (transverse motion dominant), so that the test
      // does not depend on where torsion and axial modes fall.
      std::vector<double> bending;
      for (int k = 0; k < r.frequencies_hz.size(); ++k) {
        const VecX& x = r.modes.col(k);
        double trans = 0, axial_tors = 0;
        for (int i = 0; i < static_cast<int>(m.nodes().size()); ++i) {
          trans += x.segment<2>(6 * i + 1).squaredNorm();
          axial_tors += x(6 * i) * x(6 * i) + x(6 * i + 3) * x(6 * i + 3) * 1e-4;
        }
        if (trans > axial_tors) bending.push_back(r.frequencies_hz(k));
      }
      ASSERT_GE(bending.size(), 6u);
      for (int k = 0; k < 6; ++k)
        EXPECT_LT(rel(bending[k], bending_hz(betas[k / 2], L, EI, rhoA)), 5e-4)
            << "mode " << k << (mass == MassModel::lumped ? " lumped" : " consistent") << " dense "
            << dense;
    }
  }
}

// Simply supported beam: f_n = (n pi)^2 / (2 pi L^2) sqrt(EI/rhoA). Pinned at both ends, the
// torsional rigid mode removed at one end.
TEST(Modal, SimplySupportedBeam) {
  const double L = 2.0;
  const Section s = square_section();
  Model m;
  const int a = m.add_node("a", Vec3::Zero());
  const int b = m.add_node("b", Vec3(L, 0, 0));
  m.add_beam("beam", a, b, s, steel(), 40);
  m.add_support(a, {true, true, true, true, false, false});
  m.add_support(b, {false, true, true, false, false, false});
  System sys(m);
  EigenOptions eo;
  eo.modes = 4;
  const ModalResult r = solve_modal(sys, eo);
  ASSERT_TRUE(r.ok()) << r.message;
  const double EI = steel().E * s.Iy, rhoA = steel().rho * s.A;
  for (int k = 0; k < 4; ++k)
    EXPECT_LT(rel(r.frequencies_hz(k), bending_hz((k / 2 + 1) * kPi, L, EI, rhoA)), 5e-4);
}

// Free-free beam: six rigid-body modes at zero, then beta L = 4.730041, 7.853205 (twice each).
TEST(Modal, FreeFreeBeamHasSixRigidModes) {
  const double L = 1.5;
  const Section s = square_section();
  Model m;
  const int a = m.add_node("a", Vec3::Zero());
  const int b = m.add_node("b", Vec3(L, 0, 0));
  m.add_beam("beam", a, b, s, steel(), 40);
  System sys(m);
  const MobilityResult mob = analyse_mobility(sys);
  EXPECT_EQ(mob.mobility, 6);
  EigenOptions eo;
  eo.modes = 10;
  const ModalResult r = solve_modal(sys, eo);
  ASSERT_TRUE(r.ok()) << r.message;
  const double EI = steel().E * s.Iy, rhoA = steel().rho * s.A;
  const double f1 = bending_hz(4.730041, L, EI, rhoA);
  for (int k = 0; k < 6; ++k) EXPECT_LT(r.frequencies_hz(k), 1e-4 * f1);
  EXPECT_LT(rel(r.frequencies_hz(6), f1), 5e-4);
  EXPECT_LT(rel(r.frequencies_hz(7), f1), 5e-4);
  EXPECT_LT(rel(r.frequencies_hz(8), bending_hz(7.853205, L, EI, rhoA)), 5e-4);
}

// Lumped mass with massless rotations still works (M only semi-definite), converging to the
// same limit as the consistent mass.
TEST(Modal, LumpedTranslationalMassConvergesToTheSameLimit) {
  const double L = 1.0;
  const Section s = square_section();
  Model m = cantilever(L, 60, s);
  SystemOptions so;
  so.mass = MassModel::lumped_translational;
  System sys(m, so);
  EigenOptions eo;
  eo.modes = 2;
  const ModalResult r = solve_modal(sys, eo);
  ASSERT_TRUE(r.ok()) << r.message;
  const double f1 = bending_hz(1.875104, L, steel().E * s.Iy, steel().rho * s.A);
  EXPECT_LT(rel(r.frequencies_hz(0), f1), 5e-4);
}

// Rigid body on springs, bounce and pitch (Thomson, Theory of Vibration, sec 5.3): springs
// k1 at x = -a and k2 at x = +b from the centre of mass; the 2x2 problem
// [k1+k2, k2 b - k1 a; k2 b - k1 a, k1 a^2 + k2 b^2] = w^2 diag(m, Iyy) in (z, -ry)... here
// written in (uz, ry) with uz(x) = uz - x ry.
TEST(Modal, RigidBodyOnSprings) {
  const double a = 0.4, b = 0.7, k1 = 2.0e5, k2 = 3.5e5, mass = 12.0, Iyy = 0.9;
  Model m;
  const int n1 = m.add_node("n1", Vec3(-a, 0, 0));
  const int n2 = m.add_node("n2", Vec3(b, 0, 0));
  const int c = m.add_node("c", Vec3(0, 0, 0));
  RigidBody body;
  body.name = "body";
  body.mass = mass;
  body.com = Vec3::Zero();
  body.inertia = Vec3(0.5, Iyy, 0.7).asDiagonal();
  body.nodes = {n1, n2, c};
  m.add_rigid_body(body);
  Spring s1, s2;
  s1.name = "k1";
  s1.node_a = n1;
  s1.k(2, 2) = k1;
  s2.name = "k2";
  s2.node_a = n2;
  s2.k(2, 2) = k2;
  m.add_spring(s1);
  m.add_spring(s2);
  m.add_support(c, {true, true, false, true, false, true});  // only uz and ry are free
  System sys(m);
  EXPECT_EQ(sys.reduced_dofs(), 2);  // the body's 6 dofs minus 4 restrained
  EigenOptions eo;
  eo.modes = 1;
  eo.force_dense = true;
  ModalResult r = solve_modal(sys, eo);
  ASSERT_TRUE(r.ok()) << r.message;
  // Closed form: det(K - w^2 M) = 0 with uz(x) = uz - x ry.
  const double K11 = k1 + k2, K12 = -(k2 * b - k1 * a), K22 = k1 * a * a + k2 * b * b;
  const double A = mass * Iyy, B = -(K11 * Iyy + K22 * mass), C = K11 * K22 - K12 * K12;
  const double w2 = (-B - std::sqrt(B * B - 4 * A * C)) / (2 * A);
  EXPECT_LT(rel(r.eigenvalues(0), w2), 1e-12);
}

// Point masses and joint masses add to the kinetic energy like a rigid translation: the mass
// matrix reduced onto a free rigid translation is the total mass.
TEST(Modal, MassMatrixCarriesEveryMass) {
  Model m;
  const int a = m.add_node("a", Vec3::Zero());
  const int b = m.add_node("b", Vec3(1, 0, 0));
  const int b2 = m.add_node("b2", Vec3(1, 0, 0));
  const int c = m.add_node("c", Vec3(1, 1, 0));
  m.add_beam("ab", a, b, square_section(), steel(), 3);
  m.add_beam("b2c", b2, c, square_section(), steel(), 3);
  Joint j;
  j.name = "s";
  j.type = JointType::spherical;
  j.node_a = b;
  j.node_b = b2;
  j.mass_a.m = 0.3;
  j.mass_b.m = 0.2;
  m.add_joint(j);
  m.add_point_mass(c, 1.5);
  RigidBody body;
  body.name = "tip";
  body.mass = 2.5;
  body.com = Vec3(1, 1.2, 0);
  body.nodes = {c};
  body.inertia = Mat3::Identity() * 0.01;
  m.add_rigid_body(body);
  System sys(m);
  const SparseMat Mf = sys.M_full();
  const double beams = 2 * steel().rho * square_section().A * 1.0;
  // A rigid translation along y: all node and body translations 1 in y, joint coordinates 0.
  VecX r = VecX::Zero(sys.full_dofs());
  for (int i = 0; i < sys.full_dofs(); ++i)
    if (sys.dof_info(i).kind != DofInfo::Kind::joint && sys.dof_info(i).local == 1) r(i) = 1.0;
  EXPECT_LT(rel(r.dot(Mf * r), beams + 0.3 + 0.2 + 1.5 + 2.5), 1e-12);
}

// A one-element cantilever has n = 6 independent dofs: all six modes can be asked for (the
// dense path serves them, even with force_sparse, which Spectra's Lanczos cannot), and they
// equal Eigen's dense generalized solver on (K, M); seven are refused.
TEST(Modal, AllModesOfASixDofModelEqualTheDenseReference) {
  Model m = cantilever(0.7, 1, square_section());
  System sys(m);
  const int n = sys.reduced_dofs();
  ASSERT_EQ(n, 6);
  const MatX K = MatX(sys.K()), M = MatX(sys.M());
  Eigen::GeneralizedSelfAdjointEigenSolver<MatX> ref(K, M);
  ASSERT_EQ(ref.info(), Eigen::Success);
  for (bool force_sparse : {false, true}) {
    EigenOptions eo;
    eo.modes = n;
    eo.force_sparse = force_sparse;
    const ModalResult r = solve_modal(sys, eo);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.status, Status::ok);
    EXPECT_TRUE(r.dense);
    ASSERT_EQ(r.eigenvalues.size(), n);
    for (int k = 0; k < n; ++k)
      EXPECT_NEAR(r.eigenvalues(k), ref.eigenvalues()(k), 1e-9 * ref.eigenvalues()(k)) << k;
    EXPECT_LT(r.residuals.maxCoeff(), 1e-9);
    // Mass-normalised modes over the full unknowns: x = T z, z' M z = I.
    EXPECT_EQ(r.modes.cols(), n);
  }
  EigenOptions too_many;
  too_many.modes = n + 1;
  const ModalResult r = solve_modal(sys, too_many);
  EXPECT_EQ(r.status, Status::invalid_input);
  EXPECT_NE(r.message.find("between 1 and 6"), std::string::npos) << r.message;
  EigenOptions none;
  none.modes = 0;
  EXPECT_EQ(solve_modal(sys, none).status, Status::invalid_input);
}

// An eigensolver failure keeps its status: a shift above the lowest eigenvalue makes
// K - sigma M indefinite.
TEST(Modal, EigensolverStatusIsPassedOn) {
  Model m = cantilever(1.0, 4, square_section());
  System sys(m);
  EigenOptions eo;
  eo.modes = 3;
  const ModalResult good = solve_modal(sys, eo);
  ASSERT_TRUE(good.ok()) << good.message;
  // The square section gives bending pairs: the shift goes between the first pair and the
  // next eigenvalue.
  ASSERT_GT(good.eigenvalues(2), 1.1 * good.eigenvalues(1));
  eo.shift = 0.5 * (good.eigenvalues(1) + good.eigenvalues(2));
  for (bool dense : {false, true}) {
    eo.force_dense = dense;
    eo.force_sparse = !dense;
    const ModalResult r = solve_modal(sys, eo);
    EXPECT_EQ(r.status, Status::not_positive_definite) << r.message;
  }
}

}  // namespace
}  // namespace pkmfe

namespace pkmfe {
namespace {

// reuse_stiffness_factor: with K positive definite the modes come from K's own factor at shift
// 0 (the K - sigma M factor is never made), and they are the same modes; with K singular (a
// mechanism) the given shift is used.
TEST(Modal, SharedStiffnessFactorGivesTheSameModesWithoutASecondFactor) {
  Section s = square_section();
  s.Iz = 2.0 * s.Iy;  // distinct bending frequencies in the two planes
  const Model m = cantilever(1.0, 40, s);
  System own(m), shared(m);
  EigenOptions eo;
  eo.modes = 8;
  const ModalResult a = solve_modal(own, eo);
  eo.reuse_stiffness_factor = true;
  const ModalResult b = solve_modal(shared, eo);
  ASSERT_TRUE(a.ok()) << a.message;
  ASSERT_TRUE(b.ok()) << b.message;
  EXPECT_FALSE(a.dense);
  EXPECT_TRUE(own.shifted_factor().analyzed());
  EXPECT_FALSE(shared.shifted_factor().analyzed());  // only K's factor was made
  EXPECT_TRUE(shared.stiffness_factor().ok());
  for (int k = 0; k < eo.modes; ++k) {
    EXPECT_LT(rel(b.frequencies_hz(k), a.frequencies_hz(k)), 1e-9) << "mode " << k;
    EXPECT_LT(b.residuals(k), 1e-8) << "mode " << k;
    // Same shape up to sign (mass-normalised, distinct frequencies).
    const VecX pa = a.modes.col(k), pb = b.modes.col(k);
    const double d = std::min((pa - pb).norm(), (pa + pb).norm()) / pa.norm();
    EXPECT_LT(d, 1e-7) << "mode " << k;
  }
}

TEST(Modal, SharedStiffnessFactorFallsBackToTheShiftForAMechanism) {
  Model m;
  const int a = m.add_node("a", Vec3::Zero());
  const int b = m.add_node("b", Vec3(1.5, 0, 0));
  m.add_beam("beam", a, b, square_section(), steel(), 40);
  System sys(m);
  EigenOptions eo;
  eo.modes = 8;
  eo.reuse_stiffness_factor = true;
  const ModalResult r = solve_modal(sys, eo);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(sys.shifted_factor().analyzed());  // K - sigma M, sigma = -1
  for (int k = 0; k < 6; ++k) EXPECT_LT(r.frequencies_hz(k), 1e-3);
  EXPECT_GT(r.frequencies_hz(6), 1.0);
}

// A very soft mode makes K ill-conditioned: its factor's solves lose about eight digits there
// (examples/optimize_h4.yaml at grid pose 45: f1 = 0.287 Hz against 128 Hz), so the modes keep
// the given shift's better conditioned K - sigma M.
TEST(Modal, SharedStiffnessFactorIsNotUsedWhenKIsIllConditioned) {
  const ModelFile file =
      read_model_file(std::string(PKMFE_SOURCE_DIR) + "/examples/optimize_h4.yaml");
  const Family& fam = *file.family->family;
  const Model m = fam.build(file.family->sweep.pose(45));
  System sys(m, file.analysis.system);
  EXPECT_GT(sys.stiffness_solve_error(), 1e-10);
  EXPECT_LT(sys.stiffness_solve_error(), 1e-6);  // usable, for statics
  EigenOptions eo;
  eo.modes = 4;
  eo.reuse_stiffness_factor = true;
  const ModalResult r = solve_modal(sys, eo);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(sys.shifted_factor().analyzed());
  EXPECT_LT(r.frequencies_hz(0), 1.0);
}

TEST(Modal, PrefactoredSolveRefusesAFactorThatHoldsNothing) {
  const Model m = cantilever(1.0, 40, square_section());
  System sys(m);
  CholmodFactor empty(CholmodFactor::Kind::llt);
  EigenOptions eo;
  eo.modes = 4;
  eo.shift = 0.0;
  const EigenResult r = solve_generalized_eigs_prefactored(sys.K(), sys.M(), eo, empty, 0.0);
  EXPECT_EQ(r.status, Status::invalid_input);
  EXPECT_NE(r.message.find("factorised"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace pkmfe
