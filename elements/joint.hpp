#pragma once
/// \file joint.hpp
/// Joint matrices: u_a = u_b + H theta between two coincident nodes (Ch.5 eqs 1-3).
///
/// H is 6 x m, m the number of free joint coordinates theta. Columns are unit twists at the
/// joint point (translation part first): a revolute about n is [0; n], a prismatic along n is
/// [n; 0]. All axes are in global coordinates.
#include <optional>
#include <pkmfe/elements/types.hpp>
#include <string>
#include <vector>

namespace pkmfe {

enum class JointType {
  fixed,
  revolute,
  prismatic,
  cylindrical,
  universal,
  spherical,
  planar,
  flexure
};

/// Name used in model files ("revolute", ...).
const char* to_string(JointType type);
/// The JointType named `name` in model files (to_string's inverse); empty for an unknown name.
std::optional<JointType> parse_joint_type(const std::string& name);

/// Number of axes a joint type needs in its definition: revolute, prismatic, cylindrical,
/// flexure (ideal) and planar (its normal) 1; universal 2; fixed and spherical 0.
int joint_axis_count(JointType type);

/// Joint matrix H (6 x m). `axes` as given in the model (normalised here); `flexure_real`
/// selects H = I6 for a flexure (6 coordinates: the full relative displacement).
/// Free coordinates: fixed none; revolute [rot n]; prismatic [trans n]; cylindrical
/// [trans n, rot n]; universal [rot n1, rot n2]; spherical [rot x, rot y, rot z]; planar
/// [trans t1, trans t2, rot n] with (t1, t2, n) right-handed; flexure [rot n] or I6.
/// Throws InputError (prefixed by `context`) for a wrong axis count, a zero or non-finite axis,
/// or parallel universal axes (|n1 x n2| < 1e-6).
Mat6X joint_matrix(JointType type, const std::vector<Vec3>& axes, bool flexure_real,
                   const std::string& context);

/// Names of the free coordinates ("rz", "ux" style names are not meaningful for arbitrary axes;
/// these are "rot1", "trans1", ...) used in reports.
std::vector<std::string> joint_coordinate_names(const Mat6X& H);

}  // namespace pkmfe
