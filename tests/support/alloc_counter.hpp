// Counts heap allocations in a test executable, to check that inner loops allocate nothing.
//
// A test that calls allocationCount() links alloc_counter.cpp out of imitate_test_support, and
// with it replacements of the global operator new and, outside the sanitizer build, of malloc,
// calloc and realloc (forwarded to glibc's own). Counting malloc matters: Eigen's dynamic
// matrices allocate through std::malloc, not operator new. The replacements live in their own
// file so the compiler cannot pair inlined allocations with the wrong deallocation.
#pragma once

namespace imitate::test {

/// Heap allocations so far, from every thread and every library the executable loads.
long allocationCount();

/// The part of allocationCount() made by the code of an outside solver or geometry library (FCL,
/// libccd, OMPL, NLopt, Ipopt and its MUMPS/LAPACK, pagmo, TBB, Boost): each allocation is
/// attributed to the shared object of the function that called malloc or operator new. Our own
/// code, the test's and libstdc++'s (std::string, std::vector growth called from our code) count
/// as not foreign, so own = allocationCount() - foreignAllocationCount() is what we control.
/// A template of std:: instantiated inside an outside library (FCL's std::vector<Contact>)
/// counts as that library's.
long foreignAllocationCount();

/// True when malloc itself is counted (not in the sanitizer build, whose runtime owns malloc);
/// then allocationCount() includes Eigen's allocations, else only operator new calls.
bool countsMalloc();

}  // namespace imitate::test
