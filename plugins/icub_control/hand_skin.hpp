// The skin of one hand, /<robot>/skin/<side>_hand: for each of the hand's touch sensors (palm,
// thumb, index, middle, ring, little, as the part map lists them) an on/off flag, then the
// normal force in N. Names: "<sensor>.on" for the first half, "<sensor>.force" for the second.
#pragma once

#include <cubsim/plugin.hpp>
#include <map>
#include <string>
#include <vector>

namespace icub {

class HandSkin {
 public:
  // sensors: the touch sensors' names on this hand, in the part map's order.
  HandSkin(cubsim::Plugin& plugin, const std::string& port, std::vector<std::string> sensors,
           double threshold_n);

  // touch: the physics backend's /<robot>/touch message (names = sensor names, values = N).
  void publish(const cubsim::Vector& touch);

 private:
  std::vector<std::string> sensors_;
  double threshold_;
  std::map<std::string, size_t> index_;  // sensor name -> position in the touch message
  cubsim::Output<cubsim::Vector> port_;
  cubsim::Vector message_;
};

}  // namespace icub
