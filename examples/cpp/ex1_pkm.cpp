//                        pkmfe Example 1: a planar platform on two legs
//
// Compile with: the `pkmfe_ex1_pkm` target of the build (links pkmfe::core)
//
// Sample run:   ./build/examples/cpp/pkmfe_ex1_pkm
//
// Description:  A rigid platform (20 kg, 0.6 m wide) stands on two vertical flexible steel legs
//               (0.5 m, 20 mm square). Each leg carries the platform through a revolute joint
//               about y at its top. Leg 2 is clamped to the ground; leg 1 stands on a revolute
//               joint about y driven by an elastic rotary actuator (a motor with a compliant
//               transmission, 20 kN m/rad), as in a planar PKM whose leg is actuated at its
//               base.
//
//               The example shows the basic use of the library's Model API: nodes, beams (legs
//               cut into elements), a rigid body with attached nodes, joints with an elastic
//               coordinate, supports and load cases; then the System (the constraints eliminated
//               exactly), its mobility, statics, the lowest natural frequencies and the
//               Cartesian stiffness of the platform. Every result carries a Status: the example
//               checks it, and its accessors throw ResultError when it is not ok.
//
//               Each result is checked against what the physics says:
//               - the support reactions balance the applied load (forces and moments);
//               - a vertical load at the platform's centre shortens both legs equally:
//                 uz = F L / (2 E A), exactly (the legs carry an axial force only);
//               - a lateral load moves the platform in pure translation, resisted by leg 2
//                 (clamped-pinned: 3 E I / L^3) and leg 1 (its clamp replaced by the actuator's
//                 spring k_a: 1 / (L^3 / (3 E I) + L^2 / k_a)) in parallel;
//               - the Cartesian stiffness has those two values on its diagonal;
//               - the first natural frequency (sway) lies just below the one of the platform on
//                 massless legs, sqrt(k_x / m) / (2 pi) (the legs' own mass lowers it).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <pkmfe/elements/material.hpp>
#include <pkmfe/elements/section.hpp>
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/solver/status.hpp>
#include <pkmfe/solver/system.hpp>

using namespace pkmfe;

namespace {

constexpr double kLeg = 0.5;         // leg length L, m
constexpr double kHalfSpan = 0.3;    // legs at x = -a and x = +a, m
constexpr double kMass = 20.0;       // platform mass, kg
constexpr double kActuator = 2.0e4;  // actuator stiffness k_a, N m/rad

/// Relative difference |a - b| / |b| within `tol`; prints the comparison.
bool check(const char* what, double value, double expected, double tol) {
  const double rel = std::abs(value - expected) / std::abs(expected);
  std::printf("  %-34s %13.6e  expected %13.6e  (rel. diff. %.1e)\n", what, value, expected, rel);
  return rel <= tol;
}

/// Prints a result that is not ok (its status and message) and returns false.
template <class Result>
bool report_failure(const char* what, const Result& r) {
  if (r.ok()) return true;
  std::cerr << what << " failed: " << to_string(r.status) << ": " << r.message << "\n";
  return false;
}

}  // namespace

