#include "keyframes.hpp"

#include <sstream>
#include <stdexcept>

namespace pick_and_place {

Schedule::Schedule(std::vector<Keyframe> keys) : keys_(std::move(keys)) {
  if (keys_.size() < 2) throw std::invalid_argument("the routine needs at least two keyframes");
  for (size_t k = 1; k < keys_.size(); ++k)
    if (!(keys_[k].time > keys_[k - 1].time))
      throw std::invalid_argument("keyframe " + std::to_string(k) +
                                  " (t = " + std::to_string(keys_[k].time) +
                                  " s) is not later than the one before it");
}

Keyframe Schedule::at(double t) const {
  if (t <= keys_.front().time) return keys_.front();
  if (t >= keys_.back().time) return keys_.back();
  size_t k = 1;
  while (keys_[k].time < t) ++k;
  const Keyframe& a = keys_[k - 1];
  const Keyframe& b = keys_[k];
  const double s = (t - a.time) / (b.time - a.time);
  Keyframe out = a;
  out.time = t;
  out.phase = b.phase;
  for (int i = 0; i < 3; ++i) out.torso[i] = a.torso[i] + s * (b.torso[i] - a.torso[i]);
  for (int i = 0; i < kArmMotors; ++i) out.arm[i] = a.arm[i] + s * (b.arm[i] - a.arm[i]);
  return out;
}

Keyframe parse_keyframe(const std::string& text) {
  std::istringstream in(text);
  Keyframe k;
  in >> k.time >> k.phase;
  for (double& v : k.torso) in >> v;
  for (double& v : k.arm) in >> v;
  std::string extra;
  if (in.fail() || (in >> extra))
    throw std::invalid_argument("keyframe '" + text +
                                "' must be: time phase torso_pitch torso_roll torso_yaw and seven "
                                "arm angles (degrees)");
  return k;
}

}  // namespace pick_and_place
