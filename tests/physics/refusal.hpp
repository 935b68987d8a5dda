// Bad physics parameters must stop a run with a message naming what is wrong: the check that a
// scene's build is refused with every expected fragment in the plugin's message.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <stdexcept>
#include <string>

#include "harness.hpp"

namespace cubsim::test {

inline void expect_build_refused(
    std::initializer_list<std::pair<const std::string, std::string>> params,
    const cubsim_scene& scene, std::initializer_list<std::string> naming) {
  PhysicsHarness harness(params);
  try {
    harness.build(scene);
    ADD_FAILURE() << "the scene was accepted; expected an error naming '" << *naming.begin() << "'";
  } catch (const std::runtime_error& error) {
    for (const auto& fragment : naming)
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

}  // namespace cubsim::test
