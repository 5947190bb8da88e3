// A plugin whose descriptor function throws a std::exception: the registry must record the file
// as a failure and carry on.

#include <boost/config.hpp>
#include <boost/dll/alias.hpp>
#include <stdexcept>

#include "columba/plugin.hpp"

COLUMBA_PLUGIN_ABI_RECORDS

namespace {
const columba::PluginDescriptor& throwing_descriptor() {
  throw std::runtime_error("deliberate failure while building the descriptor");
}
}  // namespace

BOOST_DLL_ALIAS(throwing_descriptor, columba_plugin)
