#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <exception>
#include <pkmfe/elements/joint.hpp>
#include <pkmfe/kinematics/detail/link_graph.hpp>
#include <pkmfe/kinematics/detail/loop_equations.hpp>
#include <pkmfe/kinematics/mobility_count.hpp>
#include <sstream>

namespace pkmfe {

namespace {

using detail::LinkGraph;
using detail::LoopRow;

/// Is the linkage planar (see MobilityCount::planar)?
bool planar_linkage(const Model& m, double size) {
  Vec3 n = Vec3::Zero();
  for (const Joint& j : m.joints())
    if (j.type == JointType::revolute && !j.axes.empty()) {
      n = j.axes[0].normalized();
      break;
    }
  if (n.squaredNorm() == 0.0 || m.joints().empty()) return false;
  for (const Joint& j : m.joints()) {
    if (j.axes.empty()) return false;
    const Vec3 a = j.axes[0].normalized();
    if (j.type == JointType::revolute) {
      if (a.cross(n).norm() > 1e-9) return false;
    } else if (j.type == JointType::prismatic) {
      if (std::abs(a.dot(n)) > 1e-9) return false;
    } else {
      return false;
    }
  }
  const double level = n.dot(m.nodes().front().x);
  for (const auto& node : m.nodes())
    if (std::abs(n.dot(node.x) - level) > 1e-9 * size) return false;
  return true;
}

/// The joints' rows, the joint of each and its row number within the joint.
struct JointRows {
  std::vector<LoopRow> rows;
  std::vector<int> joint, number;
};

JointRows collect_rows(const Model& m, const LinkGraph& g, MobilityCount& c) {
  JointRows out;
  for (int j = 0; j < static_cast<int>(m.joints().size()); ++j) {
    const std::vector<LoopRow> rows = detail::joint_rows(m, g, j);
    const int a = g.link_of_node[m.joints()[j].node_a], b = g.link_of_node[m.joints()[j].node_b];
    const bool ground_to_ground = g.ground[a] && g.ground[b];
    if (a == b || ground_to_ground) continue;  // connects no two links
    ++c.joints;
    c.joint_freedoms += 6 - static_cast<int>(rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      out.rows.push_back(rows[k]);
      out.joint.push_back(j);
      out.number.push_back(static_cast<int>(k) + 1);
    }
  }
  return out;
}

/// Rank and the dependent rows by a column-pivoted QR of J^T (its columns are the rows).
void rank_and_dependent_rows(const Model& m, const JointRows& jr, const MatX& J, MobilityCount& c) {
  if (J.rows() == 0) return;
  Eigen::ColPivHouseholderQR<MatX> qr(J.transpose());
  qr.setThreshold(1e-9);
  c.rank = static_cast<int>(qr.rank());
  std::vector<int> dependent;
  for (Eigen::Index k = c.rank; k < J.rows(); ++k)
    dependent.push_back(static_cast<int>(qr.colsPermutation().indices()(k)));
  std::sort(dependent.begin(), dependent.end());
  for (const int r : dependent) {
    const std::string name = m.joints()[jr.joint[r]].name;
    c.redundant_rows.push_back("joint '" + name + "' row " + std::to_string(jr.number[r]));
    if (std::find(c.redundant_joints.begin(), c.redundant_joints.end(), name) ==
        c.redundant_joints.end())
      c.redundant_joints.push_back(name);
  }
}

}  // namespace

MobilityCount mobility_count(const Model& model) {
  MobilityCount c;
  try {
    const LinkGraph g = detail::build_link_graph(model);
    if (std::find(g.ground.begin(), g.ground.end(), true) == g.ground.end()) {
      c.status = Status::invalid_input;
      c.message = "no ground (a fixed body or a fully fixed support): nothing to count from";
      return c;
    }
    c.links = g.moving + 1;
    const JointRows jr = collect_rows(model, g, c);
    c.constraint_rows = static_cast<int>(jr.rows.size());
    c.grubler_kutzbach = 6 * (c.links - c.joints - 1) + c.joint_freedoms;
    c.planar = planar_linkage(model, g.length);
    if (c.planar) c.grubler_kutzbach_planar = 3 * (c.links - c.joints - 1) + c.joint_freedoms;
    VecX r;
    MatX J = MatX::Zero(0, 6 * g.moving);
    if (!jr.rows.empty())
      detail::assemble(jr.rows, g, detail::written_state(g), Mat3::Identity(), true, r, J);
    rank_and_dependent_rows(model, jr, J, c);
    c.mobility = 6 * g.moving - c.rank;
  } catch (const std::exception& e) {
    c.status = Status::invalid_input;
    c.message = e.what();
    return c;
  }
  c.status = Status::ok;
  return c;
}

std::string format_mobility_count(const MobilityCount& c) {
  std::ostringstream os;
  if (!c.ok()) {
    os << "mobility count: not available: " << c.message << "\n";
    return os.str();
  }
  os << "mobility count (rigid links, actuators released): Gruebler-Kutzbach M = 6(n - j - 1) "
     << "+ sum f = 6(" << c.links << " - " << c.joints << " - 1) + " << c.joint_freedoms << " = "
     << c.grubler_kutzbach;
  if (c.planar) os << "; planar form 3(n - j - 1) + sum f = " << c.grubler_kutzbach_planar;
  os << "\n  rank of the " << c.constraint_rows << " joint constraint rows: " << c.rank
     << ", mobility " << c.mobility;
  if (c.redundant() == 0) {
    os << " (equal: no redundant constraint)\n";
    return os.str();
  }
  os << ": " << c.redundant() << " redundant constraint" << (c.redundant() == 1 ? "" : "s")
     << " (overconstrained), dependent rows:";
  for (const std::string& r : c.redundant_rows) os << " " << r << ";";
  os << "\n";
  return os.str();
}

}  // namespace pkmfe
