// Bad physics parameters must stop a run with a message naming what is wrong: the checks that the
// plugin's configuration, or a scene's build, is refused with every expected fragment in the
// plugin's message.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <stdexcept>
#include <string>

#include "harness.hpp"

namespace cubsim::test {

using PhysicsParams = std::initializer_list<std::pair<const std::string, std::string>>;

// "name = value, ..." for a failure message.
inline std::string listed(PhysicsParams params) {
  std::string text;
  for (const auto& [name, value] : params)
    text += (text.empty() ? "" : ", ") + name + " = \"" + value + "\"";
  return text;
}

inline void expect_configure_refused(PhysicsParams params,
                                     std::initializer_list<std::string> naming) {
  PhysicsHarness harness(params);
  try {
    harness.configure();
    ADD_FAILURE() << listed(params) << " was accepted; expected an error naming '"
                  << *naming.begin() << "'";
  } catch (const std::runtime_error& error) {
    for (const auto& fragment : naming)
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

inline void expect_configure_refused(PhysicsParams params, const std::string& naming) {
  expect_configure_refused(params, {naming});
}

inline void expect_build_refused(PhysicsParams params, const cubsim_scene& scene,
                                 std::initializer_list<std::string> naming) {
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
