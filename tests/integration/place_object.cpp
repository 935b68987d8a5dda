// Test plugin: at `at` seconds puts `object` at `xyz`, at rest, and tries the same with the
// robot link `link`; reports where the object is a tick later and whether the link was refused.
#include <cubsim/plugin.hpp>
#include <string>

class PlaceObject : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;
  void configure() override {
    at_ = param<double>("at", 0.5);
    object_ = host().find_body(param<std::string>("object", "ball"));
    link_ = host().find_body(param<std::string>("link", "pendulum/arm"));
    const auto xyz = param<std::vector<double>>("xyz", {1, 2, 3});
    target_ = {xyz.at(0), xyz.at(1), xyz.at(2), 1, 0, 0, 0};
  }
  void step(double t, double) override {
    if (placed_ && !reported_) {
      const cubsim::Pose p = host().body_pose(object_);
      host().report("x", p[0]);
      host().report("y", p[1]);
      host().report("z", p[2]);
      reported_ = true;
    }
    if (placed_ || t < at_) return;
    host().place_body(object_, target_);
    try {
      host().place_body(link_, target_);
      host().report("link_refused", 0.0);
    } catch (const std::exception&) {
      host().report("link_refused", 1.0);
    }
    placed_ = true;
  }

 private:
  double at_ = 0;
  int32_t object_ = -1, link_ = -1;
  cubsim::Pose target_{};
  bool placed_ = false, reported_ = false;
};

CUBSIM_PLUGIN(PlaceObject, "place_object", "1.0.0", CUBSIM_KIND_EXPERIMENT,
              "Moves an object with the place_body host service (test plugin)")
