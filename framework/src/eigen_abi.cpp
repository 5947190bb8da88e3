#include "columba/eigen_abi.hpp"

namespace columba {

namespace {

void describe(std::string& text, const char* setting, int plugin, int columba, const char* hint) {
  if (plugin == columba) return;
  text += std::string(text.empty() ? "" : ", ") + setting + "=" + std::to_string(plugin) +
          " where Columba has " + std::to_string(columba) + " (" + hint + ")";
}

}  // namespace

std::optional<std::string> eigen_abi_mismatch(const EigenAbi& plugin, const EigenAbi& columba) {
  if (plugin == columba) return std::nullopt;
  std::string differences;
  describe(differences, "EIGEN_MALLOC_ALREADY_ALIGNED", plugin.malloc_already_aligned,
           columba.malloc_already_aligned,
           "0 comes with GCC's -fsanitize=address, with EIGEN_MAX_ALIGN_BYTES above 16 or from "
           "-DEIGEN_MALLOC_ALREADY_ALIGNED=0");
  describe(differences, "EIGEN_MAX_ALIGN_BYTES", plugin.max_align_bytes, columba.max_align_bytes,
           "32 comes with -mavx, 64 with -mavx512f, either with -march=native");
  describe(differences, "EIGEN_MAX_STATIC_ALIGN_BYTES", plugin.max_static_align_bytes,
           columba.max_static_align_bytes, "set by the vector flags as EIGEN_MAX_ALIGN_BYTES is");
  return "was built with Eigen settings that differ from this Columba's: " + differences +
         "; Eigen vectors cross the plugin boundary, so both sides must allocate and lay them out "
         "alike: rebuild the plugin with the compiler flags Columba was built with "
         "(docs/plugins.md, "
         "\"Flags that must match\")";
}

}  // namespace columba
