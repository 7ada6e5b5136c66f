/// \file calculix.cpp
/// CalculiX deck generator, runner and .dat parser (see calculix.hpp).
#include "calculix.hpp"

#include <stdlib.h>  // mkdtemp
#include <unistd.h>  // access

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <pkmfe/elements/beam.hpp>
#include <pkmfe/elements/error.hpp>
#include <sstream>

namespace pkmfe::validation {

namespace fs = std::filesystem;

std::optional<std::string> find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate.string();
  }
  return std::nullopt;
}

std::string calculix_frequency_deck(const Model& model,
                                    const std::map<std::string, RectangleDims>& sections,
                                    int modes) {
  if (!model.joints().empty() || !model.bodies().empty() || !model.springs().empty() ||
      !model.point_masses().empty())
    throw InputError("calculix deck: only frames of beams and supports are translated");
  if (modes < 1) throw InputError("calculix deck: modes must be positive");
  std::ostringstream os;
  os << std::setprecision(15);
  os << "*HEADING\npkmfe validation: " << model.name << " (generated)\n";
  os << "*NODE, NSET=NALL\n";
  for (std::size_t i = 0; i < model.nodes().size(); ++i) {
    const Vec3& x = model.nodes()[i].x;
    os << i + 1 << ", " << x.x() << ", " << x.y() << ", " << x.z() << "\n";
  }

  // One element set, material and section per member, in order of first appearance.
  std::vector<std::string> members;
  std::map<std::string, int> member_index;
  for (const BeamElement& e : model.beams())
    if (member_index.emplace(e.member, static_cast<int>(members.size())).second)
      members.push_back(e.member);
  for (std::size_t k = 0; k < members.size(); ++k) {
    os << "*ELEMENT, TYPE=B31, ELSET=M" << k + 1 << "\n";
    for (std::size_t i = 0; i < model.beams().size(); ++i) {
      const BeamElement& e = model.beams()[i];
      if (e.member == members[k])
        os << i + 1 << ", " << e.node_a + 1 << ", " << e.node_b + 1 << "\n";
    }
  }
  for (std::size_t k = 0; k < members.size(); ++k) {
    const auto dims = sections.find(members[k]);
    if (dims == sections.end())
      throw InputError("calculix deck: no rectangle given for member '" + members[k] + "'");
    // The first element of the member gives its material and orientation (a member is straight
    // and uniform).
    const BeamElement* first = nullptr;
    for (const BeamElement& e : model.beams())
      if (e.member == members[k]) {
        first = &e;
        break;
      }
    const Material& mat = first->material;
    const double nu = mat.E / (2.0 * mat.G) - 1.0;
    os << "*MATERIAL, NAME=MAT" << k + 1 << "\n*ELASTIC\n"
       << mat.E << ", " << nu << "\n*DENSITY\n"
       << mat.rho << "\n";
    const Mat3 R = beam_frame(model.nodes()[first->node_a].x, model.nodes()[first->node_b].x,
                              first->orientation);
    const Vec3 y = R.row(1).transpose();  // ccx's section 1-direction
    os << "*BEAM SECTION, ELSET=M" << k + 1 << ", MATERIAL=MAT" << k + 1 << ", SECTION=RECT\n"
       << dims->second.b << ", " << dims->second.h << "\n"
       << y.x() << ", " << y.y() << ", " << y.z() << "\n";
  }
  os << "*BOUNDARY\n";
  for (const Support& s : model.supports())
    for (int d = 0; d < 6; ++d)
      if (s.fixed[d]) os << s.node + 1 << ", " << d + 1 << ", " << d + 1 << "\n";
  os << "*STEP\n*FREQUENCY\n" << modes << "\n*END STEP\n";
  return os.str();
}

namespace {

/// A unit vector normal to n.
Vec3 any_normal(const Vec3& n) {
  const Vec3 t = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return n.cross(t).normalized();
}

/// Builder of a ccx deck with extra nodes and elements beyond the model's.
struct PkmDeck {
  const Model& model;
  std::vector<Vec3> extra_nodes;               ///< numbered model.nodes().size() + 1 + k
  std::vector<std::array<int, 2>> connectors;  ///< B31 connector elements (ccx node numbers)
  std::vector<std::array<int, 2>> springs;     ///< SPRINGA elements
  std::vector<double> spring_k;
  /// Point masses per body (one MASS element set and *MASS card per body): nodes, and the mass
  /// of each.
  std::vector<std::vector<int>> mass_nodes;
  std::vector<double> mass_values;
  std::vector<std::vector<int>> body_sets;  ///< ccx node numbers per body
  std::vector<int> fixed_translations;      ///< ccx nodes with dofs 1-3 held

