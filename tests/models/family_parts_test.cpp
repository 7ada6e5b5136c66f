/// The structure check the families' in-place updates share.
#include <gtest/gtest.h>

#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/detail/family_parts.hpp>
#include <pkmfe/models/rrr3_planar.hpp>
#include <string>

namespace pkmfe {
namespace {

TEST(FamilyParts, RequireModelShapeChecksEveryCountAndName) {
  const Rrr3Planar f;
  const Model m = f.build(f.home_pose());
  const detail::ModelShape shape{m.nodes().size(),
                                 m.bodies().size(),
                                 m.beams().size(),
                                 m.joints().size(),
                                 0,
                                 "base.O1",
                                 17,
                                 "platform.M3",
                                 0,
                                 "leg1.R1",
                                 1,
                                 "platform"};
  EXPECT_NO_THROW(detail::require_model_shape(m, "rrr3_planar", shape));
  detail::ModelShape unchecked = shape;  // negative indices: names not checked
  unchecked.node = unchecked.last_node = unchecked.joint = unchecked.body = -1;
  EXPECT_NO_THROW(detail::require_model_shape(m, "rrr3_planar", unchecked));
  int rejected = 0;
  for (int variant = 0; variant < 10; ++variant) {
    detail::ModelShape s = shape;
    switch (variant) {
      case 0:
        ++s.nodes;
        break;
      case 1:
        ++s.bodies;
        break;
      case 2:
        ++s.beams;
        break;
      case 3:
        ++s.joints;
        break;
      case 4:
        s.node_name = "base.O2";
        break;
      case 5:
        s.last_node_name = "platform.M2";
        break;
      case 6:
        s.joint_name = "leg1.R2";
        break;
      case 7:
        s.body_name = "base";
        break;
      case 8:
        s.last_node = static_cast<int>(m.nodes().size());
        break;  // past the end
      default:
        s.body = 5;
        break;
    }
    try {
      detail::require_model_shape(m, "rrr3_planar", s);
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), "family 'rrr3_planar': update(): model structure differs");
      ++rejected;
    }
  }
  EXPECT_EQ(rejected, 10);
}

}  // namespace
}  // namespace pkmfe
