#pragma once
// The Eigen settings a plugin must share with libcolumba, recorded in every plugin when it is
// built (the COLUMBA_PLUGIN macro exports them as `columba_eigen_abi`) and compared by the
// registry before it calls anything in the plugin.
//
// Eigen objects cross the plugin boundary by value (a Vector into Problem::evaluate, a Result's
// best point out of a solver), so one side frees what the other allocated. Eigen 3.4 allocates
// dynamic-size storage with plain malloc when EIGEN_MALLOC_ALREADY_ALIGNED is 1 (glibc on x86-64
// with 16-byte alignment), else with its own allocator, which offsets the pointer malloc gave it;
// freeing one kind with the other corrupts the heap. Which one a translation unit gets depends on
// its compiler flags: GCC's -fsanitize=address (it defines __SANITIZE_ADDRESS__), -mavx or
// -march=native on an AVX machine (EIGEN_MAX_ALIGN_BYTES 32, or 64 with AVX-512) and a hand-set
// EIGEN_MALLOC_ALREADY_ALIGNED all turn it off. EIGEN_MAX_STATIC_ALIGN_BYTES is the alignment, so
// the layout, of fixed-size Eigen members. docs/plugins.md, "Flags that must match".

#include <Eigen/Core>
#include <optional>
#include <string>

namespace columba {

struct EigenAbi {
  int malloc_already_aligned;  // EIGEN_MALLOC_ALREADY_ALIGNED: 1 plain malloc, 0 Eigen's own
  int max_align_bytes;         // EIGEN_MAX_ALIGN_BYTES
  int max_static_align_bytes;  // EIGEN_MAX_STATIC_ALIGN_BYTES
  friend bool operator==(const EigenAbi&, const EigenAbi&) = default;
};

// The settings of the code that includes this header, as it is compiled: in a plugin, the
// plugin's; in libcolumba, libcolumba's.
inline constexpr EigenAbi kEigenAbi{EIGEN_MALLOC_ALREADY_ALIGNED, EIGEN_MAX_ALIGN_BYTES,
                                    EIGEN_MAX_STATIC_ALIGN_BYTES};

// Why a plugin built with `plugin` cannot be loaded into libcolumba (built with `columba`): each
// setting that differs with both values and the flags that usually cause it, and how to rebuild.
// Nothing when they match.
std::optional<std::string> eigen_abi_mismatch(const EigenAbi& plugin, const EigenAbi& columba);

}  // namespace columba
