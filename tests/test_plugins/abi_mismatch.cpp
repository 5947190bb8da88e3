// A plugin that claims to be built against plugin ABI version 999. The exports are written by
// hand (COLUMBA_PLUGIN would record the real version); the descriptor is otherwise sound, so a
// registry that skipped the version check would list "from_the_future".

#include <boost/config.hpp>
#include <boost/dll/alias.hpp>

#include "probe_solvers.hpp"

extern "C" BOOST_SYMBOL_EXPORT const int columba_abi_version;
extern "C" BOOST_SYMBOL_EXPORT const int columba_abi_version = 999;

namespace {
const columba::PluginDescriptor& future_descriptor() {
  static const columba::PluginDescriptor descriptor{
      999,
      {columba::solver_component<columba::test_plugins::RandomSearch>(
          "from_the_future", "9.9.9", "Built against another ABI (test plugin)")}};
  return descriptor;
}
}  // namespace

BOOST_DLL_ALIAS(future_descriptor, columba_plugin)
