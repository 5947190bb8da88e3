// evaluate() and the gradient allocate nothing once a thread's workspace has grown: counted by
// replacing the global operator new of this test program.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "cost.hpp"
#include "gradient.hpp"
#include "uav_test_util.hpp"

namespace {
std::atomic<long> allocations{0};
}  // namespace

// Every form of the unaligned operators, so that what one allocates another frees alike (under
// AddressSanitizer, whose runtime defines those not replaced here, a nothrow new from its heap
// freed by the std::free below is an alloc-dealloc mismatch).
namespace {
void* counted(std::size_t size) noexcept {
  ++allocations;
  return std::malloc(size == 0 ? 1 : size);
}
void* counted_or_throw(std::size_t size) {
  if (void* p = counted(size)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return counted_or_throw(size); }
void* operator new[](std::size_t size) { return counted_or_throw(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace columba::uav {
namespace {

TEST(Allocation, EvaluateAndGradientAllocateNothingAfterTheFirstCall) {
  const Model m = test::bundled_model("map3");
  const Vector x = test::straight_line(m, 3);
  Vector gradient(m.dimension());
  cost_and_gradient(m, x.data(), gradient.data());  // grows this thread's workspace
  const long before = allocations.load();
  double sum = 0;
  for (int i = 0; i < 100; ++i) {
    sum += cost(m, x.data());
    sum += cost_and_gradient(m, x.data(), gradient.data());
  }
  EXPECT_EQ(allocations.load(), before);
  EXPECT_GT(sum, 0);
}

}  // namespace
}  // namespace columba::uav
