#include "columba/internal/sibling_library.hpp"

#include <dlfcn.h>

#include <boost/dll/runtime_symbol_info.hpp>
#include <map>
#include <mutex>

#include "columba/error.hpp"

namespace columba {

std::filesystem::path framework_folder() {
  return std::filesystem::path(boost::dll::this_line_location().string()).parent_path();
}

namespace detail {

void* sibling_symbol(const std::string& file, const std::string& alias) {
  static std::mutex mutex;
  // Never destroyed, and the libraries never closed: objects they made may outlive main().
  static auto& opened = *new std::map<std::string, void*>;
  const std::lock_guard lock(mutex);
  const std::string path = (framework_folder() / file).string();
  void*& handle = opened[file];
  if (handle == nullptr) {
    handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (handle == nullptr) {
      const char* reason = dlerror();
      throw Error("cannot load '" + path + "': " + (reason != nullptr ? reason : "unknown reason"));
    }
  }
  // BOOST_DLL_ALIAS exports a pointer variable holding the function's address.
  auto* const* symbol = static_cast<void* const*>(dlsym(handle, alias.c_str()));
  if (symbol == nullptr) throw Error("'" + path + "' exports no '" + alias + "'");
  return *symbol;
}

}  // namespace detail
}  // namespace columba
