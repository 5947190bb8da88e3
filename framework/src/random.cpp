#include "columba/random.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "columba/vector_math.hpp"

namespace columba {

namespace {

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// splitmix64's generator step, for expanding a seed into xoshiro's 256-bit state.
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

using State = std::array<std::uint64_t, 4>;

// One xoshiro256++ step of a single generator (the reference, for the jump).
void advance(State& s) {
  const std::uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
}

// The reference jump: advances a generator by 2^128 steps (the authors' polynomial).
void jump(State& s) {
  constexpr State polynomial = {0x180ec6d33cfd0abaULL, 0xd5a61266f0c9392cULL, 0xa9582618e03fc9aaULL,
                                0x39abdc4529b1661cULL};
  State jumped{};
  for (const std::uint64_t word : polynomial) {
    for (int b = 0; b < 64; ++b) {
      if ((word >> b) & 1U)
        for (int w = 0; w < 4; ++w)
          jumped[static_cast<std::size_t>(w)] ^= s[static_cast<std::size_t>(w)];
      advance(s);
    }
  }
  s = jumped;
}

}  // namespace

Random::Random(std::uint64_t seed) : seed_(seed) {
  std::uint64_t expander = seed;
  State lane;
  for (auto& word : lane) word = splitmix64(expander);
  for (int k = 0; k < kLanes; ++k) {
    for (std::size_t w = 0; w < 4; ++w) state_[w][static_cast<std::size_t>(k)] = lane[w];
    jump(lane);
  }
}

// All lanes step at once as one GCC vector of kLanes words: four SSE2 registers with the baseline
// instruction set, two AVX2 ones, one AVX-512 register (whose rotate is one instruction). (Written
// as a loop over lanes, the compiler unrolls it into scalar code instead.) Integer operations
// only, so every clone gives the same words.
using Lanes = std::uint64_t __attribute__((vector_size(8 * Random::kLanes)));

COLUMBA_VECTOR_CLONES void Random::generate(std::uint64_t* out, std::size_t steps) {
  Lanes s[4];
  std::memcpy(s, state_.data(), sizeof s);
  for (std::size_t step = 0; step < steps; ++step, out += kLanes) {
    const Lanes sum = s[0] + s[3];
    const Lanes result = ((sum << 23) | (sum >> 41)) + s[0];  // rotl(sum, 23) + s0
    std::memcpy(out, &result, sizeof result);
    const Lanes t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = (s[3] << 45) | (s[3] >> 19);  // rotl(s3, 45)
  }
  std::memcpy(state_.data(), s, sizeof s);
}

void Random::refill() {
  generate(buffer_.data(), kBufferSize / kLanes);
  next_ = 0;
}

void Random::words(std::uint64_t* out, std::size_t count) {
  const auto take_buffered = [&](std::size_t done) {
    const std::size_t n = std::min(count - done, static_cast<std::size_t>(kBufferSize - next_));
    std::memcpy(out + done, buffer_.data() + next_, n * sizeof(std::uint64_t));
    next_ += static_cast<int>(n);
    return done + n;
  };
  std::size_t done = take_buffered(0);
  const std::size_t whole = (count - done) / kLanes;
  generate(out + done, whole);
  done += whole * kLanes;
  if (done < count) {  // less than one step left: a step into the buffer, the rest kept there
    refill();
    take_buffered(done);
  }
}

std::uint64_t Random::index(std::uint64_t n) {
  // Lemire's rejection: uniform without modulo bias.
  const std::uint64_t threshold = (0 - n) % n;
  for (;;) {
    const std::uint64_t r = bits();
    if (r >= threshold) return r % n;
  }
}

// Words are converted in chunks through a small buffer on the stack, which stays in L1:
// converting in place would write doubles over the words, reading one type through another's
// storage. `convert(offset, words, n)` converts words[0 .. n) into the outputs from `offset`;
// it is inlined into each (cloned) caller, so its loop vectorises with the caller's instructions.
template <class Convert>
[[gnu::always_inline]] inline void Random::in_chunks(std::size_t count, Convert convert) {
  constexpr std::size_t kChunk = 256;
  std::array<std::uint64_t, kChunk> chunk;
  for (std::size_t from = 0; from < count; from += kChunk) {
    const std::size_t n = std::min(kChunk, count - from);
    words(chunk.data(), n);
    convert(from, chunk.data(), n);
  }
}

namespace {

// +1.0 when bit `bit` of the word is set, −1.0 otherwise: the bit moved into the sign of -1.0, bit
// operations only, so it vectorises.
template <int bit>
double sign_of_bit(std::uint64_t word) {
  return std::bit_cast<double>(0xbff0000000000000ULL ^ ((word << (63 - bit)) & (1ULL << 63)));
}

}  // namespace

COLUMBA_VECTOR_CLONES void Random::uniform(std::span<double> out) {
  in_chunks(out.size(), [out](std::size_t from, const std::uint64_t* w, std::size_t n) {
    for (std::size_t j = 0; j < n; ++j) out[from + j] = to_unit(w[j]);
  });
}

COLUMBA_VECTOR_CLONES void Random::signs(std::span<double> out) {
  in_chunks(out.size(), [out](std::size_t from, const std::uint64_t* w, std::size_t n) {
    for (std::size_t j = 0; j < n; ++j) out[from + j] = sign_of_bit<63>(w[j]);
  });
}

COLUMBA_VECTOR_CLONES void Random::uniform_with_signs(std::span<double> u, std::span<double> sign) {
  in_chunks(u.size(), [u, sign](std::size_t from, const std::uint64_t* w, std::size_t n) {
    for (std::size_t j = 0; j < n; ++j) {
      u[from + j] = to_unit(w[j]);
      sign[from + j] = sign_of_bit<kSpareBit>(w[j]);
    }
  });
}

COLUMBA_VECTOR_CLONES void Random::uniform_positive(std::span<double> out) {
  in_chunks(out.size(), [out](std::size_t from, const std::uint64_t* w, std::size_t n) {
    for (std::size_t j = 0; j < n; ++j) out[from + j] = 1.0 - to_unit(w[j]);
  });
}

COLUMBA_VECTOR_CLONES void Random::uniform(std::span<double> out, double low, double high) {
  in_chunks(out.size(), [out, low, high](std::size_t from, const std::uint64_t* w, std::size_t n) {
    for (std::size_t j = 0; j < n; ++j) out[from + j] = low + (high - low) * to_unit(w[j]);
  });
}

namespace {

// One Box-Muller pair from u1 in (0, 1] and u2 in [0, 1).
void box_muller(double u1, double u2, double& first, double& second) {
  const double radius = std::sqrt(-2.0 * math::log_positive(u1));
  double s = 0, c = 0;
  math::sin_cos_turn(u2, s, c);
  first = radius * c;
  second = radius * s;
}

}  // namespace

double Random::normal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  const double u1 = uniform_positive();
  const double u2 = uniform();
  double first = 0;
  box_muller(u1, u2, first, spare_normal_);
  has_spare_normal_ = true;
  return first;
}