  explicit PkmDeck(const Model& m)
      : model(m),
        mass_nodes(m.bodies().size()),
        mass_values(m.bodies().size(), 0.0),
        body_sets(m.bodies().size()) {}
  int node_id(int model_node) const { return model_node + 1; }
  int add_node(const Vec3& x) {
    extra_nodes.push_back(x);
    return static_cast<int>(model.nodes().size() + extra_nodes.size());
  }
  Vec3 position(int id) const {
    const int n = static_cast<int>(model.nodes().size());
    return id <= n ? model.nodes()[id - 1].x : extra_nodes[id - n - 1];
  }
  /// A connector arm from ccx node p to a new node at p + d; returns the new node.
  int arm(int p, const Vec3& d) {
    const int q = add_node(position(p) + d);
    connectors.push_back({p, q});
    return q;
  }
};

/// A body's mass and inertia as six point masses m/6 at com +- d_k v_k (v_k its principal axes):
/// with 2 (m/6) d_k^2 = S_k = (I_i + I_j - I_k) / 2, the second moment along v_k, they have the
/// body's mass, centre of mass and inertia tensor.
void add_body_mass(PkmDeck& deck, int body, const RigidBody& b) {
  if (!(b.mass > 0.0)) return;
  Eigen::SelfAdjointEigenSolver<Mat3> es(0.5 * (b.inertia + b.inertia.transpose()));
  const Vec3 I = es.eigenvalues();
  deck.mass_values[body] = b.mass / 6.0;
  const double tr = I.sum();
  for (int k = 0; k < 3; ++k) {
    const double S = std::max(0.0, 0.5 * tr - I(k));  // second moment along v_k
    const double d = std::sqrt(3.0 * S / b.mass);
    for (double sgn : {1.0, -1.0}) {
      const int q = deck.add_node(b.com + sgn * d * es.eigenvectors().col(k));
      deck.mass_nodes[body].push_back(q);
      deck.body_sets[body].push_back(q);
    }
  }
  // An inertia that violates the triangle inequality cannot be built from point masses.
  for (int k = 0; k < 3; ++k)
    if (0.5 * tr - I(k) < -1e-9 * std::max(tr, 1e-300))
      throw InputError("calculix deck: body '" + b.name +
                       "' has an inertia that no set of point masses has");
}

bool has_beams(const Model& m, int node) {
  for (const BeamElement& e : m.beams())
    if (e.node_a == node || e.node_b == node) return true;
  return false;
}

}  // namespace

