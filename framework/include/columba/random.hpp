#pragma once
// The random engine of a run, and seed derivation.
//
// Every random number a solver uses comes from its run's Random, seeded from one 64-bit seed; the
// evaluator never draws any. The conversions to floating point are written here rather than taken
// from <random>'s distributions, whose algorithms differ between standard libraries, so a seed
// gives the same stream on every platform.

#include <cstdint>
#include <initializer_list>
#include <random>
#include <string_view>

namespace columba {

class Random {
 public:
  explicit Random(std::uint64_t seed) : seed_(seed), engine_(seed) {}

  std::uint64_t seed() const { return seed_; }
  std::uint64_t bits() { return engine_(); }

  // U[0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // U(0, 1]: never 0, so safe under log(1/m).
  double uniform_positive() { return 1.0 - uniform(); }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  // +1 or -1 with equal probability.
  int sign() { return (engine_() >> 63) != 0 ? 1 : -1; }
  // Uniform integer in [0, n), by rejection (no modulo bias).
  std::uint64_t index(std::uint64_t n);
  // Standard normal, Box-Muller (one value per call; the second is discarded for simplicity).
  double normal();

 private:
  std::uint64_t seed_;
  std::mt19937_64 engine_;
};

// A well-mixed 64-bit hash step (splitmix64's finaliser).
std::uint64_t mix64(std::uint64_t value);

// FNV-1a of a text: a fixed, platform-independent hash (std::hash is neither), for seeds and for
// fingerprints that must be the same on every machine.
std::uint64_t hash_text(std::string_view text);

// A seed derived from a master seed and labels: campaigns derive one seed per run from the master
// seed, the problem label, the pipeline label and the run index, so that adding a pipeline never
// changes another's seeds. Pipelines derive one per stage.
std::uint64_t derive_seed(std::uint64_t master, std::initializer_list<std::string_view> labels,
                          std::uint64_t index = 0);

}  // namespace columba
