#include <pkmfe/elements/error.hpp>
#include <pkmfe/kinematics/detail/mechanism_data.hpp>

namespace pkmfe {

namespace {

/// Node positions at the pose: each node with its link; the node_a of a joint that slides
/// (prismatic, cylindrical, planar) on its node_b; subdivided beams evenly divided again.
std::vector<Vec3> posed_nodes(const detail::MechanismData& d, const LinkPoses& s) {
  const Model& m = d.reference;
  std::vector<Vec3> x(m.nodes().size());
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = detail::point_at(d.graph, s, d.graph.link_of_node[i], m.nodes()[i].x);
  for (const Joint& j : m.joints())
    if (j.type == JointType::prismatic || j.type == JointType::cylindrical ||
        j.type == JointType::planar)
      x[j.node_a] = x[j.node_b];
  const auto& beams = m.beams();
  for (std::size_t e = 0; e < beams.size();) {
    std::size_t last = e;
    while (last + 1 < beams.size() && beams[last + 1].member == beams[e].member) ++last;
    const int n = static_cast<int>(last - e + 1);
    const Vec3 a = x[beams[e].node_a], b = x[beams[last].node_b];
    for (int k = 1; k < n; ++k) x[beams[e + k].node_a] = a + (static_cast<double>(k) / n) * (b - a);
    e = last + 1;
  }
  return x;
}

/// A joint's axes at the pose: each turned with node_b's link; a universal joint's second
/// axis with node_a's link.
std::vector<Vec3> posed_axes(const detail::MechanismData& d, const LinkPoses& s, const Joint& j) {
  const Mat3& Rb = s.rotation[d.graph.link_of_node[j.node_b]];
  const Mat3& Ra = s.rotation[d.graph.link_of_node[j.node_a]];
  std::vector<Vec3> axes;
  for (std::size_t k = 0; k < j.axes.size(); ++k)
    axes.push_back((j.type == JointType::universal && k == 1 ? Ra : Rb) * j.axes[k]);
  return axes;
}

}  // namespace

Model Mechanism::posed_model(const LinkPoses& links) const {
  Model m = d_->reference;
  pose_model(m, links);
  return m;
}

void Mechanism::pose_model(Model& m, const LinkPoses& s) const {
  const detail::MechanismData& d = *d_;
  const Model& ref = d.reference;
  if (m.nodes().size() != ref.nodes().size() || m.joints().size() != ref.joints().size() ||
      m.bodies().size() != ref.bodies().size() || m.beams().size() != ref.beams().size() ||
      s.rotation.size() != d.graph.centre.size())
    throw InputError("mechanism: pose_model(): the model's structure is not the mechanism's");
  const std::vector<Vec3> x = posed_nodes(d, s);
  for (std::size_t i = 0; i < x.size(); ++i) m.set_node_position(static_cast<int>(i), x[i]);
  for (std::size_t j = 0; j < ref.joints().size(); ++j)
    if (!ref.joints()[j].axes.empty())
      m.set_joint_axes(static_cast<int>(j), posed_axes(d, s, ref.joints()[j]));
  for (std::size_t b = 0; b < ref.bodies().size(); ++b) {
    const RigidBody& rb = ref.bodies()[b];
    const int k = d.graph.link_of_body[b];
    const Mat3& R = s.rotation[k];
    Mat3 I = R * rb.inertia * R.transpose();
    I = 0.5 * (I + I.transpose());
    m.set_body_inertial(static_cast<int>(b), rb.mass, detail::point_at(d.graph, s, k, rb.com), I);
  }
  for (std::size_t e = 0; e < ref.beams().size(); ++e) {
    BeamOrientation o;
    o.up = s.rotation[d.graph.link_of_node[ref.beams()[e].node_a]] * d.beam_up[e];
    m.set_beam_orientation(static_cast<int>(e), o);
  }
}

}  // namespace pkmfe
