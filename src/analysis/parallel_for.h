// Private helper of the analysis sources: a deterministic parallel loop over independent jobs.
// Not installed.
#ifndef SHIPFIT_ANALYSIS_PARALLEL_FOR_H_
#define SHIPFIT_ANALYSIS_PARALLEL_FOR_H_

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "shipfit/core/threads.h"

namespace shipfit::internal {

// The number of worker threads to use: `requested` (0 = the hardware's), at most `jobs`, at least 1.
inline int WorkerCount(int requested, int jobs) {
  return std::max(1, std::min(ThreadCount(requested), jobs));
}

// Calls job(i, worker) for every i in [0, count) on `threads` workers (worker in [0, threads)).
// Jobs are handed out one at a time in index order; each job must write only its own outputs, so
// the results do not depend on the number of threads or on the scheduling. The first exception a
// job throws is rethrown here after every worker has stopped (the remaining jobs are skipped).
template <typename Job>
void ParallelFor(int count, int threads, const Job& job) {
  if (count <= 0) return;
  threads = WorkerCount(threads, count);
  if (threads == 1) {
    for (int i = 0; i < count; ++i) job(i, 0);
    return;
  }
  std::atomic<int> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&](int w) {
    while (!stop.load(std::memory_order_relaxed)) {
      const int i = next.fetch_add(1, std::memory_order_relaxed);
      if (i >= count) break;
      try {
        job(i, w);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads - 1));
  for (int w = 1; w < threads; ++w) pool.emplace_back(worker, w);
  worker(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace shipfit::internal

#endif  // SHIPFIT_ANALYSIS_PARALLEL_FOR_H_
