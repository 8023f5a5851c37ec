// Runs independent jobs 0..n-1 on a few threads. Each job writes only its own result slot, so the
// results are the same whatever the thread count: the compare and Monte Carlo campaigns rely on it.
#pragma once

#include <cstddef>
#include <functional>

namespace aerobat::simulation {

/// Progress callback: jobs finished so far and the total. Called under a lock, from worker threads.
using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

/// Calls job(i) for every i in [0, n) on `threads` threads (0: the hardware's count), handing out
/// indices in order from a shared counter. If a job throws, the remaining jobs are skipped and the
/// first exception is rethrown here after every thread has stopped.
void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& job,
                  const ProgressCallback& progress = {});

/// The thread count that parallel_for uses for `requested` (0: hardware concurrency, at least 1).
unsigned resolve_thread_count(unsigned requested);

}  // namespace aerobat::simulation
