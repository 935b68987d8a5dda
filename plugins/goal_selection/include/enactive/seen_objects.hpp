// The objects the vision plugin reports on /vision/objects, and which of them a spoken name
// refers to. Both the task sequencer (to look at and reach the named object) and the goal
// selection trainer (to take the named object's features) use the same rule.
#ifndef CUBSIM_ENACTIVE_SEEN_OBJECTS_HPP
#define CUBSIM_ENACTIVE_SEEN_OBJECTS_HPP

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "enactive/commands.hpp"

namespace cubsim::enactive {

// One object of /vision/objects (see plugins/vision/README.md).
struct SeenObject {
  double image_x = 0, image_y = 0;  // 0-1 of the left image
  double depth = 0;                 // m
  std::array<double, 3> root{};     // centre in the robot's root frame, m
  int colour = -1;                  // index into the vision plugin's colour classes
  double hue = 0, roundness = 0, area = 0;
};

inline constexpr int kObjectFields = 10;
inline constexpr double kMostCubeRoundness = 0.93, kLeastBallRoundness = 0.85;

// The values of one /vision/objects message (count, then 10 per object). Throws
// std::invalid_argument when the count does not match the number of values.
std::vector<SeenObject> parse_seen_objects(const std::vector<double>& values);

// The seven features of /vision/attention for one object, computed as the vision plugin does
// (its defaults: 320x240 image, max_depth 1.5 m, max_objects 10).
std::array<double, 7> attention_features(const SeenObject& object, size_t object_count,
                                         double image_area = 320.0 * 240.0, double max_depth = 1.5,
                                         int max_objects = 10);

// The seen object a name refers to: of the objects of its colour class (`colours` in the vision
// plugin's order), the roundest for a ball, the least round for a cube, the largest for the
// teddy bear or any other shape. A lone object of the colour unless its roundness rules it out
// (measured: spheres 0.87-0.97, cubes 0.75-0.89 on the enactive scene; a lone blue ball must not
// be taken for the blue cube that vision missed). Nothing when no object has the colour.
std::optional<size_t> select_object(const std::vector<SeenObject>& objects,
                                    const std::vector<std::string>& colours,
                                    const ObjectName& name);

}  // namespace cubsim::enactive

#endif  // CUBSIM_ENACTIVE_SEEN_OBJECTS_HPP
