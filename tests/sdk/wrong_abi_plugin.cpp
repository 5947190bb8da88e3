// A library that looks like a Columba plugin built against the next plugin ABI: it exports the
// two symbols the registry reads, with a version this Columba does not have. The registry must
// refuse it from the version alone, before it calls anything, so `columba_plugin` need not be a
// real descriptor.

#include "columba/abi.hpp"

extern "C" __attribute__((visibility("default"))) const int columba_abi_version;
extern "C" __attribute__((visibility("default"))) const int columba_abi_version =
    COLUMBA_ABI_VERSION + 1;
extern "C" __attribute__((visibility("default"))) void columba_plugin() {}
