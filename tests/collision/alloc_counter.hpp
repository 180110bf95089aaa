// Counts heap allocations made through operator new in the test executable that links
// alloc_counter.cpp (its replacement of the global operator new lives in its own file so the
// compiler cannot pair inlined allocations with the wrong deallocation).
#pragma once

namespace imitate::test {
/// operator new calls so far.
long allocationCount();
}  // namespace imitate::test
