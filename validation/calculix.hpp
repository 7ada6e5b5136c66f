#pragma once
/// \file calculix.hpp
/// CalculiX (ccx, G. Dhondt, http://www.calculix.de; Debian package calculix-ccx) as an
/// independent FE peer: an input-deck generator for a rigid-jointed frame described by a pkmfe
/// Model, a runner, and a parser of the eigenfrequencies in ccx's .dat output.
///
/// Only frames: beams (B31 elements, *BEAM SECTION SECTION=RECT) and supports (*BOUNDARY). No
/// joints, rigid bodies, springs or point masses: ccx 2.20 expands beam elements into 3D solids
/// and silently ignores equations written on beam rotational dofs, so joints would not be
/// modelled faithfully.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "models/model.hpp"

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

/// The frequencies (Hz, "CYCLES/TIME" column) of the "E I G E N V A L U E   O U T P U T" block
/// of a ccx .dat file, in mode order. Empty if there is none.
std::vector<double> parse_calculix_frequencies(const std::string& dat);

struct CalculixRun {
  bool ok = false;
  std::string message;  ///< why not ok (with the tail of ccx's log)
  std::string version;  ///< e.g. "2.20"
  std::vector<double> frequencies_hz;
};

/// Writes `deck` to a fresh temporary directory, runs `ccx` there (single-threaded), parses the
/// .dat file and removes the directory.
CalculixRun run_calculix(const std::string& ccx, const std::string& deck);

}  // namespace pkmfe::validation
