// Test plugin for batch runs: reports a number drawn from its random stream (so each seed gives
// its own results) and segfaults mid-run when its first draw equals `crash_on`, which the test
// computes for one chosen seed.
#include <cubsim/plugin.hpp>
#include <string>

class SeededCrasher : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;
  void configure() override {
    const std::string crash_on = param<std::string>("crash_on", "");
    first_draw_ = host().random_u64();
    crash_ = !crash_on.empty() && std::stoull(crash_on) == first_draw_;
    fraction_ = host().random_uniform();
  }
  void step(double, double) override {
    if (crash_ && ++steps_ == 10) {
      volatile int* nowhere = nullptr;
      *nowhere = 1;
    }
  }
  void stop() override {
    host().report("draw", fraction_);
    host().report_json("lucky", fraction_ < 0.5 ? "true" : "false");
  }

 private:
  uint64_t first_draw_ = 0;
  bool crash_ = false;
  double fraction_ = 0;
  int steps_ = 0;
};

CUBSIM_PLUGIN(SeededCrasher, "seeded_crasher", "1.0.0", CUBSIM_KIND_COGNITIVE,
              "Reports a seeded draw; segfaults on one chosen seed (test plugin)")
