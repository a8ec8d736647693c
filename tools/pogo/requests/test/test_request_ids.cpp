#include <gtest/gtest.h>

#include <set>
#include <thread>
#include <vector>

#include "pogo/requests/request_client.hpp"

namespace pogo::cli {
namespace {

// A fleet's sessions draw ids from a thread each: every id must be new, or the controller takes a vehicle's request
// for another's repeated one.
TEST(RequestIds, ThreadsDrawingAtOnceNeverGetTheSameId) {
  constexpr int kThreads = 8, kEach = 20000;
  std::vector<std::vector<std::uint64_t>> drawn(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      drawn[t].reserve(kEach);
      for (int i = 0; i < kEach; ++i) drawn[t].push_back(new_request_id());
    });
  }
  for (auto& t : threads) t.join();
  std::set<std::uint64_t> all;
  for (const auto& d : drawn) all.insert(d.begin(), d.end());
  EXPECT_EQ(all.size(), static_cast<std::size_t>(kThreads) * kEach);
  EXPECT_EQ(all.count(0), 0u);
}

}  // namespace
}  // namespace pogo::cli
