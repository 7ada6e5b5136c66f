#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/kinematics/detail/mechanism_data.hpp>
#include <pkmfe/kinematics/detail/mechanism_mobility.hpp>

namespace pkmfe {

using detail::LoopRow;
using detail::RowKind;

namespace {

const std::vector<std::string>& task_names() {
  static const std::vector<std::string> names{"x", "y", "z", "rx", "ry", "rz"};
  return names;
}

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// The platform's link and the pose's point on it.
void find_platform(detail::MechanismData& d) {
  const auto b = d.reference.find_body(d.spec.platform);
  if (!b) throw InputError("mechanism.platform: no rigid body '" + d.spec.platform + "'");
  if (d.reference.bodies()[*b].fixed)
    throw InputError("mechanism.platform: body '" + d.spec.platform + "' is fixed (the ground)");
  d.platform_link = d.graph.link_of_body[*b];
  if (d.graph.ground[d.platform_link])
    throw InputError("mechanism.platform: body '" + d.spec.platform +
                     "' is rigidly connected to the ground (" + d.graph.name[d.platform_link] +
                     ")");
  d.point = d.reference.bodies()[*b].com;
  if (d.spec.point.empty()) return;
  const auto n = d.reference.find_node(d.spec.point);
  if (!n) throw InputError("mechanism.point: no node '" + d.spec.point + "'");
  if (d.graph.link_of_node[*n] != d.platform_link)
    throw InputError("mechanism.point: node '" + d.spec.point + "' does not move with body '" +
                     d.spec.platform + "' (it is on " + d.graph.name[d.graph.link_of_node[*n]] +
                     ")");
  d.point = d.reference.nodes()[*n].x;
}

/// Every joint's rows; the written configuration must satisfy them within 1e-9 m.
void joint_equations(detail::MechanismData& d) {
  for (int j = 0; j < static_cast<int>(d.reference.joints().size()); ++j)
    for (const LoopRow& row : detail::joint_rows(d.reference, d.graph, j))
      d.constraints.push_back(row);
  const LinkPoses w = detail::written_state(d.graph);
  for (const LoopRow& row : d.constraints) {
    const double r = detail::evaluate(row, d.graph, w, Mat3::Identity()).r;
    const double tol = row.positional() ? 1e-9 : 1e-9 / d.graph.length;
    if (std::abs(r) > tol)
      throw InputError("joint '" + d.reference.joints()[row.joint].name +
                       "': the written configuration is not assembled (residual " + number(r) +
                       (row.positional() ? " m)" : ")"));
  }
}

/// Task, actuator and limit rows.
void goal_rows(detail::MechanismData& d) {
  if (d.spec.task.empty()) throw InputError("mechanism.task: no task coordinates");
  for (std::size_t i = 0; i < d.spec.task.size(); ++i) {
    const std::string& t = d.spec.task[i];
    const auto it = std::find(task_names().begin(), task_names().end(), t);
    if (it == task_names().end())
      throw InputError("mechanism.task: unknown coordinate '" + t + "' (x, y, z, rx, ry, rz)");
    for (std::size_t k = 0; k < i; ++k)
      if (d.spec.task[k] == t) throw InputError("mechanism.task: '" + t + "' given twice");
    const int c = static_cast<int>(it - task_names().begin());
    LoopRow row;
    row.link_a = d.platform_link;
    row.xa = d.point;
    if (c < 3) {
      row.kind = RowKind::task_position;
      row.u = Vec3::Unit(c);
      row.c = d.point(c);
    } else {
      row.kind = RowKind::task_rotation;
      row.axis = c - 3;
    }
    d.task.push_back(row);
  }
  for (const std::string& a : d.spec.actuated) {
    const auto j = d.reference.find_joint(a);
    if (!j) throw InputError("mechanism.actuated: no joint '" + a + "'");
    d.actuators.push_back(detail::coordinate_row(d.reference, d.graph, *j));
  }
  for (const auto& [name, range] : d.spec.limits) {
    const auto j = d.reference.find_joint(name);
    if (!j) throw InputError("mechanism.limits: no joint '" + name + "'");
    if (!(range[0] < range[1]))
      throw InputError("mechanism.limits." + name + ": expected [min, max] with min < max");
    d.limits.push_back({name, detail::coordinate_row(d.reference, d.graph, *j), range});
  }
}

/// The first violated limit, or "".
std::string violated_limit(const detail::MechanismData& d, const LinkPoses& s) {
  for (const detail::LimitRow& l : d.limits) {
    const double v = detail::evaluate(l.row, d.graph, s, Mat3::Identity()).r;
    const std::string unit = l.row.kind == RowKind::angle ? " rad" : " m";
    if (v < l.range[0] - 1e-12 || v > l.range[1] + 1e-12)
      return "joint '" + l.joint + "' at " + number(v) + unit + " is outside its limits [" +
             number(l.range[0]) + ", " + number(l.range[1]) + "] (mechanism.limits." + l.joint +
             ")";
  }
  return "";
}

/// The rows of an inverse (constraints, task) or forward (constraints, actuators) analysis.
std::vector<LoopRow> analysis_rows(const detail::MechanismData& d, bool inverse) {
  std::vector<LoopRow> rows = d.constraints;
  const std::vector<LoopRow>& goal = inverse ? d.task : d.actuators;
  rows.insert(rows.end(), goal.begin(), goal.end());
  return rows;
}

/// The square subsets of the sparse path, where the written configuration has no idle freedom
/// (full column rank).
void square_subsets(detail::MechanismData& d) {
  const int n = 6 * d.graph.moving;
  if (d.rank_inverse == n)
    d.square_inverse =
        detail::square_rows(d.graph, analysis_rows(d, true), static_cast<int>(d.task.size()));
  if (d.rank_forward == n)
    d.square_forward =
        detail::square_rows(d.graph, analysis_rows(d, false), static_cast<int>(d.actuators.size()));
}

PositionResult solve_inverse(const detail::MechanismData& d, const Pose& target, bool dense_only) {
  PositionResult res;
  if (!target.position.allFinite() || !target.rotation.allFinite() ||
      (target.rotation.transpose() * target.rotation - Mat3::Identity()).norm() > 1e-9 ||
      target.rotation.determinant() < 0.0) {
    res.status = Status::invalid_input;
    res.message = "the pose is not finite or its rotation is not a rotation matrix";
    return res;
  }
  detail::PathGoal goal;
  goal.rows = analysis_rows(d, true);
  for (const LoopRow& r : d.task) {
    goal.c0.push_back(r.kind == RowKind::task_position ? r.c : 0.0);
    goal.c1.push_back(r.kind == RowKind::task_position ? target.position.dot(r.u) : 0.0);
  }
  goal.phi = detail::rotation_log(target.rotation);
  goal.rank = d.rank_inverse;
  goal.square = &d.square_inverse;
  res = detail::follow_path(d, std::move(goal), dense_only);
  res.pose.position = detail::point_at(d.graph, res.links, d.platform_link, d.point);
  res.pose.rotation = res.links.rotation[d.platform_link];
  res.actuators.resize(static_cast<Eigen::Index>(d.actuators.size()));
  for (std::size_t i = 0; i < d.actuators.size(); ++i)
    res.actuators(i) = detail::evaluate(d.actuators[i], d.graph, res.links, Mat3::Identity()).r;
  if (res.ok()) {
    if (const std::string why = violated_limit(d, res.links); !why.empty()) {
      res.status = Status::invalid_input;
      res.message = why;
    }
  }
  return res;
}

PositionResult solve_forward(const detail::MechanismData& d, const VecX& q, bool dense_only) {
  PositionResult res;
  if (q.size() != static_cast<Eigen::Index>(d.actuators.size()) || !q.allFinite()) {
    res.status = Status::invalid_input;
    res.message = "forward kinematics needs " + std::to_string(d.actuators.size()) +
                  " finite actuator values";
    return res;
  }
  detail::PathGoal goal;
  goal.rows = analysis_rows(d, false);
  for (std::size_t i = 0; i < d.actuators.size(); ++i) {
    goal.c0.push_back(0.0);
    goal.c1.push_back(q(i));
  }
  goal.rank = d.rank_forward;
  goal.square = &d.square_forward;
  res = detail::follow_path(d, std::move(goal), dense_only);
  res.pose.position = detail::point_at(d.graph, res.links, d.platform_link, d.point);
  res.pose.rotation = res.links.rotation[d.platform_link];
  res.actuators = q;
  if (res.ok()) {
    if (const std::string why = violated_limit(d, res.links); !why.empty()) {
      res.status = Status::invalid_input;
      res.message = why;
    }
  }
  return res;
}

}  // namespace

Mechanism::Mechanism(const Model& reference, const MechanismSpec& spec)
    : d_(std::make_unique<detail::MechanismData>()) {
  d_->reference = reference;
  d_->spec = spec;
  d_->graph = detail::build_link_graph(reference);
  find_platform(*d_);
  joint_equations(*d_);
  goal_rows(*d_);
  for (const BeamElement& e : reference.beams())
    d_->beam_up.push_back(
        beam_frame(reference.nodes()[e.node_a].x, reference.nodes()[e.node_b].x, e.orientation)
            .row(2)
            .transpose());
  detail::check_mobility(*d_);
  square_subsets(*d_);
  static std::atomic<std::uint64_t> serials{0};
  d_->serial = ++serials;
}

Mechanism::~Mechanism() = default;

const Model& Mechanism::reference() const { return d_->reference; }
const MechanismSpec& Mechanism::spec() const { return d_->spec; }
const MechanismMobility& Mechanism::mobility() const { return d_->mobility; }
int Mechanism::links() const { return static_cast<int>(d_->graph.centre.size()); }
const std::string& Mechanism::link_name(int link) const { return d_->graph.name.at(link); }
double Mechanism::characteristic_length() const { return d_->graph.length; }
LinkPoses Mechanism::written() const { return detail::written_state(d_->graph); }

Pose Mechanism::written_pose() const {
  Pose p;
  p.position = d_->point;
  return p;
}

MatX Mechanism::task_basis() const {
  MatX S = MatX::Zero(6, static_cast<Eigen::Index>(d_->task.size()));
  for (std::size_t i = 0; i < d_->task.size(); ++i) {
    const LoopRow& r = d_->task[i];
    const int c =
        r.kind == RowKind::task_position ? static_cast<int>(r.u.dot(Vec3(0, 1, 2))) : 3 + r.axis;
    S(c, static_cast<Eigen::Index>(i)) = 1.0;
  }
  return S;
}

PositionResult Mechanism::inverse(const Pose& target) const {
  if (detail::DenseReference::active()) return solve_inverse(*d_, target, true);
  struct Entry {
    std::uint64_t serial = 0;
    Pose pose;
    std::shared_ptr<const PositionResult> result;
  };
  thread_local std::array<Entry, 4> memory;
  thread_local std::size_t next = 0;
  for (const Entry& e : memory)
    if (e.serial == d_->serial && e.result && e.pose.position == target.position &&
        e.pose.rotation == target.rotation)
      return *e.result;
  auto res = std::make_shared<const PositionResult>(solve_inverse(*d_, target, false));
  memory[next] = {d_->serial, target, res};
  next = (next + 1) % memory.size();
  return *res;
}

PositionResult Mechanism::forward(const VecX& q) const {
  return solve_forward(*d_, q, detail::DenseReference::active());
}

MatX Mechanism::inverse_jacobian(const LinkPoses& links) const {
  const std::vector<LoopRow> rows = analysis_rows(*d_, true);
  VecX r;
  MatX J, A;
  detail::assemble(d_->actuators, d_->graph, links, Mat3::Identity(), true, r, A);
  const double L = d_->graph.length;
  const std::size_t nc = d_->constraints.size();
  // Column k: the link twists that move task coordinate k at unit rate, joint rows held.
  auto task_rhs = [&](std::size_t k) { return d_->task[k].positional() ? 1.0 / L : 1.0; };
  MatX Z(6 * d_->graph.moving, static_cast<Eigen::Index>(d_->task.size()));
  const detail::SquareRows& sq = d_->square_inverse;
  detail::SquareLu* lu = sq.usable() ? &detail::square_lu(sq) : nullptr;
  if (lu) lu->assemble(sq, rows, d_->graph, links, Mat3::Identity(), true, r);
  if (lu && !detail::DenseReference::active() && lu->factorize() && lu->clearly_full_rank(1e-6)) {
    for (std::size_t k = 0; k < d_->task.size(); ++k) {
      VecX rhs = VecX::Zero(sq.size);
      rhs(sq.position[nc + k]) = task_rhs(k);
      Z.col(static_cast<Eigen::Index>(k)) = lu->solve(rhs);
    }
  } else {
    detail::assemble(rows, d_->graph, links, Mat3::Identity(), true, r, J);
    Eigen::CompleteOrthogonalDecomposition<MatX> cod(J);
    cod.setThreshold(1e-10);
    for (std::size_t k = 0; k < d_->task.size(); ++k) {
      VecX rhs = VecX::Zero(J.rows());
      rhs(nc + k) = task_rhs(k);
      Z.col(static_cast<Eigen::Index>(k)) = cod.solve(rhs);
    }
  }
  MatX out = A * Z;
  for (Eigen::Index a = 0; a < A.rows(); ++a)
    if (d_->actuators[a].positional()) out.row(a) *= L;
  return out;
}

void Mechanism::constraint_equations(const LinkPoses& links, VecX& r, MatX& J) const {
  detail::assemble(d_->constraints, d_->graph, links, Mat3::Identity(), false, r, J);
}

LinkPoses Mechanism::moved(const LinkPoses& links, const VecX& dz) const {
  LinkPoses out = links;
  detail::apply_increment(d_->graph, dz, out);
  return out;
}

double Mechanism::joint_coordinate(const LinkPoses& links, const std::string& joint) const {
  const auto j = d_->reference.find_joint(joint);
  if (!j) throw InputError("no joint '" + joint + "'");
  return detail::evaluate(detail::coordinate_row(d_->reference, d_->graph, *j), d_->graph, links,
                          Mat3::Identity())
      .r;
}

}  // namespace pkmfe