void Random::normal(std::span<double> out) {
  std::size_t i = 0;
  if (has_spare_normal_ && !out.empty()) out[i++] = normal();
  // Pairs: draw 2 uniforms per pair into the output itself, then turn each pair into normals.
  const std::size_t pairs = (out.size() - i) / 2;
  const std::span<double> block = out.subspan(i, 2 * pairs);
  uniform(block);
  for (std::size_t p = 0; p < pairs; ++p) {
    const double u1 = 1.0 - block[2 * p], u2 = block[2 * p + 1];
    box_muller(u1, u2, block[2 * p], block[2 * p + 1]);
  }
  if (i + 2 * pairs < out.size()) out.back() = normal();
}

Random Random::substream(std::uint64_t item) const {
  return Random(mix64(mix64(seed_) ^ mix64(item + 0x632be59bd9b4e019ULL)));
}

std::uint64_t mix64(std::uint64_t value) {
  value += 0x9e3779b97f4a7c15ULL;
  value = (value ^ (value >> 30)) * 0xbf58476d1ce4e5b9ULL;
  value = (value ^ (value >> 27)) * 0x94d049bb133111ebULL;
  return value ^ (value >> 31);
}

std::uint64_t hash_text(std::string_view text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::uint64_t derive_seed(std::uint64_t master, std::initializer_list<std::string_view> labels,
                          std::uint64_t index) {
  std::uint64_t seed = mix64(master);
  for (const auto label : labels) seed = mix64(seed ^ hash_text(label));
  return mix64(seed ^ mix64(index));
}

}  // namespace columba
