#pragma once
// Seeded randomness. Every random thing in GazeLab draws from a Random made from an explicit
// seed, so one seed gives one session, bit for bit. Sub-streams are derived by name so that
// adding a draw in one part of the simulator does not shift the draws of another.
#include <cstdint>
#include <random>
#include <string_view>

namespace gazelab {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed), seed_(seed) {}

  // An independent stream for a named part (e.g. "participant", "kinect.noise").
  Random derive(std::string_view name) const;

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
  double normal(double mean, double stddev) { return std::normal_distribution<double>(mean, stddev)(engine_); }
  int uniformInt(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
  double exponential(double rate) { return std::exponential_distribution<double>(rate)(engine_); }
  bool bernoulli(double p) { return uniform(0.0, 1.0) < p; }
  std::uint64_t next() { return engine_(); }
  std::uint64_t seed() const { return seed_; }

 private:
  std::mt19937_64 engine_;
  std::uint64_t seed_;
};

}  // namespace gazelab
