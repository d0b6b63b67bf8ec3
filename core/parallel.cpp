#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace scaffold::core {

int resolveThreads(int threads) {
  if (threads > 0) return threads;
  const unsigned h = std::thread::hardware_concurrency();
  return h == 0 ? 1 : static_cast<int>(h);
}

namespace {
// Runs work(t) for t in [0, parts): t = 0 on the calling thread. Rethrows the exception of the
// lowest t that threw, after every thread has been joined.
void runThreads(std::size_t parts, const std::function<void(std::size_t)>& work) {
  std::vector<std::exception_ptr> failed(parts);
  const auto guarded = [&](std::size_t t) {
    try {
      work(t);
    } catch (...) {
      failed[t] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(parts - 1);
  for (std::size_t t = 1; t < parts; ++t) pool.emplace_back(guarded, t);
  guarded(0);
  for (auto& th : pool) th.join();
  for (const auto& e : failed)
    if (e) std::rethrow_exception(e);
}
}  // namespace

void parallelChunks(std::size_t n, int threads, const std::function<void(std::size_t, std::size_t)>& body) {
  const std::size_t parts = std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(resolveThreads(threads)), n));
  if (parts == 1) return body(0, n);
  runThreads(parts, [&](std::size_t t) { body(n * t / parts, n * (t + 1) / parts); });
}

void parallelEach(std::size_t n, int threads, const std::function<void(std::size_t)>& body) {
  const std::size_t parts = std::min<std::size_t>(static_cast<std::size_t>(resolveThreads(threads)), n);
  if (parts == 0) return;
  std::atomic<std::size_t> next{0};
  runThreads(parts, [&](std::size_t) {
    try {
      for (std::size_t i; (i = next.fetch_add(1)) < n;) body(i);
    } catch (...) {
      next = n;  // the others stop after the piece they are on
      throw;
    }
  });
}

}  // namespace scaffold::core
