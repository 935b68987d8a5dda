// Test plugin: pushes a robot's joints with random torques from its own random stream, so that
// a run's trajectory depends on the world seed.
#include <cubsim/plugin.hpp>

class RandomPush : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;
  void configure() override {
    torque_ = param<double>("torque", 0.5);
    joints_ = param<std::vector<std::string>>("joints", {"hinge"});
    command_ = output<cubsim::JointCommand>(param<std::string>("port", "/pendulum/command"));
  }
  void step(double, double) override {
    cubsim::JointCommand c;
    c.names = joints_;
    for (size_t i = 0; i < joints_.size(); ++i) {
      c.modes.push_back(CUBSIM_JOINT_MODE_TORQUE);
      c.values.push_back(torque_ * host().random_normal());
    }
    command_.publish(c);
  }

 private:
  double torque_ = 0;
  std::vector<std::string> joints_;
  cubsim::Output<cubsim::JointCommand> command_;
};

CUBSIM_PLUGIN(RandomPush, "random_push", "1.0.0", CUBSIM_KIND_COGNITIVE,
              "Random joint torques from the plugin's random stream (test plugin)")
