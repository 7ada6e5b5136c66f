/// Every example model solved in both formulations: the seed formulation's statics equal the
/// exact ones to round-off, its frequencies are never below the exact ones.
#include <gtest/gtest.h>

#include <filesystem>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/solver/analysis.hpp>

namespace pkmfe {
namespace {

TEST(SeedExamples, StaticsEqualAndFrequenciesBoundTheExactOnes) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(PKMFE_SOURCE_DIR "/examples")) {
    if (entry.path().extension() != ".yaml") continue;
    ModelFile mf;
    try {
      mf = read_model_file(entry.path().string());
    } catch (const InputError&) {
      continue;  // e.g. a family file while families are not readable yet
    }
    const Model& m = mf.model;
    SystemOptions so;
    so.mass = mf.analysis.system.mass;
    so.beam = mf.analysis.system.beam;
    System exact(m, so);
    if (analyse_mobility(exact).mobility != 0) continue;
    so.formulation = Formulation::seed;
    System seed(m, so);
    SCOPED_TRACE(entry.path().filename().string());
    for (const auto& lc : m.load_cases()) {
      const StaticResult a = solve_static(exact, lc);
      const StaticResult b = solve_static(seed, lc);
      ASSERT_TRUE(a.ok() && b.ok()) << a.message << " / " << b.message;
      EXPECT_LT((a.x - b.x).norm(), 1e-9 * a.x.norm()) << lc.name;
    }
    EigenOptions eo;
    eo.modes = std::min(6, seed.reduced_dofs() - 1);
    const ModalResult fa = solve_modal(exact, eo);
    const ModalResult fb = solve_modal(seed, eo);
    ASSERT_TRUE(fa.ok() && fb.ok()) << fa.message << " / " << fb.message;
    for (int k = 0; k < eo.modes; ++k)
      EXPECT_GE(fb.frequencies_hz(k), fa.frequencies_hz(k) * (1.0 - 1e-9)) << "mode " << k;
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

}  // namespace
}  // namespace pkmfe
