// One seeded random stream per plugin instance, derived from the world seed and the instance
// name, so that runs are bit-identical for the same seed and adding a plugin does not shift the
// streams of the others.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace cubsim::host {

class RandomStream {
 public:
  RandomStream(uint64_t world_seed, const std::string& instance_name);
  uint64_t next_u64() { return engine_(); }
  double uniform();  // [0, 1)
  double normal();   // N(0, 1)

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0;
};

uint64_t derive_seed(uint64_t world_seed, const std::string& name);

}  // namespace cubsim::host
