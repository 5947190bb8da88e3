#pragma once
// The random engine of a run, and seed derivation.
//
// Every random number a solver uses comes from its run's Random, seeded from one 64-bit seed; the
// evaluator never draws any. A swarm draws a few numbers per coordinate per iteration, so drawing
// them costs as much as a cheap cost function: the engine is built to be drawn from in blocks.
//
// The stream. Random runs kLanes xoshiro256++ generators (Blackman & Vigna 2019) side by side, in
// structure-of-arrays form so that one step of all lanes compiles to a few vector instructions
// even with the baseline x86-64 instruction set. Lane 0 starts from the seed expanded by splitmix64
// (the authors' recommended seeding); lane k is lane 0 advanced by k jumps of 2^128 steps, so the
// lanes never overlap within 2^128 draws each. The stream of 64-bit words is the lanes' outputs
// interleaved: step 0 of lanes 0..7, then step 1 of lanes 0..7, and so on. Eight lanes rather than
// four: one lane's step depends on its previous one, so a step of all lanes is bound by that
// chain's latency, and two or four independent vectors of lanes fill the time it leaves idle. Every
// draw, one at a time or a block at once, takes the next words of that one stream, so
//
//     random.uniform(block)   gives the same numbers as   for (x : block) x = random.uniform();
//
// and a solver may switch between the two without changing its results.
//
// The conversions to floating point are written here rather than taken from <random>'s
// distributions, whose algorithms differ between standard libraries; they are plain integer and
// IEEE arithmetic, so a seed gives the same numbers on every machine. (A run's other arithmetic,
// through libm's exp or a problem's own functions, may still differ between machines whose libm
// picks other code paths; on one machine and one build, same seed ⇒ same bits.)
//
// Parallel draws. Results must not depend on the thread count, so solvers draw on the calling
// thread, in a fixed order. Code that must draw inside parallel work takes one substream per work
// item, `random.substream(item)`, indexed by the item and never by the thread.

#include <array>
#include <bit>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string_view>

namespace columba {

class Random {
 public:
  static constexpr int kLanes = 8;
  // Words generated per refill of the scalar buffer: 16 steps of every lane.
  static constexpr int kBufferSize = 16 * kLanes;
  // The word bit uniform_with_signs() takes its sign from (below the 52 bits of U[0, 1)).
  static constexpr int kSpareBit = 11;

  explicit Random(std::uint64_t seed);

  std::uint64_t seed() const { return seed_; }

  // The next 64-bit word of the stream.
  std::uint64_t bits() {
    if (next_ == kBufferSize) refill();
    return buffer_[next_++];
  }

  // U[0, 1): the top 52 bits of a word as the mantissa of a number in [1, 2), minus 1. Exact, and
  // unlike a multiplication of a 64-bit integer it vectorises with baseline SSE2.
  double uniform() { return to_unit(bits()); }
  // U(0, 1]: never 0, so safe under log(m).
  double uniform_positive() { return 1.0 - uniform(); }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  // +1 or -1 with equal probability: the top bit of a word (so sign() is +1 exactly when the
  // uniform() of the same word would be >= 0.5).
  int sign() { return (bits() >> 63) != 0 ? 1 : -1; }
  // Uniform integer in [0, n), by rejection (no modulo bias).
  std::uint64_t index(std::uint64_t n);
  // Standard normal, by Box-Muller; both values of a pair are used, one per call.
  double normal();

  // Block draws: the same numbers as one scalar call per element, in order, several times faster.
  void uniform(std::span<double> out);
  void uniform_positive(std::span<double> out);
  void uniform(std::span<double> out, double low, double high);
  // +1.0 or -1.0 with equal probability: the values of n scalar sign() calls.
  void signs(std::span<double> out);
  // u[j] ~ U[0, 1) and sign[j] = ±1 from one word each: u[j] is uniform() of the word and the sign
  // is its bit kSpareBit, one of the 12 low bits the conversion to U[0, 1) drops, so the two are
  // independent and a pair costs one word instead of two. u and sign have the same size.
  void uniform_with_signs(std::span<double> u, std::span<double> sign);
  // Standard normals, Box-Muller on pairs of uniforms, with columba's own log, sqrt and sincos
  // (no libm), so the block form agrees with normal() bit for bit.
  void normal(std::span<double> out);

  // An independent generator for work item `item`: seeded from this one's seed and the item, not
  // from its current state, so it does not depend on how much was drawn before.
  Random substream(std::uint64_t item) const;

  // The word to U[0, 1) conversion, for code that converts words it drew itself.
  static double to_unit(std::uint64_t word) {
    return std::bit_cast<double>((word >> 12) | 0x3ff0000000000000ULL) - 1.0;
  }

 private:
  // Writes `steps` steps of every lane to out[0 .. steps * kLanes), in stream order.
  void generate(std::uint64_t* out, std::size_t steps);
  void refill();
  // Takes `count` words from the buffer first, then generates whole steps straight into `out`.
  void words(std::uint64_t* out, std::size_t count);
  // Draws `count` words a chunk at a time and hands each chunk to convert (random.cpp).
  template <class Convert>
  void in_chunks(std::size_t count, Convert convert);

  std::uint64_t seed_;
  // state_[w][k]: word w of lane k's xoshiro256++ state.
  alignas(64) std::array<std::array<std::uint64_t, kLanes>, 4> state_{};
  alignas(64) std::array<std::uint64_t, kBufferSize> buffer_{};
  int next_ = kBufferSize;
  double spare_normal_ = 0.0;
  bool has_spare_normal_ = false;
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
