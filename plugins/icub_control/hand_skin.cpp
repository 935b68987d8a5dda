#include "hand_skin.hpp"

namespace icub {

HandSkin::HandSkin(cubsim::Plugin& plugin, const std::string& port,
                   std::vector<std::string> sensors, double threshold_n)
    : sensors_(std::move(sensors)),
      threshold_(threshold_n),
      port_(plugin.output<cubsim::Vector>(port)) {
  for (const auto& s : sensors_) message_.names.push_back(s + ".on");
  for (const auto& s : sensors_) message_.names.push_back(s + ".force");
  message_.values.assign(message_.names.size(), 0.0);
}

void HandSkin::publish(const cubsim::Vector& touch) {
  if (index_.empty())
    for (size_t i = 0; i < touch.names.size(); ++i) index_[touch.names[i]] = i;
  const size_t n = sensors_.size();
  for (size_t i = 0; i < n; ++i) {
    const auto found = index_.find(sensors_[i]);
    const double force = found != index_.end() && found->second < touch.values.size()
                             ? touch.values[found->second]
                             : 0.0;
    message_.values[i] = force > threshold_ ? 1.0 : 0.0;
    message_.values[n + i] = force;
  }
  port_.publish(message_);
}

}  // namespace icub
