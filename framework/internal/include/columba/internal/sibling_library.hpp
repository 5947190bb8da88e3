#pragma once
// Load on first use: code whose dependencies cost more to load than most commands take to run
// lives in a shared library of its own beside libcolumba, opened the first time a process calls
// into it. GDAL, for one, maps about a hundred libraries: linked into the executable it made every
// `columba` command start in 85 ms of CPU time, against 9 ms for libcolumba and all of its own
// dependencies. So GDAL and PROJ are loaded only by a process that reads a raster or writes or
// reads a mission.
//
// Each such library L (framework/raster, framework/mission) is laid out the same way:
//
//   src/io.hpp       the entry points of libcolumba_L_io: its file name, each alias and the
//                    signature behind it, which both sides below compile against
//   src/io.cpp       exports them from libcolumba_L_io (BOOST_DLL_ALIAS, as plugins do); the
//                    library links GDAL and PROJ, nothing else in the process does
//   src/loader.cpp   the front every user links: each function calls through sibling_function(),
//                    so the first call opens libcolumba_L_io
//
// sibling_function() opens the file from libcolumba's folder (the build tree's lib/ and an
// install's alike) once per process and never closes it, so whatever it returns stays valid until
// exit.
//
// Internal to Columba's own tree (framework/internal/include is not installed).

#include <filesystem>
#include <string>

namespace columba {

// The folder of libcolumba itself.
std::filesystem::path framework_folder();

namespace detail {
// The address `alias` holds in the library `file` of framework_folder(). Throws columba::Error
// naming the file and the loader's reason when it cannot be opened or exports no such alias.
void* sibling_symbol(const std::string& file, const std::string& alias);
}  // namespace detail

// The function exported as `alias` by the library `file` (e.g. "libcolumba_mission_io.so")
// beside libcolumba, whose type must be Signature: the library is compiled with the same
// declaration.
template <class Signature>
Signature* sibling_function(const std::string& file, const std::string& alias) {
  return reinterpret_cast<Signature*>(detail::sibling_symbol(file, alias));
}

}  // namespace columba
