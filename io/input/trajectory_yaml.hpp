#pragma once
/// \file trajectory_yaml.hpp
/// Reading the `trajectory` map of a family file (docs/trajectories.md, "Model-file syntax")
/// into a TrajectorySpec (models/trajectory.hpp), for the model reader. Errors are InputError
/// with the reader's one-line form "FILE:LINE: trajectory.KEY: what is wrong".
///
/// The header only forward-declares YAML::Node: including it does not need yaml-cpp.
#include <functional>
#include <memory>
#include <pkmfe/models/family.hpp>
#include <pkmfe/models/trajectory.hpp>
#include <string>

namespace YAML {
class Node;
}

namespace pkmfe {

/// The spec of a `trajectory` value (a map). Checks the structure and the types: known keys
/// only (type, to {position, rotation_z, rpy}, radius, normal, start_angle, turns, size,
/// centre, law, duration, vmax, amax, jmax), numbers and 3-vectors where expected. The
/// consistency of the keys (required, superfluous, ranges) is trajectory_from_spec()'s.
TrajectorySpec read_trajectory_spec(const YAML::Node& node, const std::string& file);

/// read_trajectory_spec() then trajectory_from_spec(spec, start), the latter's
/// "trajectory.KEY: ..." errors placed at the line of KEY (or of its parent when missing).
std::unique_ptr<Trajectory> read_trajectory(const YAML::Node& node, const std::string& file,
                                            const Pose& start);

/// Reads a number of the map (the reader's own, which evaluates expressions over the file's
/// parameters); it throws InputError "FILE:LINE: KEY: what".
using TrajectoryNumber = std::function<double(const YAML::Node& node, const std::string& key)>;

/// read_trajectory() with the numbers read by `number`.
std::unique_ptr<Trajectory> read_trajectory(const YAML::Node& node, const std::string& file,
                                            const Pose& start, const TrajectoryNumber& number);

/// The same from YAML text whose root map has a `trajectory` key (other keys ignored); lines
/// are those of the text. For tests and tools.
std::unique_ptr<Trajectory> read_trajectory_text(const std::string& text, const std::string& file,
                                                 const Pose& start);

}  // namespace pkmfe
