#include <pkmfe/elements/error.hpp>
#include <pkmfe/kinematics/mechanism_family.hpp>

namespace pkmfe {

MechanismFamily::MechanismFamily(const Model& reference, const MechanismSpec& spec)
    : mechanism_(std::make_shared<const Mechanism>(reference, spec)) {}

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

PositionResult MechanismFamily::solve(const Pose& pose) const { return mechanism_->inverse(pose); }

PositionResult MechanismFamily::forward_kinematics(const VecX& q) const {
  return mechanism_->forward(q);
}

IkResult MechanismFamily::inverse_kinematics(const Pose& pose) const {
  const PositionResult r = mechanism_->inverse(pose);
  IkResult ik;
  ik.reachable = r.ok();
  ik.reason = r.message;
  ik.q = r.actuators;
  return ik;
}

MatX MechanismFamily::inverse_jacobian(const Pose& pose) const {
  const PositionResult r = mechanism_->inverse(pose);
  if (!r.ok()) throw InputError("mechanism '" + name() + "': pose unreachable: " + r.message);
  return mechanism_->inverse_jacobian(r.links);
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
  const PositionResult r = mechanism_->inverse(pose);
  if (!r.ok()) throw InputError("mechanism '" + name() + "': pose unreachable: " + r.message);
  return mechanism_->posed_model(r.links);
}

}  // namespace pkmfe
