// Builds a cantilever with the Model API of an installed pkmfe and prints its tip deflection
// next to the beam-theory value F L^3 / (3 E I); also reads a model file with the installed
// reader. The same include lines work in-tree and installed.
#include <cmath>
#include <cstdio>
#include <pkmfe/elements/material.hpp>
#include <pkmfe/elements/section.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/version.hpp>

int main() {
  using namespace pkmfe;
  const double L = 1.0, F = 10.0, b = 0.01;
  Model model;
  model.name = "consumer-cantilever";
  const int root = model.add_node("root", Vec3(0, 0, 0));
  const int tip = model.add_node("tip", Vec3(L, 0, 0));
  const Material steel = Material::from_nu(210e9, 0.3, 7850);
  const Section sq = Section::rectangle(b, b);
  model.add_beam("beam", root, tip, sq, steel, 10);
  model.add_support(root, {true, true, true, true, true, true});
  LoadCase lc;
  lc.name = "tip";
  lc.loads.push_back({DofOwner::node(tip), Vec3(0, 0, -F), Vec3::Zero()});
  model.add_load_case(lc);

  System system(model);
  const StaticResult r = solve_static(system, model.load_cases()[0]);
  if (!r.ok()) {
    std::printf("static solve failed: %s\n", r.message.c_str());
    return 1;
  }
  const double w = r.displacement(system, DofOwner::node(tip))(2);
  const double w_ref = -F * L * L * L / (3 * steel.E * sq.Iy);
  std::printf("pkmfe %s tip deflection %.6e m (beam theory %.6e m)\n", version_string, w, w_ref);

  const ModelFile file =
      read_model_string("pkmfe: 1\nnodes: {a: [0, 0, 0]}\nsupports: {a: fixed}\n", "inline.yaml");
  std::printf("reader: %zu node(s)\n", file.model.nodes().size());
  return std::abs(w - w_ref) <= 1e-6 * std::abs(w_ref) ? 0 : 1;
}
