#include "enactive/seen_objects.hpp"

#include <algorithm>
#include <stdexcept>

namespace cubsim::enactive {

std::vector<SeenObject> parse_seen_objects(const std::vector<double>& values) {
  if (values.empty()) return {};
  const auto count = static_cast<size_t>(values[0]);
  if (values[0] < 0 || values.size() != 1 + count * kObjectFields)
    throw std::invalid_argument("a /vision/objects message of " + std::to_string(values.size()) +
                                " values does not hold the " + std::to_string(count) +
                                " objects it counts (10 values each)");
  std::vector<SeenObject> out(count);
  for (size_t i = 0; i < count; ++i) {
    const double* v = values.data() + 1 + i * kObjectFields;
    out[i] = {v[0], v[1], v[2], {v[3], v[4], v[5]}, static_cast<int>(v[6]), v[7], v[8], v[9]};
  }
  return out;
}

std::array<double, 7> attention_features(const SeenObject& o, size_t object_count,
                                         double image_area, double max_depth, int max_objects) {
  const auto unit = [](double v) { return std::clamp(v, 0.0, 1.0); };
  return {unit(o.image_x),           unit(o.image_y),
          unit(o.depth / max_depth), unit(o.hue / 360.0),
          unit(o.roundness),         unit(static_cast<double>(object_count) / max_objects),
          unit(o.area / image_area)};
}

std::optional<size_t> select_object(const std::vector<SeenObject>& objects,
                                    const std::vector<std::string>& colours,
                                    const ObjectName& name) {
  const auto colour = std::find(colours.begin(), colours.end(), name.colour);
  if (colour == colours.end()) return std::nullopt;
  const int index = static_cast<int>(colour - colours.begin());
  std::vector<size_t> candidates;
  for (size_t i = 0; i < objects.size(); ++i)
    if (objects[i].colour == index) candidates.push_back(i);
  if (candidates.empty()) return std::nullopt;
  const auto by = [&](auto field) {
    return [&objects, field](size_t a, size_t b) { return field(objects[a]) < field(objects[b]); };
  };
  const auto roundness = [](const SeenObject& o) { return o.roundness; };
  const auto area = [](const SeenObject& o) { return o.area; };
  if (name.shape == "ball" || name.shape == "cube") {
    const bool ball = name.shape == "ball";
    if (candidates.size() == 1) {  // a lone object only when its roundness does not rule it out
      const double r = objects[candidates[0]].roundness;
      if (ball ? r < kLeastBallRoundness : r > kMostCubeRoundness) return std::nullopt;
    }
    return ball ? *std::max_element(candidates.begin(), candidates.end(), by(roundness))
                : *std::min_element(candidates.begin(), candidates.end(), by(roundness));
  }
  return *std::max_element(candidates.begin(), candidates.end(), by(area));
}

}  // namespace cubsim::enactive