std::string calculix_pkm_frequency_deck(const Model& model, const CalculixPkmOptions& o) {
  if (o.modes < 1) throw InputError("calculix deck: modes must be positive");
  if (!(o.connector_length > 0.0) || !(o.connector_stiffness_factor > 0.0))
    throw InputError("calculix deck: connector length and stiffness factor must be positive");
  if (!model.springs().empty() || !model.point_masses().empty())
    throw InputError("calculix deck: springs and point masses are not translated");
  const double c = o.connector_length;
  PkmDeck deck(model);
  std::vector<char> beam_node(model.nodes().size(), 0);
  for (std::size_t i = 0; i < model.nodes().size(); ++i)
    beam_node[i] = has_beams(model, static_cast<int>(i)) ? 1 : 0;

  // Body sets: attached nodes (a beam node attached to a body is welded to it).
  for (std::size_t b = 0; b < model.bodies().size(); ++b) {
    const RigidBody& rb = model.bodies()[b];
    for (int n : rb.nodes) {
      const int id = deck.node_id(n);
      if (beam_node[n]) {
        for (int k = 0; k < 3; ++k) deck.body_sets[b].push_back(deck.arm(id, c * Vec3::Unit(k)));
      } else {
        deck.body_sets[b].push_back(id);
      }
    }
    if (!rb.fixed) add_body_mass(deck, static_cast<int>(b), rb);
  }

  for (const Joint& j : model.joints()) {
    const std::string where = "calculix deck: joint '" + j.name + "': ";
    const int ba = model.body_of_node(j.node_a), bb = model.body_of_node(j.node_b);
    int beam_end = -1, body = -1;
    if (ba < 0 && bb >= 0 && beam_node[j.node_a]) {
      beam_end = j.node_a;
      body = bb;
    } else if (bb < 0 && ba >= 0 && beam_node[j.node_b]) {
      beam_end = j.node_b;
      body = ba;
    } else {
      throw InputError(where + "only joints between a beam end and a rigid body are translated");
    }
    if (j.stiffness.size() != 0 || j.flexure_real || j.mass_a.m != 0.0 || j.mass_b.m != 0.0 ||
        !j.mass_a.J.isZero() || !j.mass_b.J.isZero())
      throw InputError(where + "joint stiffness matrices and joint masses are not translated");
    const int P = deck.node_id(beam_end);
    std::vector<int>& set = deck.body_sets[body];
    switch (j.type) {
      case JointType::fixed:
        for (int k = 0; k < 3; ++k) set.push_back(deck.arm(P, c * Vec3::Unit(k)));
        break;
      case JointType::spherical:
        if (!j.actuation.empty() &&
            std::any_of(j.actuation.begin(), j.actuation.end(),
                        [](Actuation a) { return a != Actuation::passive; }))
          throw InputError(where + "actuated spherical joints are not translated");
        set.push_back(P);
        break;
      case JointType::revolute: {
        const Vec3 n = j.axes.at(0).normalized();
        set.push_back(deck.arm(P, c * n));
        set.push_back(deck.arm(P, -c * n));
        const Actuation act = j.actuation.empty() ? Actuation::passive : j.actuation[0];
        const Vec3 t = any_normal(n);
        if (act == Actuation::locked) {
          set.push_back(deck.arm(P, c * t));
        } else if (act == Actuation::elastic) {
          const double k = j.actuator_stiffness.empty() ? 0.0 : j.actuator_stiffness[0];
          if (!(k > 0.0)) throw InputError(where + "elastic actuation needs a stiffness > 0");
          const int p3 = deck.arm(P, c * t);
          const int g = deck.add_node(deck.position(p3) + c * n.cross(t));
          set.push_back(g);
          deck.springs.push_back({p3, g});
          deck.spring_k.push_back(k / (c * c));
        }
        break;
      }
      default:
        throw InputError(where + "only fixed, spherical and revolute joints are translated");
    }
  }

  std::ostringstream os;
  // ccx reads at most 20 characters per field: 12 significant digits keep every number
  // (sign, point, exponent) within that ("8.333333333333333e-02" would be read as 8.33).
  os << std::setprecision(12);
  os << "*HEADING\npkmfe validation: " << model.name << " (generated, joints as connectors)\n";
  os << "*NODE, NSET=NALL\n";
  const int nn = static_cast<int>(model.nodes().size());
  for (int i = 1; i <= nn + static_cast<int>(deck.extra_nodes.size()); ++i) {
    const Vec3 x = deck.position(i);
    os << i << ", " << x.x() << ", " << x.y() << ", " << x.z() << "\n";
  }
  // Reference and rotation nodes of the free bodies.
  const int first_ref = nn + static_cast<int>(deck.extra_nodes.size()) + 1;
  for (std::size_t b = 0; b < model.bodies().size(); ++b) {
    const Vec3& x = model.bodies()[b].com;
    for (int r = 0; r < 2; ++r)
      os << first_ref + 2 * static_cast<int>(b) + r << ", " << x.x() << ", " << x.y() << ", "
         << x.z() << "\n";
  }

  // Members: one element set, material and equivalent rectangle each.
  std::vector<std::string> members;
  std::map<std::string, int> member_index;
  for (const BeamElement& e : model.beams())
    if (member_index.emplace(e.member, static_cast<int>(members.size())).second)
      members.push_back(e.member);
  double max_E = 0.0, max_rho = 0.0;
  for (const BeamElement& e : model.beams()) {
    max_E = std::max(max_E, e.material.E);
    max_rho = std::max(max_rho, e.material.rho);
  }
  for (std::size_t k = 0; k < members.size(); ++k) {
    os << "*ELEMENT, TYPE=B31, ELSET=M" << k + 1 << "\n";
    for (std::size_t i = 0; i < model.beams().size(); ++i) {
      const BeamElement& e = model.beams()[i];
      if (e.member == members[k])
        os << i + 1 << ", " << e.node_a + 1 << ", " << e.node_b + 1 << "\n";
    }
  }
  int eid = static_cast<int>(model.beams().size());
  if (!deck.connectors.empty()) {
    os << "*ELEMENT, TYPE=B31, ELSET=CONN\n";
    for (const auto& a : deck.connectors) os << ++eid << ", " << a[0] << ", " << a[1] << "\n";
  }
  for (std::size_t s = 0; s < deck.springs.size(); ++s) {
    os << "*ELEMENT, TYPE=SPRINGA, ELSET=SPR" << s + 1 << "\n"
       << ++eid << ", " << deck.springs[s][0] << ", " << deck.springs[s][1] << "\n";
  }
  for (std::size_t b = 0; b < deck.mass_nodes.size(); ++b) {
    if (deck.mass_nodes[b].empty()) continue;
    os << "*ELEMENT, TYPE=MASS, ELSET=PM" << b + 1 << "\n";
    for (int q : deck.mass_nodes[b]) os << ++eid << ", " << q << "\n";
  }

  for (std::size_t k = 0; k < members.size(); ++k) {
    const BeamElement* first = nullptr;
    for (const BeamElement& e : model.beams())
      if (e.member == members[k]) {
        first = &e;
        break;
      }
    const Section& sec = first->section;
    if (std::abs(sec.J - (sec.Iy + sec.Iz)) > 1e-6 * (sec.Iy + sec.Iz))
      throw InputError("calculix deck: member '" + members[k] +
                       "': torsion constant J differs from Iy + Iz (ccx's RECT torsion)");
    const double b = std::sqrt(12.0 * sec.Iz / sec.A), h = std::sqrt(12.0 * sec.Iy / sec.A);
    const double scale = sec.A / (b * h);
    const Material& mat = first->material;
    const double nu = mat.E / (2.0 * mat.G) - 1.0;
    os << "*MATERIAL, NAME=MAT" << k + 1 << "\n*ELASTIC\n"
       << mat.E * scale << ", " << nu << "\n*DENSITY\n"
       << mat.rho * scale << "\n";
    const Mat3 R = beam_frame(model.nodes()[first->node_a].x, model.nodes()[first->node_b].x,
                              first->orientation);
    const Vec3 y = R.row(1).transpose();
    os << "*BEAM SECTION, ELSET=M" << k + 1 << ", MATERIAL=MAT" << k + 1 << ", SECTION=RECT\n"
       << b << ", " << h << "\n"
       << y.x() << ", " << y.y() << ", " << y.z() << "\n";
  }
  if (!deck.connectors.empty()) {
    // One section for all connectors; the orientation vector of a B31 must not be parallel to
    // the element, so connectors are written in three sets by their direction.
    os << "*MATERIAL, NAME=CONNMAT\n*ELASTIC\n"
       << o.connector_stiffness_factor * max_E << ", 0.3\n*DENSITY\n"
       << 1e-9 * max_rho << "\n";
    std::vector<int> by_dir[3];
    for (std::size_t i = 0; i < deck.connectors.size(); ++i) {
      const Vec3 d = deck.position(deck.connectors[i][1]) - deck.position(deck.connectors[i][0]);
      int k = 0;
      d.cwiseAbs().minCoeff(&k);  // the global axis most normal to the connector
      by_dir[k].push_back(static_cast<int>(model.beams().size() + i + 1));
    }
    for (int k = 0; k < 3; ++k) {
      if (by_dir[k].empty()) continue;
      os << "*ELSET, ELSET=CONN" << k + 1 << "\n";
      for (int e : by_dir[k]) os << e << "\n";
      const Vec3 v = Vec3::Unit(k);
      os << "*BEAM SECTION, ELSET=CONN" << k + 1 << ", MATERIAL=CONNMAT, SECTION=RECT\n"
         << c << ", " << c << "\n"
         << v.x() << ", " << v.y() << ", " << v.z() << "\n";
    }
  }
  // A decimal point is required here (ccx takes "2000000" for a degree of freedom).
  os << std::scientific << std::setprecision(10);
  for (std::size_t s = 0; s < deck.springs.size(); ++s)
    os << "*SPRING, ELSET=SPR" << s + 1 << "\n\n" << deck.spring_k[s] << "\n";
  for (std::size_t b = 0; b < deck.mass_nodes.size(); ++b)
    if (!deck.mass_nodes[b].empty())
      os << "*MASS, ELSET=PM" << b + 1 << "\n" << deck.mass_values[b] << "\n";
  os << std::defaultfloat << std::setprecision(12);

  for (std::size_t b = 0; b < model.bodies().size(); ++b) {
    std::vector<int>& set = deck.body_sets[b];
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
    if (set.empty()) continue;
    if (model.bodies()[b].fixed) {
      deck.fixed_translations.insert(deck.fixed_translations.end(), set.begin(), set.end());
      continue;
    }
    os << "*NSET, NSET=B" << b + 1 << "\n";
    for (int id : set) os << id << "\n";
    os << "*RIGID BODY, NSET=B" << b + 1 << ", REF NODE=" << first_ref + 2 * static_cast<int>(b)
       << ", ROT NODE=" << first_ref + 2 * static_cast<int>(b) + 1 << "\n";
  }
  os << "*BOUNDARY\n";
  for (int id : deck.fixed_translations) os << id << ", 1, 3\n";
  for (const Support& s : model.supports()) {
    const bool rot = s.fixed[3] || s.fixed[4] || s.fixed[5];
    if (rot && !beam_node[s.node])
      throw InputError("calculix deck: rotational support on node '" + model.nodes()[s.node].name +
                       "', which is on no beam");
    for (int d = 0; d < 6; ++d)
      if (s.fixed[d]) os << s.node + 1 << ", " << d + 1 << ", " << d + 1 << "\n";
  }
  os << "*STEP\n*FREQUENCY\n" << o.modes << "\n*END STEP\n";
  return os.str();
}

