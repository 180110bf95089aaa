// Internal to imitate::experiments: a parallel loop over indices on a few threads, for work whose
// results land in per-index slots (so they do not depend on the thread count).
#pragma once

#include <algorithm>
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "imitate/core/error.hpp"

namespace imitate {

/// Runs work(i) for i in [0, n) on `jobs` threads; rethrows the first error as InputError.
inline void parallelFor(int n, int jobs, const std::function<void(int)>& work) {
  std::atomic<int> next{0};
  std::mutex mu;
  std::string error;
  auto worker = [&]() {
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= n) return;
      try {
        work(i);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mu);
        if (error.empty()) error = e.what();
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < std::max(1, std::min(jobs, n)); ++w) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (!error.empty()) throw InputError(error);
}

}  // namespace imitate
