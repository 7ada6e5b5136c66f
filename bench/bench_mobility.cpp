/// \file bench_mobility.cpp
/// Cost of the mobility analysis (solver/mobility.hpp) on long, finely cut members, where the
/// factorisation of K is nearly singular and the null-space analysis runs:
///   cantilever  a 1 m cantilever cut into N elements (members of at most 10,000 elements in
///               series, root clamped): a structure, mobility 0;
///   chain       the same with a revolute joint about z between its two middle members:
///               a mechanism, mobility 1 (the hinge).
/// Prints one Markdown table row per case: elements, unknowns, the time of System
/// construction, of mobility_of() and the mobility with its summary. Results and how to run it:
/// docs/performance.md ("Mobility of long members").
///
/// Options: --sizes=305000,... (elements, default 3000,100000,305000), --cases=cantilever,chain,
/// --smoke (3000 elements only: the bench-smoke test).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <pkmfe/solver/mobility.hpp>
#include <pkmfe/solver/system.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

using pkmfe::Model;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// A 1 m steel tube (d 20 mm, t 2 mm) along x cut into `elements` elements, as members of at
/// most 10,000 elements in series; with `hinge`, a revolute joint about z between the two middle
/// members (its nodes coincide).
Model long_member(long elements, bool hinge) {
  Model m;
  const pkmfe::Material steel = pkmfe::Material::from_nu(210e9, 0.3, 7850.0);
  const pkmfe::Section tube = pkmfe::Section::tube(0.020, 0.002);
  const long members = std::max<long>(hinge ? 2 : 1, (elements + 9999) / 10000);
  int prev = m.add_node("n0", pkmfe::Vec3::Zero());
  m.add_support(prev, {true, true, true, true, true, true});
  for (long k = 0; k < members; ++k) {
    const double x = static_cast<double>(k + 1) / static_cast<double>(members);
    const int next = m.add_node("n" + std::to_string(k + 1), pkmfe::Vec3(x, 0, 0));
    const long cut = elements / members + (k < elements % members ? 1 : 0);
    m.add_beam("m" + std::to_string(k), prev, next, tube, steel, static_cast<int>(cut));
    prev = next;
    if (hinge && k + 1 == members / 2) {
      const int other = m.add_node("h", pkmfe::Vec3(x, 0, 0));
      pkmfe::Joint j;
      j.name = "hinge";
      j.type = pkmfe::JointType::revolute;
      j.axes = {pkmfe::Vec3(0, 0, 1)};
      j.node_a = prev;
      j.node_b = other;
      m.add_joint(j);
      prev = other;
    }
  }
  return m;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string t; std::getline(ss, t, ',');) out.push_back(t);
  return out;
}

void run(const std::string& name, long elements) {
  const Model m = long_member(elements, name == "chain");
  auto t = Clock::now();
  pkmfe::System sys(m);
  const double t_build = seconds_since(t);
  t = Clock::now();
  const pkmfe::MobilityResult mob = pkmfe::mobility_of(sys);
  const double t_mob = seconds_since(t);
  std::string summary = mob.summary();
  std::replace(summary.begin(), summary.end(), '\n', ' ');
  std::printf("| %s | %ld | %d | %.2f | %.2f | %d | %s |\n", name.c_str(), elements,
              sys.reduced_dofs(), t_build, t_mob, mob.mobility, summary.c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> sizes = {"3000", "100000", "305000"};
  std::vector<std::string> cases = {"cantilever", "chain"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--smoke")
      sizes = {"3000"};
    else if (a.rfind("--sizes=", 0) == 0)
      sizes = split(a.substr(8));
    else if (a.rfind("--cases=", 0) == 0)
      cases = split(a.substr(8));
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  std::printf("| case | elements | unknowns | build s | mobility s | mobility | summary |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---|\n");
  for (const auto& c : cases)
    for (const auto& s : sizes) run(c, std::stol(s));
  return 0;
}
