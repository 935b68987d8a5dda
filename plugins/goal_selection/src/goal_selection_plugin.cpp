// goal_selection: once a command has been heard, maps the attended object's seven features and
// the command's parametric biases to a goal (idle, reach, grasp, drop) with the trained network,
// and publishes the four output activations and the chosen goal on /goal_selection/goal.
#include <cubsim/nn/model_file.hpp>
#include <cubsim/plugin.hpp>

#include "enactive/goal_network.hpp"
#include "enactive/heard_word.hpp"

namespace {

using cubsim::Text;
using cubsim::Vector;
using namespace cubsim::enactive;

class GoalSelectionPlugin : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    const std::string path = param<std::string>("model", "models/goal_selection.model");
    try {
      network_.emplace(cubsim::nn::load_model<cubsim::nn::Mlp>(path));
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("goal_selection: ") + e.what() +
                               " (parameter model; regenerate it as plugins/goal_selection/"
                               "README.md says)");
    }
    word_ = input<Text>("/speech/word");
    pb_ = input<Vector>("/speech/pb");
    attention_ = input<Vector>("/vision/attention");
    goal_ = output<Vector>("/goal_selection/goal");
  }

  void step(double, double) override {
    if (auto heard = word_.take_new()) hear(heard->payload.text);
    auto attention = attention_.take_new();
    if (!pb_heard_ || !attention || attention->payload.values.size() != kFeatureCount) return;
    std::array<double, kFeatureCount> features{};
    std::copy_n(attention->payload.values.begin(), kFeatureCount, features.begin());
    const Eigen::VectorXd x = goal_input(features, *pb_heard_);
    const Eigen::VectorXd y = network_->activations(x);
    const Goal goal = network_->select(x);
    Vector out;
    out.values.assign(y.data(), y.data() + y.size());
    out.names.assign(kGoalNames.begin(), kGoalNames.end());
    out.values.push_back(static_cast<double>(goal));
    out.names.emplace_back("goal");
    out.values.push_back(static_cast<double>(commands_heard_));
    out.names.emplace_back("command");
    goal_.publish(out);
    // Once per command: the sequencer acts on the first answer, and later answers (for the
    // basket, when it is attended) would only fill the log.
    if (!last_goal_) host().info("goal_selection: goal " + goal_name(goal));
    last_goal_ = goal;
    ++decisions_;
  }

  void stop() override {
    host().report("commands_heard", commands_heard_);
    host().report("decisions", decisions_);
  }

 private:
  // A recognised word makes its PB the network's speech input until the next word.
  void hear(const std::string& message) {
    const HeardWord heard = parse_heard_word(message);
    const auto pb = pb_.latest();
    if (heard.word.empty() || !pb || pb->payload.values.size() < kPbCount) return;
    pb_heard_ = Eigen::Vector2d(pb->payload.values[0], pb->payload.values[1]);
    ++commands_heard_;
    last_goal_.reset();
  }

  std::optional<GoalNetwork> network_;
  cubsim::Input<Text> word_;
  cubsim::Input<Vector> pb_, attention_;
  cubsim::Output<Vector> goal_;
  std::optional<Eigen::Vector2d> pb_heard_;
  std::optional<Goal> last_goal_;
  long commands_heard_ = 0, decisions_ = 0;
};

}  // namespace

CUBSIM_PLUGIN(GoalSelectionPlugin, "goal_selection", "1.0.0", CUBSIM_KIND_COGNITIVE,
              "Selects idle, reach, grasp or drop from the attended object and the heard command")
