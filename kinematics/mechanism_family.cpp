#include <array>
#include <atomic>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/kinematics/mechanism_family.hpp>

namespace pkmfe {

/// One solved pose: the position analysis and, once asked, its inverse Jacobian.
struct MechanismFamily::Solved {
  PositionResult result;
  bool has_jacobian = false;
  MatX jacobian;
};

namespace {

std::uint64_t next_serial() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

bool same_pose(const Pose& a, const Pose& b) {
  return a.position == b.position && a.rotation == b.rotation;
}

}  // namespace

MechanismFamily::MechanismFamily(const Model& reference, const MechanismSpec& spec)
    : mechanism_(std::make_shared<const Mechanism>(reference, spec)), serial_(next_serial()) {}

std::shared_ptr<MechanismFamily::Solved> MechanismFamily::solved(const Pose& pose) const {
  struct Entry {
    std::uint64_t serial = 0;
    Pose pose;
    std::shared_ptr<Solved> solved;
  };
  thread_local std::array<Entry, 4> memory;
  thread_local std::size_t next = 0;
  for (const Entry& e : memory)
    if (e.serial == serial_ && e.solved && same_pose(e.pose, pose)) return e.solved;
  auto s = std::make_shared<Solved>();
  s->result = mechanism_->inverse(pose);
  memory[next] = {serial_, pose, s};
  next = (next + 1) % memory.size();
  return s;
}

std::string MechanismFamily::name() const {
  const std::string& n = mechanism_->reference().name;
  return n.empty() ? "mechanism" : n;
}

std::string MechanismFamily::description() const {
  return "mechanism file: platform '" + mechanism_->spec().platform + "', " +
         std::to_string(dof()) + " task coordinates, " +
         std::to_string(mechanism_->spec().actuated.size()) + " actuators";
}

Pose MechanismFamily::home_pose() const { return mechanism_->written_pose(); }

int MechanismFamily::dof() const { return static_cast<int>(mechanism_->spec().task.size()); }

std::vector<std::string> MechanismFamily::task_coordinates() const {
  std::vector<std::string> out;
  for (const std::string& t : mechanism_->spec().task)
    out.push_back(t.size() == 1 ? "v" + t : "w" + t.substr(1));
  return out;
}

MatX MechanismFamily::task_basis() const { return mechanism_->task_basis(); }

std::vector<std::string> MechanismFamily::actuated_joint_names() const {
  return mechanism_->spec().actuated;
}

std::string MechanismFamily::platform_body_name() const { return mechanism_->spec().platform; }

PositionResult MechanismFamily::solve(const Pose& pose) const { return solved(pose)->result; }

PositionResult MechanismFamily::forward_kinematics(const VecX& q) const {
  return mechanism_->forward(q);
}

IkResult MechanismFamily::inverse_kinematics(const Pose& pose) const {
  const PositionResult& r = solved(pose)->result;
  IkResult ik;
  ik.reachable = r.ok();
  ik.reason = r.message;
  ik.q = r.actuators;
  return ik;
}

MatX MechanismFamily::inverse_jacobian(const Pose& pose) const {
  const std::shared_ptr<Solved> s = solved(pose);
  if (!s->result.ok())
    throw InputError("mechanism '" + name() + "': pose unreachable: " + s->result.message);
  if (!s->has_jacobian) {
    s->jacobian = mechanism_->inverse_jacobian(s->result.links);
    s->has_jacobian = true;
  }
  return s->jacobian;
}

std::string mechanism_summary(const MechanismFamily& f) {
  const MechanismSpec& sp = f.mechanism().spec();
  const MechanismMobility& m = f.mechanism().mobility();
  auto list = [](const std::vector<std::string>& v) {
    std::string out;
    for (const auto& x : v) out += (out.empty() ? "" : ", ") + x;
    return "[" + out + "]";
  };
  std::string s = "  mechanism: platform '" + sp.platform + "', task " + list(sp.task) +
                  ", actuated " + list(sp.actuated) + "\n";
  s += "  rigid mobility: " + std::to_string(m.free) + " with the actuators free (task " +
       std::to_string(f.dof()) + ", idle " + std::to_string(m.idle) + "), " +
       std::to_string(m.locked) + " with the actuators locked\n";
  for (std::size_t k = 0; k < m.idle_motions.size(); ++k)
    s += "    idle freedom " + std::to_string(k + 1) + ": " + m.idle_motions[k] + "\n";
  return s;
}

Model MechanismFamily::build(const Pose& pose) const {
  const std::shared_ptr<Solved> s = solved(pose);
  if (!s->result.ok())
    throw InputError("mechanism '" + name() + "': pose unreachable: " + s->result.message);
  return mechanism_->posed_model(s->result.links);
}

void MechanismFamily::update(Model& model, const Pose& pose) const {
  const std::shared_ptr<Solved> s = solved(pose);
  if (!s->result.ok())
    throw InputError("mechanism '" + name() + "': pose unreachable: " + s->result.message);
  const Model& ref = mechanism_->reference();
  if (ref.nodes().size() != model.nodes().size() ||
      ref.joints().size() != model.joints().size() ||
      ref.bodies().size() != model.bodies().size() || ref.beams().size() != model.beams().size())
    throw InputError("family '" + name() + "': update(): model structure differs (item counts)");
  mechanism_->pose_model(model, s->result.links, false);
}

}  // namespace pkmfe
