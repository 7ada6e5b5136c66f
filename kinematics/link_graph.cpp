#include <algorithm>
#include <numeric>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/kinematics/detail/link_graph.hpp>

namespace pkmfe::detail {

namespace {

/// Union-find over the nodes and the bodies (bodies are items n .. n + b - 1).
struct Components {
  std::vector<int> parent;
  explicit Components(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

/// A name for each link: its first body, else its first beam, else its first node.
void name_links(const Model& m, LinkGraph& g) {
  const std::size_t n = g.centre.size();
  g.name.assign(n, "");
  for (std::size_t b = 0; b < m.bodies().size(); ++b)
    if (g.name[g.link_of_body[b]].empty())
      g.name[g.link_of_body[b]] = "body '" + m.bodies()[b].name + "'";
  for (const auto& e : m.beams())
    if (g.name[g.link_of_node[e.node_a]].empty())
      g.name[g.link_of_node[e.node_a]] = "beam '" + e.member + "'";
  for (std::size_t i = 0; i < m.nodes().size(); ++i)
    if (g.name[g.link_of_node[i]].empty())
      g.name[g.link_of_node[i]] = "node '" + m.nodes()[i].name + "'";
}

/// Reference points (mean of the link's nodes, or the body's centre of mass), ground flags and
/// the columns of the moving links.
void place_links(const Model& m, LinkGraph& g) {
  const std::size_t n = g.centre.size();
  std::vector<int> count(n, 0);
  g.centre.assign(n, Vec3::Zero());
  for (std::size_t i = 0; i < m.nodes().size(); ++i) {
    g.centre[g.link_of_node[i]] += m.nodes()[i].x;
    ++count[g.link_of_node[i]];
  }
  for (std::size_t b = 0; b < m.bodies().size(); ++b) {
    const int k = g.link_of_body[b];
    if (count[k] == 0) g.centre[k] = m.bodies()[b].com;
    if (m.bodies()[b].fixed) g.ground[k] = true;
  }
  for (std::size_t k = 0; k < n; ++k)
    if (count[k] > 0) g.centre[k] /= count[k];
  for (const Support& s : m.supports()) {
    const int fixed = static_cast<int>(std::count(s.fixed.begin(), s.fixed.end(), true));
    if (fixed == 6) g.ground[g.link_of_node[s.node]] = true;
  }
  g.column.assign(n, -1);
  g.moving = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (!g.ground[k]) g.column[k] = 6 * g.moving++;
}

}  // namespace

LinkGraph build_link_graph(const Model& m) {
  for (const Support& s : m.supports()) {
    const int fixed = static_cast<int>(std::count(s.fixed.begin(), s.fixed.end(), true));
    if (fixed != 6 && fixed != 0)
      throw InputError("support of node '" + m.nodes()[s.node].name + "' restrains " +
                       std::to_string(fixed) +
                       " of 6 dofs: a mechanism's ground is a fixed body or a fully fixed "
                       "support (model the guide as a joint)");
  }
  const int nn = static_cast<int>(m.nodes().size());
  const int nb = static_cast<int>(m.bodies().size());
  Components c(nn + nb);
  for (const auto& e : m.beams()) c.join(e.node_a, e.node_b);
  for (int b = 0; b < nb; ++b)
    for (int i : m.bodies()[b].nodes) c.join(nn + b, i);
  LinkGraph g;
  std::vector<int> id(nn + nb, -1);
  int links = 0;
  auto link_of = [&](int item) {
    const int r = c.find(item);
    if (id[r] < 0) id[r] = links++;
    return id[r];
  };
  for (int i = 0; i < nn; ++i) g.link_of_node.push_back(link_of(i));
  for (int b = 0; b < nb; ++b) g.link_of_body.push_back(link_of(nn + b));
  g.centre.assign(links, Vec3::Zero());
  g.ground.assign(links, false);
  place_links(m, g);
  name_links(m, g);
  Eigen::AlignedBox3d box;
  for (const auto& node : m.nodes()) box.extend(node.x);
  g.length = box.isEmpty() ? 1.0 : std::max(1e-3, box.diagonal().norm());
  return g;
}

}  // namespace pkmfe::detail
