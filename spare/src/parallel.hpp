#pragma once
// Internal to the annealer: its stages on several threads (AnnealOptions::threads) with the
// same placement whatever the thread count, the stop conditions as the workers see them,
// and the stages' critical path in thread CPU time (AnnealResult::critical_cpu_ms).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <thread>
#include <vector>

#include "centibots/spare/annealer.hpp"

namespace centibots::spare::detail {

inline double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

/// How a stage ended.
enum class Stop { kNo, kDeadline, kCancelled };

/// What a stage checks: the caller's StopWhen on the caller's thread; on a worker, the
/// deadline and a flag that the caller's thread raises when its cancel callback fires (so
/// the callback is only ever called from the thread that called anneal).
struct StopCheck {
  const StopWhen* when = nullptr;
  const std::atomic<bool>* cancelled = nullptr;  ///< null on the caller's thread
  [[nodiscard]] Stop now() const {
    if (cancelled != nullptr && cancelled->load(std::memory_order_relaxed)) return Stop::kCancelled;
    if (cancelled == nullptr && when->cancel && when->cancel()) return Stop::kCancelled;
    if (when->deadline && std::chrono::steady_clock::now() >= *when->deadline) return Stop::kDeadline;
    return Stop::kNo;
  }
};

/// Thread CPU time along the longest thread of each parallel stage (run_jobs), plus the
/// caller's own outside them: what the call takes on idle cores, whatever else the machine
/// runs.
struct CriticalPath {
  double caller_start_ms = thread_cpu_ms();
  double stages_ms = 0.0;  // per stage, the longest thread's
  double caller_in_stages_ms = 0.0;
  [[nodiscard]] double total() const { return thread_cpu_ms() - caller_start_ms - caller_in_stages_ms + stages_ms; }
};

/// Runs job(i, on_caller) for i in [0, jobs) on the caller's thread and threads - 1 workers,
/// each taking the next job not yet taken (on a loaded machine a worker may start late, and
/// the caller then runs its jobs instead of waiting). Each job's result must depend on i
/// alone, so neither the thread count nor who ran what changes any placement. The stage's
/// critical path is taken from each job's thread CPU time as if thread k had run jobs k,
/// k + threads, ...: what it takes on idle cores, whatever else the machine runs. While it
/// waits, the caller's thread polls the cancel callback and raises `cancelled` for the
/// workers.
template <class Job>
void run_jobs(int jobs, int threads, const StopWhen& stop, std::atomic<bool>& cancelled, CriticalPath& path, Job&& job) {
  const int count = std::clamp(threads, 1, std::max(1, jobs));
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::vector<double> job_ms(static_cast<std::size_t>(std::max(0, jobs)), 0.0);
  const auto work = [&](bool caller) {
    for (int i = next.fetch_add(1); i < jobs; i = next.fetch_add(1)) {
      const double start = thread_cpu_ms();
      job(i, caller);
      job_ms[static_cast<std::size_t>(i)] = thread_cpu_ms() - start;
      done.fetch_add(1);
    }
  };
  const double caller_start = thread_cpu_ms();
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(count - 1));
  for (int k = 1; k < count; ++k) pool.emplace_back(work, false);
  work(true);
  // Yielding, not sleeping: on a loaded machine a thread that sleeps waits behind the others
  // for a time slice when it wakes (willow_garage's wall time tripled so, beside the twin).
  auto poll = std::chrono::steady_clock::now();
  while (done.load() < jobs) {
    std::this_thread::yield();
    const auto now = std::chrono::steady_clock::now();
    if (now - poll < std::chrono::microseconds(50)) continue;
    poll = now;
    if (stop.cancel && !cancelled.load() && stop.cancel()) cancelled.store(true);
  }
  for (std::thread& th : pool) th.join();
  double longest = 0.0;
  for (int k = 0; k < count; ++k) {
    double sum = 0.0;
    for (int i = k; i < jobs; i += count) sum += job_ms[static_cast<std::size_t>(i)];
    longest = std::max(longest, sum);
  }
  path.caller_in_stages_ms += thread_cpu_ms() - caller_start;
  path.stages_ms += longest;
}

}  // namespace centibots::spare::detail