std::vector<double> parse_calculix_frequencies(const std::string& dat) {
  std::vector<double> hz;
  const std::string marker = "E I G E N V A L U E   O U T P U T";
  const std::size_t start = dat.find(marker);
  if (start == std::string::npos) return hz;
  std::istringstream in(dat.substr(start + marker.size()));
  std::string line;
  bool in_table = false;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    int mode = 0;
    double eigenvalue = 0.0, rad = 0.0, cycles = 0.0, imaginary = 0.0;
    if (ls >> mode >> eigenvalue >> rad >> cycles >> imaginary) {
      if (mode != static_cast<int>(hz.size()) + 1) break;
      hz.push_back(cycles);
      in_table = true;
    } else if (in_table) {
      break;  // the first non-numeric line after the table ends it
    }
  }
  return hz;
}

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string tail(const std::string& s, std::size_t n) {
  return s.size() <= n ? s : "..." + s.substr(s.size() - n);
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

CalculixRun run_calculix(const std::string& ccx, const std::string& deck) {
  CalculixRun run;
  std::string templ = (fs::temp_directory_path() / "pkmfe_ccx_XXXXXX").string();
  if (!::mkdtemp(templ.data())) {
    run.message = "cannot create a temporary directory";
    return run;
  }
  const fs::path dir(templ);
  {
    std::ofstream out(dir / "frame.inp");
    out << deck;
  }
  const std::string cd = "cd " + shell_quote(dir.string()) + " && ";
  const std::string env = "OMP_NUM_THREADS=1 CCX_NPROC_EQUATION_SOLVER=1 ";
  // ccx -v prints "This is Version 2.20".
  const int version_status =
      std::system((cd + shell_quote(ccx) + " -v > version.txt 2>&1").c_str());
  (void)version_status;  // the version is informative only
  {
    const std::string v = read_text(dir / "version.txt");
    const std::size_t p = v.find("Version");
    if (p != std::string::npos) {
      std::istringstream vs(v.substr(p + 7));
      vs >> run.version;
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  const int status =
      std::system((cd + env + shell_quote(ccx) + " -i frame > ccx.log 2>&1").c_str());
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string log = read_text(dir / "ccx.log");
  run.frequencies_hz = parse_calculix_frequencies(read_text(dir / "frame.dat"));
  if (status != 0 || run.frequencies_hz.empty() || log.find("*ERROR") != std::string::npos) {
    run.message = "ccx failed (status " + std::to_string(status) + "): " + tail(log, 1500);
  } else {
    run.ok = true;
  }
  if (std::getenv("PKMFE_CCX_KEEP") != nullptr) {  // for debugging: keep the deck and output
    run.message += (run.message.empty() ? "" : "; ") + std::string("kept ") + dir.string();
    return run;
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return run;
}

}  // namespace pkmfe::validation
