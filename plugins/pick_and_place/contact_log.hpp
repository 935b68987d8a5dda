// Which robot links touched which objects, and for how long: the ground truth that tells a
// blocked arm (pressing on the table) from a grasp (palms on the cube).
#pragma once

#include <cubsim/messages.hpp>
#include <map>
#include <string>

namespace pick_and_place {

struct TouchSpan {
  double first = 0;      // s, first time the pair touched
  double seconds = 0;    // total time in contact
  double max_force = 0;  // N, largest summed normal force in one step
};

class ContactLog {
 public:
  // robot: the robot's name (its links are "<robot>/<link>"); objects: the bodies to watch.
  ContactLog(std::string robot, std::map<std::string, std::string> objects);

  // Adds one plugin step (dt seconds) of contacts.
  void add(const cubsim::Contacts& contacts, double time, double dt);

  // {"table": {"l_hand": {"first_s":..,"seconds":..,"max_force_n":..}, ...}, "cube": {...}}
  std::string json() const;

 private:
  std::string robot_prefix_;
  std::map<std::string, std::string> role_of_;                     // body name -> role
  std::map<std::string, std::map<std::string, TouchSpan>> spans_;  // role -> link -> span
};

}  // namespace pick_and_place
