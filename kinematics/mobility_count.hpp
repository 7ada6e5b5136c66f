#pragma once
/// \file mobility_count.hpp
/// The mobility of a model's rigid linkage counted two ways (docs/indices.md, "Mobility
/// count"): the Gruebler-Kutzbach formula from the numbers of links and joints and the joints'
/// freedoms, and the numerical mobility from the rank of the constraint (rate) Jacobian of the
/// joints at the written configuration. Every beam counts as a rigid link, springs and loads are
/// ignored, every joint counts with all its freedoms (actuators released). Where the two differ
/// the difference is the number of redundant (dependent) constraint rows, and a rank-revealing
/// QR of the rows names them (joint and row).
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/status.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// Both counts of one model.
struct MobilityCount {
  /// ok: counted. invalid_input: the model has no rigid ground (a fixed body or a fully fixed
  /// support) or a partly fixed node support (the message says which).
  Status status = Status::not_run;
  std::string message;
  bool ok() const { return status == Status::ok; }

  int links = 0;           ///< n: rigid links, the ground counted once
  int joints = 0;          ///< j: joints between two different links
  int joint_freedoms = 0;  ///< sum f_i of those joints
  /// M = 6 (n - j - 1) + sum f_i (spatial form).
  int grubler_kutzbach = 0;
  /// Planar: every joint a revolute or a prismatic, the revolute axes parallel to one normal
  /// n, the prismatic axes normal to it and every node in one plane normal to n (to 1e-9 of
  /// the model's size). Then the planar form M = 3 (n - j - 1) + sum f_i applies too.
  bool planar = false;
  int grubler_kutzbach_planar = 0;  ///< 3 (n - j - 1) + sum f_i when planar
  int constraint_rows = 0;          ///< sum (6 - f_i): the joints' rate equations
  int rank = 0;                     ///< numerical rank of those rows (1e-9 relative)
  int mobility = 0;                 ///< 6 (n - 1) - rank: the rigid linkage's freedoms
  int redundant() const { return constraint_rows - rank; }  ///< = mobility - grubler_kutzbach
  /// The dependent rows, "joint 'NAME' row K" (K = 1.. within the joint), as the pivoted QR
  /// leaves them out of the independent set; one per redundant constraint.
  std::vector<std::string> redundant_rows;
  /// The joints with a dependent row, in model order (each once).
  std::vector<std::string> redundant_joints;
};

/// Counts `model` (no solve; the link graph of the kinematics module). Never throws for a bad
/// model: the status says what happened.
MobilityCount mobility_count(const Model& model);

/// Two or three lines for `pkmfe info`: the formula with its numbers, the rank's mobility and,
/// when they differ, the redundant constraints by name.
std::string format_mobility_count(const MobilityCount& count);

}  // namespace pkmfe
