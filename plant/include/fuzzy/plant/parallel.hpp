#pragma once
// Independent runs spread over the cores (each run deterministic, so results
// do not depend on which thread ran what).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace fuzzy::plant {

/// Calls work(i) for i = 0 .. n - 1 on every core; each i once, in no set order.
inline void parallel_for(std::size_t n, const std::function<void(std::size_t)>& work) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i; (i = next++) < n;) work(i);
  };
  std::vector<std::thread> helpers(std::min<std::size_t>(n, std::max(1u, std::thread::hardware_concurrency())) - (n > 0));
  for (auto& h : helpers) h = std::thread(worker);
  worker();
  for (auto& h : helpers) h.join();
}

}  // namespace fuzzy::plant
