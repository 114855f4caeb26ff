// Allocations made so far by the whole test program (every thread):
// operator new and Bullet's btAlignedAlloc, for tests that the tick path
// allocates nothing. Defined with the counting operator new/delete in
// allocation_counter_test.cc.
#pragma once

namespace reach::test {

long AllocationCount();

}  // namespace reach::test
