/// The options structs' validate() (a bad field is an InputError naming it) and the model-file
/// spellings of the enums (to_string / parse_* round trips).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <pkmfe/elements/beam.hpp>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/elements/joint.hpp>
#include <pkmfe/io/output/sweep_output.hpp>
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/eigen_solver.hpp>
#include <pkmfe/solver/mobility.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/solver/transient.hpp>
#include <pkmfe/studies/trajectory_response.hpp>
#include <string>

namespace pkmfe {
namespace {

/// The message of the InputError `f` throws ("" if it throws none).
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// `f` throws an InputError whose message starts with "KEY: " and ends with "(got VALUE)".
void expect_rejects(const std::function<void()>& f, const std::string& key,
                    const std::string& value) {
  const std::string m = error_of(f);
  EXPECT_EQ(m.rfind(key + ": ", 0), 0u) << m;
  const std::string got = "(got " + value + ")";
  EXPECT_TRUE(m.size() >= got.size() && m.compare(m.size() - got.size(), got.size(), got) == 0)
      << m;
}

template <class E, class Parse>
void expect_round_trip(std::initializer_list<E> values, Parse parse) {
  for (const E v : values) {
    const std::optional<E> back = parse(to_string(v));
    ASSERT_TRUE(back.has_value()) << to_string(v);
    EXPECT_EQ(*back, v) << to_string(v);
  }
  EXPECT_FALSE(parse("no such name").has_value());
  EXPECT_FALSE(parse("").has_value());
}

TEST(Options, EnumSpellingsRoundTrip) {
  expect_round_trip({Formulation::exact, Formulation::seed}, parse_formulation);
  expect_round_trip({MassModel::consistent, MassModel::lumped, MassModel::lumped_translational},
                    parse_mass_model);
  expect_round_trip({BeamTheory::euler_bernoulli, BeamTheory::timoshenko}, parse_beam_theory);
  expect_round_trip({TransientMethod::ida, TransientMethod::cvode, TransientMethod::modal},
                    parse_transient_method);
  expect_round_trip({Damping::Kind::none, Damping::Kind::rayleigh, Damping::Kind::modal},
                    parse_damping_kind);
  expect_round_trip(
      {JointType::fixed, JointType::revolute, JointType::prismatic, JointType::cylindrical,
       JointType::universal, JointType::spherical, JointType::planar, JointType::flexure},
      parse_joint_type);
  expect_round_trip({Actuation::passive, Actuation::locked, Actuation::elastic}, parse_actuation);
  expect_round_trip({SweepImages::svg, SweepImages::png, SweepImages::both}, parse_sweep_images);
}

TEST(Options, EnumSpellingsAreTheModelFiles) {
  EXPECT_STREQ(to_string(Formulation::seed), "seed");
  EXPECT_STREQ(to_string(MassModel::lumped_translational), "lumped_translational");
  EXPECT_STREQ(to_string(BeamTheory::euler_bernoulli), "euler-bernoulli");
  EXPECT_STREQ(to_string(TransientMethod::cvode), "cvode");
  EXPECT_STREQ(to_string(Damping::Kind::rayleigh), "rayleigh");
  EXPECT_STREQ(to_string(JointType::universal), "universal");
  EXPECT_STREQ(to_string(Actuation::elastic), "elastic");
  EXPECT_STREQ(to_string(SweepImages::both), "both");
}

TEST(Options, SystemOptionsValidate) {
  EXPECT_NO_THROW(SystemOptions{}.validate());
  SystemOptions o;
  o.rank_tolerance = 0.0;
  expect_rejects([&] { o.validate(); }, "rank_tolerance", "0");
  o = SystemOptions{};
  o.pivot_threshold = 1.5;
  expect_rejects([&] { o.validate(); }, "pivot_threshold", "1.5");
}

TEST(Options, EigenOptionsValidate) {
  EXPECT_NO_THROW(EigenOptions{}.validate());
  EigenOptions o;
  o.modes = 0;
  expect_rejects([&] { o.validate(); }, "modes", "0");
  o = EigenOptions{};
  o.ncv = 5;
  expect_rejects([&] { o.validate(); }, "ncv", "5");
  o = EigenOptions{};
  o.shift = std::numeric_limits<double>::infinity();
  expect_rejects([&] { o.validate(); }, "shift", "inf");
  o = EigenOptions{};
  o.tolerance = -1.0;
  expect_rejects([&] { o.validate(); }, "tolerance", "-1");
  o = EigenOptions{};
  o.max_iterations = 0;
  expect_rejects([&] { o.validate(); }, "max_iterations", "0");
  o = EigenOptions{};
  o.force_dense = o.force_sparse = true;
  EXPECT_EQ(error_of([&] { o.validate(); }).rfind("force_dense: ", 0), 0u);
}

TEST(Options, EigenSolverReportsInvalidOptionsAsStatus) {
  SparseMat K(2, 2), M(2, 2);
  K.setIdentity();
  M.setIdentity();
  EigenOptions o;
  o.modes = 1;
  o.shift = std::nan("");
  const EigenResult r = solve_generalized_eigs(K, M, o);
  EXPECT_EQ(r.status, Status::invalid_input);
  EXPECT_EQ(r.message, error_of([&] { o.validate(); }));
}

TransientOptions valid_transient() {
  TransientOptions o;
  o.t_end = 1.0;
  o.dt_out = 0.01;
  return o;
}

TEST(Options, TransientOptionsValidate) {
  EXPECT_NO_THROW(valid_transient().validate());
  TransientOptions o = valid_transient();
  o.t_end = 0.0;
  expect_rejects([&] { o.validate(); }, "t_end", "0");
  o = valid_transient();
  o.dt_out = 2.0;
  expect_rejects([&] { o.validate(); }, "dt_out", "2");
  o = valid_transient();
  o.rtol = 0.0;
  expect_rejects([&] { o.validate(); }, "rtol", "0");
  o = valid_transient();
  o.atol = -1e-9;
  expect_rejects([&] { o.validate(); }, "atol", "-1e-09");
  o = valid_transient();
  o.max_step = -1.0;
  expect_rejects([&] { o.validate(); }, "max_step", "-1");
  o = valid_transient();
  o.max_steps = 0;
  expect_rejects([&] { o.validate(); }, "max_steps", "0");
  o = valid_transient();
  o.snapshot_every = -2;
  expect_rejects([&] { o.validate(); }, "snapshot_every", "-2");
  o = valid_transient();
  o.refactor_ratio = -0.1;
  expect_rejects([&] { o.validate(); }, "refactor_ratio", "-0.1");
  o = valid_transient();
  o.damping.kind = Damping::Kind::rayleigh;
  o.damping.alpha = -1.0;
  expect_rejects([&] { o.validate(); }, "damping.rayleigh", "[-1, 0]");
  o = valid_transient();
  o.damping.kind = Damping::Kind::modal;
  o.damping.ratio = -0.5;
  expect_rejects([&] { o.validate(); }, "damping.modal", "-0.5");
  o = valid_transient();
  o.method = TransientMethod::modal;
  o.modes = 0;
  expect_rejects([&] { o.validate(); }, "modes", "0");
}

// The checks the model reader leaves to TransientOptions::validate (one place): the message
// texts are those of analysis.transient's errors.
TEST(Options, TransientOptionsValidateTheReadersRanges) {
  TransientOptions o = valid_transient();
  o.rtol = 1.0;
  expect_rejects([&] { o.validate(); }, "rtol", "1");
  EXPECT_NE(error_of([&] { o.validate(); }).find("must be below 1"), std::string::npos);
  o = valid_transient();
  o.damping.kind = Damping::Kind::modal;
  o.damping.ratio = 10.0;
  expect_rejects([&] { o.validate(); }, "damping.modal", "10");
  EXPECT_NE(error_of([&] { o.validate(); }).find("[0, 10)"), std::string::npos);
  o.damping.ratio = 9.99;
  EXPECT_NO_THROW(o.validate());
  o.modes = 0;  // modal damping needs modes
  expect_rejects([&] { o.validate(); }, "modes", "0");
  EXPECT_NE(error_of([&] { o.validate(); }).find("at least 1"), std::string::npos);
  o = valid_transient();
  o.modes = 0;  // ida without modal damping uses no modes
  EXPECT_NO_THROW(o.validate());
  o = valid_transient();
  o.t_end = std::numeric_limits<double>::infinity();
  expect_rejects([&] { o.validate(); }, "t_end", "inf");
  o = valid_transient();
  o.dt_out = 1e-8;  // 1e8 output times
  expect_rejects([&] { o.validate(); }, "dt_out", "1e-08");
  o = valid_transient();
  o.damping.kind = Damping::Kind::rayleigh;
  o.damping.beta = -1e-5;
  expect_rejects([&] { o.validate(); }, "damping.rayleigh", "[0, -1e-05]");
}

TEST(Options, EigenOptionsModesMessageIsTheModelFiles) {
  EigenOptions o;
  o.modes = 0;
  EXPECT_EQ(error_of([&] { o.validate(); }), "modes: must be at least 1 (got 0)");
}

TEST(Options, TrajectoryResponseOptionsKeepTheirIntegratorDefaults) {
  // Along a trajectory the integrator defaults differ from TransientOptions' own.
  const TransientOptions d = TrajectoryResponseOptions{}.integrator;
  EXPECT_EQ(d.dt_out, 1e-3);
  EXPECT_EQ(d.rtol, 1e-6);
  EXPECT_EQ(d.atol, 1e-10);
  EXPECT_EQ(d.modes, 10);
  EXPECT_NE(d.rtol, TransientOptions{}.rtol);
  EXPECT_EQ(d.method, TransientMethod::ida);
  EXPECT_EQ(d.refactor_ratio, TransientOptions{}.refactor_ratio);
  EXPECT_EQ(d.snapshot_every, 0);
}

TEST(Options, TrajectoryResponseOptionsValidate) {
  EXPECT_NO_THROW(TrajectoryResponseOptions{}.validate());
  TrajectoryResponseOptions o;
  o.integrator.method = TransientMethod::modal;
  expect_rejects([&] { o.validate(); }, "method", "modal");
  o = TrajectoryResponseOptions{};
  o.integrator.dt_out = 0.0;
  expect_rejects([&] { o.validate(); }, "dt_out", "0");
  o = TrajectoryResponseOptions{};
  o.settle_window = -1.0;
  expect_rejects([&] { o.validate(); }, "settle_window", "-1");
  o = TrajectoryResponseOptions{};
  o.update_interval = -1.0;
  expect_rejects([&] { o.validate(); }, "update_interval", "-1");
  o = TrajectoryResponseOptions{};
  o.fd_step = 0.0;
  expect_rejects([&] { o.validate(); }, "fd_step", "0");
  o = TrajectoryResponseOptions{};
  o.settle_tolerance = 0.0;
  expect_rejects([&] { o.validate(); }, "settle_tolerance", "0");
  o = TrajectoryResponseOptions{};
  o.gravity.z() = std::numeric_limits<double>::infinity();
  expect_rejects([&] { o.validate(); }, "gravity", "[0, 0, inf]");
  o = TrajectoryResponseOptions{};
  o.integrator.snapshot_every = -1;
  expect_rejects([&] { o.validate(); }, "snapshot_every", "-1");
}

TEST(Options, MobilityOptionsValidate) {
  EXPECT_NO_THROW(MobilityOptions{}.validate());
  MobilityOptions o;
  o.zero_tolerance = 0.0;
  expect_rejects([&] { o.validate(); }, "zero_tolerance", "0");
  o = MobilityOptions{};
  o.max_modes = -1;
  expect_rejects([&] { o.validate(); }, "max_modes", "-1");
}

}  // namespace
}  // namespace pkmfe
