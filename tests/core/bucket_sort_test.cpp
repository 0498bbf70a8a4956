// The parallel bucket sort (core/bucket_sort.hpp) gives the serial stable counting sort, item for item, on
// every team size: the sediment's columns and layers depend on it for results independent of the threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstdint>
#include <random>
#include <vector>

#include "core/bucket_sort.hpp"

namespace sedsph {
namespace {

TEST(BucketSort, GivesTheSerialStableOrderOnEveryTeam) {
  constexpr std::size_t kItems = 10'007, kBuckets = 37;  // a prime count: the threads' ranges are uneven
  std::mt19937 gen(2026);
  // Keys in [0, kBuckets]: kBuckets leaves an item out (every 11th). Skewed towards the first buckets, and
  // bucket 5 empty, as the columns of an embankment are.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::size_t> key(kItems);
  for (std::size_t i = 0; i < kItems; ++i) {
    const double u = unit(gen);
    const auto k = static_cast<std::size_t>(static_cast<double>(kBuckets) * u * u);
    key[i] = i % 11 == 0 ? kBuckets : (k == 5 ? 6 : k);
  }

  // The serial stable counting sort.
  std::vector<std::size_t> expectedStart(kBuckets + 1, 0);
  for (std::size_t k : key)
    if (k < kBuckets) ++expectedStart[k + 1];
  for (std::size_t b = 0; b < kBuckets; ++b) expectedStart[b + 1] += expectedStart[b];
  std::vector<std::uint32_t> expected(expectedStart[kBuckets]);
  std::vector<std::size_t> fill(expectedStart.begin(), expectedStart.end() - 1);
  for (std::size_t i = 0; i < kItems; ++i)
    if (key[i] < kBuckets) expected[fill[key[i]]++] = static_cast<std::uint32_t>(i);

  const int before = omp_get_max_threads();
  for (int team : {1, 2, 3, 7}) {
    omp_set_num_threads(team);
    std::vector<std::size_t> start, counts;
    std::vector<std::uint32_t> sorted(expected.size(), 0xFFFFFFFFu);
    std::vector<int> placed(kItems, 0);
    bucketSort(
        kItems, kBuckets, [&](std::size_t i) { return key[i]; },
        [&](std::size_t i, std::size_t slot) {
          ++placed[i];
          sorted[slot] = static_cast<std::uint32_t>(i);
        },
        start, counts);
    EXPECT_EQ(start, expectedStart) << team << " threads";
    EXPECT_EQ(sorted, expected) << team << " threads";
    for (std::size_t i = 0; i < kItems; ++i)
      ASSERT_EQ(placed[i], key[i] < kBuckets ? 1 : 0) << "item " << i << ", " << team << " threads";
  }
  omp_set_num_threads(before);
}

TEST(BucketSort, NoItemsAndNoBuckets) {
  std::vector<std::size_t> start, counts;
  int calls = 0;
  bucketSort(0, 5, [](std::size_t) { return std::size_t{0}; }, [&](std::size_t, std::size_t) { ++calls; }, start,
             counts);
  EXPECT_EQ(start, std::vector<std::size_t>(6, 0));
  bucketSort(4, 0, [](std::size_t) { return std::size_t{0}; }, [&](std::size_t, std::size_t) { ++calls; }, start,
             counts);  // every item in the left-out bucket
  EXPECT_EQ(start, std::vector<std::size_t>(1, 0));
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace sedsph
