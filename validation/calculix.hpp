#pragma once
/// \file calculix.hpp
/// CalculiX (ccx, G. Dhondt, http://www.calculix.de; Debian package calculix-ccx) as an
/// independent FE peer: an input-deck generator for a rigid-jointed frame described by a pkmfe
/// Model, a runner, and a parser of the eigenfrequencies in ccx's .dat output.
///
/// calculix_frequency_deck(): frames only, beams (B31 elements, *BEAM SECTION SECTION=RECT) and
/// supports (*BOUNDARY). calculix_pkm_frequency_deck(): beams, rigid bodies and joints between
/// them, built without equations on beam rotational dofs (which ccx 2.20 expands into solids and
/// silently ignores).
#include <map>
#include <optional>
#include <pkmfe/models/model.hpp>
#include <string>
#include <vector>

namespace pkmfe::validation {

/// Rectangle of a member for ccx: `b` along the beam's local y, `h` along local z (the
/// convention of Section::rectangle(b, h)).
struct RectangleDims {
  double b = 0.0, h = 0.0;
};

/// The full path of `program` if it is an executable on PATH.
std::optional<std::string> find_on_path(const std::string& program);

/// A ccx input deck for the lowest `modes` natural frequencies of `model`: every node, one B31
/// element per pkmfe beam element (one element set per member), the material of each element
/// (E, nu = E / (2 G) - 1, rho), its rectangle from `sections` (by member name; the section's
/// 1-direction is the beam's local y axis of beam_frame()), the supports as *BOUNDARY, and a
/// *FREQUENCY step. Throws InputError for anything it cannot translate.
std::string calculix_frequency_deck(const Model& model,
                                    const std::map<std::string, RectangleDims>& sections,
                                    int modes);

/// How calculix_pkm_frequency_deck() builds joints (see there).
struct CalculixPkmOptions {
  int modes = 10;
  /// Length of each arm of the stiff connectors that carry a beam end's rotation to a rigid
  /// body (m).
  double connector_length = 0.01;
  /// Young's modulus of the connectors over the largest one of the model's beams; their
  /// density is 1e-9 of the largest density (massless for practical purposes). On the
  /// schonflies_4leg robot f1..f10 rise by up to 1.9% from 1e2 to 1e3, 0.19% to 1e4, 0.02% to
  /// 1e5 and 0.003% to 1e6: 1e5 is rigid for practical purposes.
  double connector_stiffness_factor = 1e5;
};

/// A ccx input deck for the lowest natural frequencies of a PKM-like `model`: beams (B31),
/// rigid bodies (*RIGID BODY, their mass and inertia as point masses, *MASS), supports, and
/// joints, each between a beam end (a node on beams, on no body) and a node of a rigid body.
///
/// ccx 2.20 expands a B31 beam into solids and ignores *EQUATION on the rotational dofs of beam
/// nodes; a beam node in a *RIGID BODY set is tied by its translations only. So a joint is
/// built from translations only: short stiff beams (connectors, see CalculixPkmOptions) from
/// the beam end P to points P + c d_k, and those points go into the body's *RIGID BODY set
/// (or are held by *BOUNDARY if the body is fixed). With two points P +- c n on the axis n this
/// is a revolute (u equal at P and (theta_beam - theta_body) x n = 0, exactly, for small
/// displacements); spherical: P itself in the set; fixed, or a locked revolute: a third point
/// off the axis. An elastic revolute (actuator stiffness k, N m/rad) gets the third point P3 =
/// P + c t (t normal to n) outside the set and an axial spring (SPRINGA) of stiffness k / c^2
/// from P3 to a point of the body at P3 + c (n x t): moment k theta about n.
///
/// Sections: ccx's expanded RECT section has the torsion stiffness G (Iy + Iz) (unwarped), so a
/// section is written as the rectangle with the same A, Iy, Iz up to a common factor s
/// (b = sqrt(12 Iz / A) along local y, h = sqrt(12 Iy / A), s = A / (b h)) and E and rho
/// multiplied by s: EA, EIy, EIz, rho A, rho Iy, rho Iz and, when J = Iy + Iz (circular tubes
/// and shafts), G J and rho J are those of the pkmfe section. InputError when J differs from
/// Iy + Iz by more than 1e-6 relative, and for anything else not translated (springs, point
/// masses, joint masses or stiffness matrices, other joint types, joints not between a beam end
/// and a rigid body).
std::string calculix_pkm_frequency_deck(const Model& model, const CalculixPkmOptions& options);

/// The frequencies (Hz, "CYCLES/TIME" column) of the "E I G E N V A L U E   O U T P U T" block
/// of a ccx .dat file, in mode order. Empty if there is none.
std::vector<double> parse_calculix_frequencies(const std::string& dat);

struct CalculixRun {
  bool ok = false;
  std::string message;  ///< why not ok (with the tail of ccx's log)
  std::string version;  ///< e.g. "2.20"
  std::vector<double> frequencies_hz;
  double seconds = 0.0;  ///< wall time of the ccx analysis run (not of the version query)
};

/// Writes `deck` to a fresh temporary directory, runs `ccx` there (single-threaded), parses the
/// .dat file and removes the directory (kept, and named in `message`, when the environment
/// variable PKMFE_CCX_KEEP is set).
CalculixRun run_calculix(const std::string& ccx, const std::string& deck);

}  // namespace pkmfe::validation
