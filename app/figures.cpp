#include "app/figures.h"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace scaffold::app::figures {

namespace {
std::atomic<FigureWriter*> g_writer{nullptr};
}  // namespace

void setWriter(FigureWriter* w) { g_writer = w; }
FigureWriter* writer() { return g_writer; }

const char* const kNotDrawn =
    "figures not drawn: this build has no UI (configured with SCAFFOLD_BUILD_UI=OFF; the figures are drawn "
    "with QtCharts)";

void runConcurrently(int threads, const std::function<void()>& work) {
  std::mutex m;
  std::exception_ptr failure;
  std::atomic<int> running{0};
  const auto guarded = [&] {
    try {
      work();
    } catch (...) {
      const std::lock_guard<std::mutex> lock(m);
      if (!failure) failure = std::current_exception();
    }
    --running;
  };
  FigureWriter* w = writer();
  // Without a writer the calling thread works too; with one it draws for the others.
  const int spawned = w ? std::max(1, threads) : std::max(1, threads) - 1;
  running = spawned;
  std::vector<std::thread> pool;
  for (int i = 0; i < spawned; ++i) pool.emplace_back(guarded);
  if (w) {
    w->serveUntil([&] { return running.load() == 0; });
  } else {
    ++running;
    guarded();
  }
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace scaffold::app::figures
