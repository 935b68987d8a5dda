// The physics tests' lever: a 0.5 kg bar 0.3 m long (its centre 0.15 m out along x) on a
// hinge about y at (0, 0, 0.14), link "arm/lever" of a one-joint robot, so that it falls about
// the hinge onto whatever lies beside it.
#pragma once

#include "scene_builder.hpp"

namespace cubsim::test {

// Adds the lever's link and returns its index; the caller makes the hinge ("arm", "pivot").
inline int32_t add_lever(SceneBuilder& builder) {
  LinkSpec lever = link_at("arm", "lever", at(0, 0, 0.14), 0.5);
  lever.com = {0.15, 0, 0};
  Shape bar = box(0.3, 0.04, 0.02);
  bar.pose = at(0.15, 0, 0);
  lever.shapes = {bar};
  return builder.link(lever);
}

}  // namespace cubsim::test
