// The memory a setting would need, checked before it is allocated: a documented limit through
// COLUMBA_MEMORY_LIMIT, the message naming what was asked, and a limit that cannot be read.

#include "columba/memory.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "columba/error.hpp"

namespace columba {
namespace {

using ::testing::HasSubstr;

// Sets COLUMBA_MEMORY_LIMIT for one test and restores it after.
class MemoryLimit {
 public:
  explicit MemoryLimit(const char* value) {
    if (const char* old = std::getenv("COLUMBA_MEMORY_LIMIT")) old_ = old;
    ::setenv("COLUMBA_MEMORY_LIMIT", value, 1);
  }
  ~MemoryLimit() {
    if (old_.empty())
      ::unsetenv("COLUMBA_MEMORY_LIMIT");
    else
      ::setenv("COLUMBA_MEMORY_LIMIT", old_.c_str(), 1);
  }

 private:
  std::string old_;
};

TEST(Memory, ASettingBeyondTheLimitIsAUsageErrorNamingIt) {
  const MemoryLimit limit("3G");
  ASSERT_TRUE(available_memory_bytes());
  EXPECT_LE(*available_memory_bytes(), 3.0 * 1024 * 1024 * 1024);
  EXPECT_NO_THROW(require_memory(1e9, "population = 10"));
  try {
    require_memory(8e12, "population = 1000000 (D = 2)");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    EXPECT_THAT(e.what(), HasSubstr("population = 1000000 (D = 2) would need about 8000 GB of "
                                    "memory; this machine can give"));
  }
  EXPECT_THROW(require_memory(1e300, "x"), Error);  // a product of large options
}

TEST(Memory, SuffixesAreBinaryAndAWrongLimitIsNamed) {
  {
    const MemoryLimit limit("512K");
    EXPECT_EQ(*available_memory_bytes(), 512.0 * 1024);
  }
  {
    const MemoryLimit limit("2m");
    EXPECT_EQ(*available_memory_bytes(), 2.0 * 1024 * 1024);
  }
  const MemoryLimit limit("lots");
  try {
    available_memory_bytes();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    EXPECT_THAT(e.what(), HasSubstr("COLUMBA_MEMORY_LIMIT = 'lots' is not a number of bytes"));
  }
}

}  // namespace
}  // namespace columba
