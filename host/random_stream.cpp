#include "random_stream.hpp"

#include <cmath>

namespace cubsim::host {

namespace {
uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
uint64_t fnv1a(const std::string& text) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}
}  // namespace

uint64_t derive_seed(uint64_t world_seed, const std::string& name) {
  return splitmix64(splitmix64(world_seed) ^ fnv1a(name));
}

RandomStream::RandomStream(uint64_t world_seed, const std::string& instance_name)
    : engine_(derive_seed(world_seed, instance_name)) {}

double RandomStream::uniform() {
  // 53 random bits: the same value on every platform, unlike std::uniform_real_distribution.
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double RandomStream::normal() {
  // Box–Muller, written out so that the sequence is the same with every standard library.
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u = 0;
  do u = uniform(); while (u <= 0.0);
  const double v = uniform();
  const double r = std::sqrt(-2.0 * std::log(u));
  spare_ = r * std::sin(2.0 * M_PI * v);
  has_spare_ = true;
  return r * std::cos(2.0 * M_PI * v);
}

}  // namespace cubsim::host
