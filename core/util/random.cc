#include "util/random.h"

namespace gazelab {

namespace {
// FNV-1a then splitmix64: a stable hash of the stream name mixed with the parent seed.
std::uint64_t mix(std::uint64_t seed, std::string_view name) {
  std::uint64_t h = 1469598103934665603ull;
  for (char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  std::uint64_t z = seed ^ h;
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}
}  // namespace

Random Random::derive(std::string_view name) const { return Random(mix(seed_, name)); }

}  // namespace gazelab
