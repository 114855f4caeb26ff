// Replaces the global operator new/delete with counting versions that
// forward to malloc/free, so every pairing stays consistent (also under
// AddressSanitizer), and routes Bullet's allocator (btAlignedAlloc, which
// calls malloc itself) through the same count. Kept alone in this file so
// no caller inlines them.
#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include <LinearMath/btAlignedAllocator.h>
#include <gtest/gtest.h>

#include "allocation_counter.h"

namespace {
std::atomic<long> g_allocations{0};

void* Allocate(std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}

void* BulletAllocate(size_t size) { return Allocate(size); }
void BulletFree(void* p) { std::free(p); }

// Before main, so that every Bullet object of the tests is counted.
const bool g_bullet_counted = [] {
  btAlignedAllocSetCustom(BulletAllocate, BulletFree);
  return true;
}();
}  // namespace

void* operator new(std::size_t size) {
  if (void* p = Allocate(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (void* p = Allocate(size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return Allocate(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return Allocate(size); }
// GCC 12 inlines operator new into the test below when the sanitizer build
// adds -fsanitize=float-cast-overflow, and then calls this free of its
// malloc "mismatched": the pairing is malloc / free on both sides.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace reach::test {

long AllocationCount() { return g_allocations.load(std::memory_order_relaxed); }

namespace {

// The counter sees allocations, so a zero count elsewhere means something.
TEST(AllocationCounter, CountsOperatorNew) {
  const long before = AllocationCount();
  std::vector<int> v;
  for (int i = 0; i < 100; ++i) v.push_back(i);
  auto* p = new double(1.0);
  delete p;
  EXPECT_GE(AllocationCount() - before, 2);
}

TEST(AllocationCounter, CountsBulletsAllocator) {
  ASSERT_TRUE(g_bullet_counted);
  const long before = AllocationCount();
  void* p = btAlignedAlloc(64, 16);
  btAlignedFree(p);
  EXPECT_EQ(AllocationCount() - before, 1);
}

}  // namespace
}  // namespace reach::test