int main() {
  try {
    // 1. Materials and sections: steel legs, 20 mm square (Iy = Iz: bending alike about both).
    const Material steel = Material::from_nu(210e9, 0.3, 7850);
    const Section leg = Section::rectangle(0.02, 0.02);
    const double EA = steel.E * leg.A, EI = steel.E * leg.Iy;

    // 2. The model. Nodes at the ground, the leg tops and the platform's joint points; the legs
    //    as beams cut into 8 elements each.
    Model model;
    model.name = "ex1-two-leg-platform";
    const double a = kHalfSpan, L = kLeg;
    const int ground1 = model.add_node("ground1", Vec3(-a, 0, 0));
    const int base1 = model.add_node("base1", Vec3(-a, 0, 0));
    const int top1 = model.add_node("top1", Vec3(-a, 0, L));
    const int base2 = model.add_node("base2", Vec3(a, 0, 0));
    const int top2 = model.add_node("top2", Vec3(a, 0, L));
    const int pin1 = model.add_node("pin1", Vec3(-a, 0, L));
    const int pin2 = model.add_node("pin2", Vec3(a, 0, L));
    model.add_beam("leg1", base1, top1, leg, steel, 8);
    model.add_beam("leg2", base2, top2, leg, steel, 8);

    // 3. The platform: a rigid body (centre of mass between the pins) carrying both pins.
    RigidBody body;
    body.name = "platform";
    body.mass = kMass;
    body.com = Vec3(0, 0, L);
    const double w = 2 * a, d = 0.2;  // platform width along x and depth along y, m
    body.inertia =
        Vec3(kMass * d * d / 12, kMass * w * w / 12, kMass * (w * w + d * d) / 12).asDiagonal();
    body.nodes = {pin1, pin2};
    const int platform = model.add_rigid_body(body);

    // 4. Joints: revolutes about y at the leg tops (passive), and at the base of leg 1 the
    //    actuated revolute, its coordinate elastic with the actuator's stiffness.
    const Vec3 y_axis(0, 1, 0);
    Joint hinge;
    hinge.type = JointType::revolute;
    hinge.axes = {y_axis};
    hinge.name = "hinge1";
    hinge.node_a = top1;
    hinge.node_b = pin1;
    model.add_joint(hinge);
    hinge.name = "hinge2";
    hinge.node_a = top2;
    hinge.node_b = pin2;
    model.add_joint(hinge);
    Joint actuator = hinge;
    actuator.name = "actuator1";
    actuator.node_a = base1;
    actuator.node_b = ground1;
    actuator.actuation = {Actuation::elastic};
    actuator.actuator_stiffness = {kActuator};
    model.add_joint(actuator);

    // 5. Supports (the ground node under the actuator and the base of leg 2, clamped) and two
    //    load cases on the platform: 1 kN down, 100 N sideways.
    model.add_support(ground1, {true, true, true, true, true, true});
    model.add_support(base2, {true, true, true, true, true, true});
    const double Fz = -1000.0, Fx = 100.0;
    const int vertical = model.add_load_case(
        {"vertical", {{DofOwner::body(platform), Vec3(0, 0, Fz), Vec3::Zero()}}, Vec3::Zero()});
    const int lateral = model.add_load_case(
        {"lateral", {{DofOwner::body(platform), Vec3(Fx, 0, 0), Vec3::Zero()}}, Vec3::Zero()});

    // 6. The System: DOF map, exact elimination of the joint and support constraints, K and M.
    //    The mobility must be 0 (no zero-stiffness mode: the actuator holds leg 1).
    System system(model);
    const MobilityResult mobility = analyse_mobility(system);
    std::printf("%s: %d independent dofs, mobility %d\n", model.name.c_str(), system.reduced_dofs(),
                mobility.mobility);
    bool good = mobility.mobility == 0;

    // 7. Statics, one solve per load case. Check the status, then the physics: the reactions
    //    balance the load (forces, and moments about the origin), and the platform's
    //    displacement matches the leg stiffnesses.
    const double k_z = 2 * EA / L;
    const double k_leg1 = 1.0 / (L * L * L / (3 * EI) + L * L / kActuator);
    const double k_x = 3 * EI / (L * L * L) + k_leg1;
    for (const int c : {vertical, lateral}) {
      const LoadCase& lc = model.load_cases()[c];
      const StaticResult st = solve_static(system, lc);
      if (!report_failure(lc.name.c_str(), st)) return 1;
      Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
      for (const PointLoad& p : lc.loads) {
        const Vec3 at = model.bodies()[p.target.index].com;
        force += p.F;
        moment += p.M + at.cross(p.F);
      }
      for (std::size_t s = 0; s < model.supports().size(); ++s) {
        const Vec6& r = st.support_reactions[s];
        const Vec3 at = model.nodes()[model.supports()[s].node].x;
        force += r.head<3>();
        moment += r.tail<3>() + at.cross(r.head<3>());
      }
      const Vec6 u = st.displacement(system, DofOwner::body(platform));
      std::printf(
          "load case '%s': platform u = [%.4e %.4e %.4e] m, |sum of forces| %.1e N, "
          "|sum of moments| %.1e N m\n",
          lc.name.c_str(), u(0), u(1), u(2), force.norm(), moment.norm());
      good = good && force.norm() <= 1e-6 * 1000 && moment.norm() <= 1e-6 * 1000;
      if (c == vertical)
        good = check("uz = F L / (2 E A)", u(2), Fz / k_z, 1e-6) && good;
      else
        good = check("ux = F / (k_leg2 + k_leg1)", u(0), Fx / k_x, 1e-6) && good;
    }

    // 8. The lowest natural frequencies (consistent mass of the legs, the platform's mass and
    //    inertia). The first is the sway of the platform along x.
    EigenOptions eigen;
    eigen.modes = 4;
    const ModalResult modal = solve_modal(system, eigen);
    if (!report_failure("modal", modal)) return 1;
    std::printf("natural frequencies (Hz):");
    for (int k = 0; k < modal.frequencies_hz.size(); ++k)
      std::printf(" %.3f", modal.frequencies_hz(k));
    std::printf("\n");
    const double pi = std::acos(-1.0);
    const double f_massless_legs = std::sqrt(k_x / kMass) / (2 * pi);
    good =
        check("f1 (platform on massless legs)", modal.frequencies_hz(0), f_massless_legs, 0.05) &&
        modal.frequencies_hz(0) <= f_massless_legs && good;

    // 9. The Cartesian stiffness of the platform (6 x 6, at its centre of mass, global axes):
    //    its x and z diagonal terms are the leg stiffnesses found by hand.
    const CartesianStiffnessResult cs = cartesian_stiffness(system, DofOwner::body(platform));
    if (!report_failure("cartesian stiffness", cs)) return 1;
    good = check("K_xx (N/m)", cs.K(0, 0), k_x, 1e-6) && good;
    good = check("K_zz (N/m)", cs.K(2, 2), k_z, 1e-6) && good;
    good = check("K_ry,ry (N m/rad) = k_z a^2", cs.K(4, 4), k_z * a * a, 1e-6) && good;

    std::printf("%s\n", good ? "all checks passed" : "CHECK FAILED");
    return good ? 0 : 1;
  } catch (const ResultError& e) {
    // An accessor of a result that is not ok (e.g. displacement() after a failed solve).
    std::cerr << "result error (" << to_string(e.status()) << "): " << e.what() << "\n";
    return 1;
  } catch (const InputError& e) {
    // The model was rejected while it was built (a bad section, joint, name, ...).
    std::cerr << "input error: " << e.what() << "\n";
    return 2;
  }
}
