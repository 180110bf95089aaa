// Loads PagmoMethod's engine on first use (pagmo_engine.hpp says why and how).
#include <stdexcept>
#include <string>

#include "pagmo_engine.hpp"

#ifndef IMITATE_PAGMO_LINKED
#include <dlfcn.h>

#include <atomic>
#include <mutex>
#endif

namespace imitate::detail {

namespace {

using SolveFn = void (*)(const PagmoOptions*, const Problem*, const Budget*, Rng*, Summary*);

#ifdef IMITATE_PAGMO_LINKED
SolveFn engine() { return &imitate_pagmo_solve; }
bool engineLoaded() { return true; }
#else
std::atomic<SolveFn> g_engine{nullptr};
std::mutex g_load;

// The directory (with its trailing '/') of the library this function is in, libimitate_adapt;
// "" when the loader cannot tell.
std::string ownDirectory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&ownDirectory), &info) == 0 || info.dli_fname == nullptr)
    return "";
  const std::string path = info.dli_fname;
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

SolveFn engine() {
  if (SolveFn fn = g_engine.load(std::memory_order_acquire)) return fn;
  const std::lock_guard<std::mutex> lock(g_load);
  if (SolveFn fn = g_engine.load(std::memory_order_relaxed)) return fn;
  const std::string path = ownDirectory() + kPagmoEngineFile;
  // Never closed: the engine stays loaded for the rest of the process.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw std::runtime_error("cmaes/xnes: cannot load the pagmo engine '" + path +
                             "': " + (why ? why : "unknown error") +
                             " (it is built and installed beside libimitate_adapt)");
  }
  void* symbol = dlsym(handle, "imitate_pagmo_solve");
  if (symbol == nullptr)
    throw std::runtime_error("cmaes/xnes: '" + path + "' has no entry point imitate_pagmo_solve");
  const auto fn = reinterpret_cast<SolveFn>(symbol);
  g_engine.store(fn, std::memory_order_release);
  return fn;
}
bool engineLoaded() { return g_engine.load(std::memory_order_acquire) != nullptr; }
#endif

}  // namespace

Summary pagmoSolve(const PagmoOptions& options, const Problem& problem, const Budget& budget,
                   Rng& rng) {
  Summary s;
  engine()(&options, &problem, &budget, &rng, &s);
  return s;
}

bool pagmoEngineLoaded() { return engineLoaded(); }

}  // namespace imitate::detail
