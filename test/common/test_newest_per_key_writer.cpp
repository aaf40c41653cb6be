// NewestPerKeyWriter: values leave on the writer thread, the newest per key; an unwritten
// older value is replaced, not queued.
#include <gtest/gtest.h>

#include <future>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "centibots/common/newest_per_key_writer.hpp"

namespace centibots {
namespace {

/// A write function whose first call waits until the test lets it go, so that posts pile up
/// behind it deterministically.
struct GatedSink {
  std::promise<void> entered;
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::mutex mutex;
  std::vector<std::pair<int, int>> written;
  bool first = true;

  void write(int key, int value) {
    bool wait = false;
    {
      std::lock_guard lock(mutex);
      written.emplace_back(key, value);
      wait = std::exchange(first, false);
    }
    if (wait) {
      entered.set_value();
      released.wait();
    }
  }
};

void wait_until_written(const NewestPerKeyWriter<int, int>& w, std::uint64_t n) {
  while (w.written() < n) std::this_thread::yield();
}

TEST(NewestPerKeyWriter, WritesTheNewestValueOfEachKeyAndCountsTheReplacedOnes) {
  GatedSink sink;
  NewestPerKeyWriter<int, int> w([&](const int& k, const int& v) { sink.write(k, v); });
  w.post(1, 10);
  sink.entered.get_future().wait();  // the writer is inside write(1, 10)
  w.post(1, 11);
  w.post(1, 12);  // replaces 11, which was never written
  w.post(2, 20);
  sink.release.set_value();
  wait_until_written(w, 3);
  EXPECT_EQ(w.coalesced(), 1U);
  std::lock_guard lock(sink.mutex);
  const std::vector<std::pair<int, int>> expected{{1, 10}, {1, 12}, {2, 20}};
  EXPECT_EQ(sink.written, expected);
}

TEST(NewestPerKeyWriter, StopsWithValuesStillQueued) {
  GatedSink sink;
  {
    NewestPerKeyWriter<int, int> w([&](const int& k, const int& v) { sink.write(k, v); });
    w.post(1, 10);
    sink.entered.get_future().wait();
    w.post(2, 20);
    w.post(3, 30);
    sink.release.set_value();
    // The destructor joins the thread whether or not it reached the queued values.
  }
  std::lock_guard lock(sink.mutex);
  ASSERT_FALSE(sink.written.empty());
  EXPECT_EQ(sink.written.front(), (std::pair<int, int>{1, 10}));
  EXPECT_LE(sink.written.size(), 3U);
}

}  // namespace
}  // namespace centibots
