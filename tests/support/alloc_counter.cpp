#include "support/alloc_counter.hpp"

#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
std::atomic<long> g_foreign{0};
thread_local bool t_classifying = false;

// The solver and geometry libraries whose own code may allocate (see alloc_counter.hpp).
constexpr const char* kForeign[] = {"libfcl",       "libccd",      "libompl",  "libnlopt",
                                    "libipopt",     "libpagmo",    "libtbb",   "libboost",
                                    "libcoinmumps", "libdmumps",   "libmumps", "liblapack",
                                    "libblas",      "libopenblas", "libgomp"};

// Counts one allocation, attributed to the shared object that holds `caller`.
void count(const void* caller) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (t_classifying) return;  // dladdr itself, should it allocate
  t_classifying = true;
  Dl_info info;
  if (dladdr(caller, &info) != 0 && info.dli_fname != nullptr) {
    for (const char* lib : kForeign) {
      if (std::strstr(info.dli_fname, lib) != nullptr) {
        g_foreign.fetch_add(1, std::memory_order_relaxed);
        break;
      }
    }
  }
  t_classifying = false;
}
}  // namespace

#ifndef IMITATE_SANITIZED
// glibc supports replacing malloc in the executable; its own entry points do the work. Every
// function that hands out memory free() may receive is either replaced here or glibc's own,
// so the pairs stay consistent. operator new below calls malloc and is counted there.
extern "C" {
void* __libc_malloc(std::size_t n);
void* __libc_calloc(std::size_t count, std::size_t n);
void* __libc_realloc(void* p, std::size_t n);
void __libc_free(void* p);

void* malloc(std::size_t n) {
  count(__builtin_return_address(0));
  return __libc_malloc(n);
}
void* calloc(std::size_t items, std::size_t n) {
  count(__builtin_return_address(0));
  return __libc_calloc(items, n);
}
void* realloc(void* p, std::size_t n) {
  count(__builtin_return_address(0));
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
}
#endif

namespace {
// Counted here, with operator new's caller, and handed to glibc's malloc uncounted.
void* allocate(std::size_t n, const void* caller) {
  count(caller);
#ifdef IMITATE_SANITIZED
  void* p = std::malloc(n ? n : 1);
#else
  void* p = __libc_malloc(n ? n : 1);
#endif
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t n) { return allocate(n, __builtin_return_address(0)); }
void* operator new[](std::size_t n) { return allocate(n, __builtin_return_address(0)); }
// The nothrow forms too (std::stable_sort's temporary buffer uses them): every form of new and
// delete here pairs with malloc and free, so no library's delete meets another's new.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocate(n, __builtin_return_address(0));
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocate(n, __builtin_return_address(0));
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace imitate::test {
long allocationCount() { return g_allocations.load(); }
long foreignAllocationCount() { return g_foreign.load(); }
bool countsMalloc() {
#ifdef IMITATE_SANITIZED
  return false;
#else
  return true;
#endif
}
}  // namespace imitate::test
