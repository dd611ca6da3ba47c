// Runs independent jobs on a fixed number of threads. Each job writes only its own
// result slot, so the outcome does not depend on the thread count or the scheduling.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace glidetrack {

/// Calls job(i) for i in [0, jobs) on up to `threads` threads (the caller's included).
template <typename Job>
void parallel_for(std::size_t jobs, int threads, Job&& job) {
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    for (std::size_t i = next++; i < jobs; i = next++) job(i);
  };
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(jobs)));
  std::vector<std::thread> pool;
  for (int k = 1; k < n; ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

}  // namespace glidetrack
