#include "session.hpp"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "columba/random.hpp"

namespace columba::ompl {

namespace {

std::mutex& ompl_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

std::uint32_t ompl_seed(std::uint64_t seed) {
  return static_cast<std::uint32_t>(1 + mix64(seed) % 2147483562u);
}

Session::Session(std::uint64_t seed) : lock_(ompl_mutex()) {
  static std::once_flag silenced;
  std::call_once(silenced, [] { ::ompl::msg::setLogLevel(::ompl::msg::LOG_NONE); });
  ::ompl::RNG::setSeed(ompl_seed(seed));
}

}  // namespace columba::ompl
