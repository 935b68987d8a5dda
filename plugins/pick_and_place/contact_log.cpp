#include "contact_log.hpp"

#include <algorithm>
#include <sstream>

namespace pick_and_place {

ContactLog::ContactLog(std::string robot, std::map<std::string, std::string> objects)
    : robot_prefix_(std::move(robot) + "/") {
  for (const auto& [role, body] : objects) role_of_[body] = role;
}

void ContactLog::add(const cubsim::Contacts& contacts, double time, double dt) {
  std::map<std::pair<std::string, std::string>, double> force;  // (role, link) -> N this step
  for (const cubsim::Contact& c : contacts.contacts) {
    for (const auto& [mine, other] :
         {std::pair(&c.body_a, &c.body_b), std::pair(&c.body_b, &c.body_a)}) {
      if (!mine->starts_with(robot_prefix_)) continue;
      const auto role = role_of_.find(*other);
      if (role == role_of_.end()) continue;
      force[{role->second, mine->substr(robot_prefix_.size())}] += c.normal_force;
    }
  }
  for (const auto& [key, newtons] : force) {
    auto [it, added] = spans_[key.first].try_emplace(key.second);
    if (added) it->second.first = time;
    it->second.seconds += dt;
    it->second.max_force = std::max(it->second.max_force, newtons);
  }
}

std::string ContactLog::json() const {
  std::ostringstream out;
  out.precision(4);
  out << "{";
  bool first_role = true;
  for (const auto& [role, links] : spans_) {
    out << (first_role ? "" : ",") << "\"" << role << "\":{";
    first_role = false;
    bool first_link = true;
    for (const auto& [link, span] : links) {
      out << (first_link ? "" : ",") << "\"" << link << "\":{\"first_s\":" << span.first
          << ",\"seconds\":" << span.seconds << ",\"max_force_n\":" << span.max_force << "}";
      first_link = false;
    }
    out << "}";
  }
  out << "}";
  return out.str();
}

}  // namespace pick_and_place
