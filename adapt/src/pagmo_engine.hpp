// PagmoMethod::solve's engine, behind a function that loads it on first use.
//
// Loading libpagmo costs every process about 50 ms (measured: an empty program linked to it
// takes 51 ms against 2 ms, its static initialisers filling tens of MB of tables), which is most of
// the start-up of an `imitate evaluate` or `imitate --help` that never runs CMA-ES or xNES. So in
// a shared build the engine (pagmo_engine.cpp, which links pagmo) is a separate library,
// libimitate_adapt_pagmo.so, installed beside libimitate_adapt; the first solve opens it from
// libimitate_adapt's own directory (dladdr) and looks up its entry point, once per process. In a
// static build (BUILD_SHARED_LIBS OFF, IMITATE_PAGMO_LINKED) the engine is linked in directly.
#pragma once

#include "imitate/adapt/pagmo_methods.hpp"

#if defined(IMITATE_PAGMO_LINKED) || !defined(__GNUC__)
#define IMITATE_PAGMO_ENGINE_EXPORT
#else
#define IMITATE_PAGMO_ENGINE_EXPORT __attribute__((visibility("default")))
#endif

extern "C" {
/// The engine's entry point: *out = the solve of *problem by the pagmo algorithm `options`.
IMITATE_PAGMO_ENGINE_EXPORT void imitate_pagmo_solve(const imitate::PagmoOptions* options,
                                                     const imitate::Problem* problem,
                                                     const imitate::Budget* budget,
                                                     imitate::Rng* rng, imitate::Summary* out);
}

namespace imitate::detail {

/// The engine's file name, looked for in libimitate_adapt's directory (shared builds).
inline constexpr const char* kPagmoEngineFile = "libimitate_adapt_pagmo.so";

/// Runs the engine, loading it first if need be. Throws std::runtime_error naming the file and
/// the loader's message when the library or its entry point cannot be loaded.
Summary pagmoSolve(const PagmoOptions& options, const Problem& problem, const Budget& budget,
                   Rng& rng);

/// Whether this process has loaded the engine (always true in a static build).
bool pagmoEngineLoaded();

}  // namespace imitate::detail
