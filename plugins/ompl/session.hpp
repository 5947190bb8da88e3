#pragma once
// OMPL's process-wide state, handled here and nowhere else: its seed and its console.
//
// Seeds. Every ::ompl::RNG draws its own seed, when it is constructed, from one process-wide seed
// generator (RandomNumbers.cpp); the planners own their RNGs (the planner's, its samplers', its
// nearest-neighbour structure's), created while the planner is built, set up and run. OMPL's
// RNG::setSeed() is meant to be called once, before any RNG exists; in OMPL 1.5 a later call still
// reseeds the seed generator (it only logs "Random number generation already started"), so every
// RNG created after it gets a seed from a sequence that setSeed() fixes. setLocalSeed() would do
// it per instance, but the planners' RNGs are private members. Hence a Session: it takes a
// process-wide lock, then reseeds the generator with the run's seed, and the run builds, sets up
// and runs its planner while holding it. Every RNG of that planner is created after its setSeed()
// on one thread, in program order, and no other run's RNG can take a seed in between, so the same
// seed gives the same planner run inside one process as in a fresh one. Two OMPL runs in one
// process (a campaign's threads) take turns. The planner's path is then the same when the budget
// that stops it is deterministic (evaluations); a time budget stops it wherever the clock says.
//
// Console. OMPL logs to stderr (including setSeed()'s complaint above); no solver prints anything
// itself (STYLE.md), so the first Session sets OMPL's log level to LOG_NONE for the process.

#include <cstdint>
#include <mutex>

namespace columba::ompl {

class Session {
 public:
  explicit Session(std::uint64_t seed);
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

 private:
  std::unique_lock<std::mutex> lock_;
};

// The 64-bit run seed as OMPL's: the seed generator is a ranlux24_base, seeded through an LCG
// modulo 2147483563 and refusing 0, so seeds live in [1, 2147483562].
std::uint32_t ompl_seed(std::uint64_t seed);

}  // namespace columba::ompl
