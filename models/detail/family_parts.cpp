#include <pkmfe/models/detail/family_parts.hpp>

namespace pkmfe::detail {

Actuation actuation_from_mode(int mode) {
  return mode == 0 ? Actuation::passive : (mode == 1 ? Actuation::locked : Actuation::elastic);
}

void add_fx_1000N_load_case(Model& m) {
  LoadCase lc;
  lc.name = "fx_1000N";
  lc.loads.push_back({DofOwner::body(*m.find_body("platform")), Vec3(1000.0, 0, 0), Vec3::Zero()});
  m.add_load_case(lc);
}

}  // namespace pkmfe::detail
