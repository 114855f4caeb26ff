// Operator new calls made so far by the whole test program (every thread),
// for tests that the tick path allocates nothing. Defined with the counting
// operator new/delete in allocation_counter_test.cc.
#pragma once

namespace reach::test {

long AllocationCount();

}  // namespace reach::test
