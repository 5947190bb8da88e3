#pragma once
// Code whose dependencies cost more to load than most commands take to run lives in a shared
// library of its own beside libcolumba, opened the first time a command calls into it. GDAL, for
// one, maps about a hundred libraries: linked into the executable it made every `columba` command
// start in 85 ms of CPU time, against 9 ms for libcolumba and all of its own dependencies.
//
// Such a library exports each entry point under an alias (BOOST_DLL_ALIAS, as plugins do) and its
// callers reach it through sibling_function(), which opens the file from libcolumba's folder (the
// build tree's lib/ and an install's alike) once per process and never closes it, so whatever it
// returns stays valid until exit.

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

// The function exported as `alias` by the library `file` (e.g. "libcolumba_mission.so") beside
// libcolumba, whose type must be Signature: the library is compiled with the same declaration.
template <class Signature>
Signature* sibling_function(const std::string& file, const std::string& alias) {
  return reinterpret_cast<Signature*>(detail::sibling_symbol(file, alias));
}

}  // namespace columba
