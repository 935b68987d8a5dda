// A first plugin: counts its steps, watches a falling box through the physics poses port, and
// republishes the box's height on a port of its own.
#include <cubsim/plugin.hpp>

#include <algorithm>
#include <limits>

class StepCounter : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    body_ = param<std::string>("body", "box");
    poses_ = input<cubsim::Poses>("/physics/poses");
    height_ = output<cubsim::Vector>("/" + host().instance_name() + "/height");
  }

  void step(double /*sim_time*/, double /*dt*/) override {
    ++steps_;
    auto poses = poses_.latest();
    if (!poses) return;
    const auto& names = poses->payload.names;
    const auto it = std::find(names.begin(), names.end(), body_);
    if (it == names.end()) return;
    const double z = poses->payload.poses[7 * static_cast<size_t>(it - names.begin()) + 2];
    lowest_ = std::min(lowest_, z);
    height_.publish({{z}, {"z"}});
  }

  void stop() override {
    host().report("steps_seen", static_cast<double>(steps_));
    host().report("lowest_z", lowest_);
    host().report_json("compiler", std::string("\"") + compiler() + "\"");
  }

 private:
  static const char* compiler() {
#if defined(__clang__)
    return "clang";
#elif defined(__GNUC__)
    return "gcc";
#else
    return "other";
#endif
  }
  std::string body_;
  cubsim::Input<cubsim::Poses> poses_;
  cubsim::Output<cubsim::Vector> height_;
  long steps_ = 0;
  double lowest_ = std::numeric_limits<double>::infinity();
};

CUBSIM_PLUGIN(StepCounter, "step_counter", "1.0.0", CUBSIM_KIND_COGNITIVE,
              "Counts its steps and tracks a body's height")
