// Test learning plugin for hot swap: an MLP from the neural-network kit learns y = sin(x) on
// line, one sample per step, x drawn from the host's random stream. Its state (weights,
// momentum, step count, and a running digest of every draw) moves across swaps; at stop it
// reports digests of all three so that runs with and without swaps can be compared.
//
// Compile definitions: LEARNER_VERSION (the version string), STATE_VERSION (what it writes) and
// OLDEST_STATE_VERSION (the oldest it reads), so the test builds copies that differ visibly.
#include <cmath>
#include <cstring>
#include <cubsim/nn/mlp.hpp>
#include <cubsim/plugin.hpp>
#include <cubsim/state.hpp>
#include <fstream>
#include <optional>
#include <string>

namespace {

constexpr const char* kName = "swap_learner";

// FNV-1a over raw bytes: equal digests mean bit-identical values.
uint64_t digest(uint64_t hash, const void* data, size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 1099511628211ULL;
  return hash;
}
constexpr uint64_t kDigestStart = 14695981039346656037ULL;

class SwapLearner : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    hidden_ = param<int>("hidden", 8);
    rate_ = param<double>("learning_rate", 0.05);
    cubsim::nn::Rng rng(host().random_u64());
    mlp_.emplace(std::vector<int>{1, hidden_, 1}, cubsim::nn::Activation::Tanh,
                 cubsim::nn::Activation::Linear, rng);
  }

  // Tells a test watching the run that the library is loaded (a loaded machine may take a
  // while to get here, and a file replaced before this point is simply the one loaded).
  void start() override { std::ofstream(host().output_dir() + "/started") << "1\n"; }

  void step(double, double) override {
    const double x = 2 * M_PI * (host().random_uniform() - 0.5);
    draws_ = digest(draws_, &x, sizeof x);
    Eigen::VectorXd input(1), target(1);
    input << x;
    target << std::sin(x);
    error_ = mlp_->train(input, target, rate_, 0.5);
    ++steps_;
  }

  std::vector<uint8_t> save_state() override {
    cubsim::StateWriter out(kName, STATE_VERSION);
    mlp_->save(out);
    out.put(steps_);
    out.put(draws_);
    out.put(error_);
    return out.bytes();
  }

  void load_state(const std::vector<uint8_t>& state) override {
    cubsim::StateReader in(state, kName, OLDEST_STATE_VERSION, STATE_VERSION);
    mlp_.emplace(cubsim::nn::Mlp::load(in));
    steps_ = in.get<uint64_t>();
    draws_ = in.get<uint64_t>();
    error_ = in.get<double>();
  }

  void stop() override {
    uint64_t weights = kDigestStart;
    for (const Eigen::MatrixXd& w : mlp_->weights())
      weights = digest(weights, w.data(), static_cast<size_t>(w.size()) * sizeof(double));
    // Digests as strings: JSON numbers would lose bits above 2^53.
    report("weights_digest", "\"" + std::to_string(weights) + "\"");
    report("draws_digest", "\"" + std::to_string(draws_) + "\"");
    report("training_steps", std::to_string(steps_));
    report("last_error", std::to_string(error_));
    report("version", std::string("\"") + LEARNER_VERSION + "\"");
  }

 private:
  void report(const char* key, const std::string& json) { host().report_json(key, json); }

  int hidden_ = 8;
  double rate_ = 0.05;
  std::optional<cubsim::nn::Mlp> mlp_;
  uint64_t steps_ = 0;
  uint64_t draws_ = kDigestStart;
  double error_ = 0;
};

}  // namespace

CUBSIM_PLUGIN(SwapLearner, kName, LEARNER_VERSION, CUBSIM_KIND_COGNITIVE,
              "Online MLP regression of sin(x) whose state survives hot swaps (test plugin)")
