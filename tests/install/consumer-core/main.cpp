// A consumer of pkmfe::core alone: a steel cantilever built through the Model API, its static
// tip deflection and first natural frequency checked against Euler-Bernoulli beam theory.
#include <cmath>
#include <cstdio>
#include <pkmfe/elements/material.hpp>
#include <pkmfe/elements/section.hpp>
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/version.hpp>

int main() {
  using namespace pkmfe;
  const double L = 1.0, F = 10.0, b = 0.01;
  const Material steel = Material::from_nu(210e9, 0.3, 7850);
  const Section sq = Section::rectangle(b, b);
  Model model;
  model.name = "consumer-core";
  const int root = model.add_node("root", Vec3(0, 0, 0));
  const int tip = model.add_node("tip", Vec3(L, 0, 0));
  model.add_beam("beam", root, tip, sq, steel, 20);
  model.add_support(root, {true, true, true, true, true, true});
  LoadCase lc;
  lc.name = "tip";
  lc.loads.push_back({DofOwner::node(tip), Vec3(0, 0, -F), Vec3::Zero()});
  model.add_load_case(lc);

  System system(model);
  const StaticResult st = solve_static(system, model.load_cases()[0]);
  EigenOptions eo;
  eo.modes = 2;
  const ModalResult md = solve_modal(system, eo);
  if (!st.ok() || !md.ok()) {
    std::printf("solve failed: %s %s\n", st.message.c_str(), md.message.c_str());
    return 1;
  }
  const double EI = steel.E * sq.Iy;
  const double w = st.displacement(system, DofOwner::node(tip))(2);
  const double w_ref = -F * L * L * L / (3 * EI);
  const double beta = 1.8751040687119611;  // first root of cos(x) cosh(x) = -1
  const double pi = std::acos(-1.0);
  const double f_ref = beta * beta / (2 * pi) * std::sqrt(EI / (steel.rho * sq.A * L * L * L * L));
  const double f1 = md.frequencies_hz(0);
  std::printf("pkmfe %s core: tip deflection %.6e m (beam theory %.6e m), f1 %.4f Hz (%.4f Hz)\n",
              version_string, w, w_ref, f1, f_ref);
  const bool good =
      std::abs(w - w_ref) <= 1e-6 * std::abs(w_ref) && std::abs(f1 - f_ref) <= 1e-3 * f_ref;
  return good ? 0 : 1;
}
