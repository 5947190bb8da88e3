#pragma once
// Not part of the SDK: opening a shared library beside libcolumba on first use is internal to
// Columba's own tree (framework/internal/include/columba/internal/sibling_library.hpp, not
// installed). This copy of its declarations keeps code built against an earlier SDK building for
// one more version; libcolumba still exports the functions.

#pragma message( \
    "columba/sibling_library.hpp is not part of the Columba SDK and goes in the next version; open libraries with boost/dll")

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

// The function exported as `alias` by the library `file` beside libcolumba, whose type must be
// Signature.
template <class Signature>
Signature* sibling_function(const std::string& file, const std::string& alias) {
  return reinterpret_cast<Signature*>(detail::sibling_symbol(file, alias));
}

}  // namespace columba
