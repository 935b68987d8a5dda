// What really happened, from the simulator's truth (allowed in the evaluation only): whether an
// object is in the basket, touched or held by the hand, or fixated by the left eye.
#pragma once

#include <array>
#include <cubsim/messages.hpp>
#include <set>
#include <string>
#include <vector>

namespace enactive_eval {

using Pose = std::array<double, 7>;  // x y z qw qx qy qz

struct Basket {
  Pose pose{};                            // its floor's centre
  double inner_x = 0.14, inner_y = 0.14;  // inside width and depth, m
  double height = 0.10;                   // how far above the floor "inside" reaches, m
};

bool in_basket(const Pose& object, const Basket& basket);

// The hand's bodies among a contact list: names starting with one of `hand_prefixes`.
// Returns the distinct hand bodies touching `object`.
std::set<std::string> hand_bodies_touching(const cubsim::Contacts& contacts,
                                           const std::string& object,
                                           const std::vector<std::string>& hand_prefixes);

// Pixel distance from the image centre of a world point seen by a camera image's pose and
// intrinsics (camera z forward, x right, y down); negative when behind the camera.
double pixels_from_centre(const cubsim::Image& camera, const std::array<double, 3>& point);

}  // namespace enactive_eval
