#pragma once
// A stable counting sort of the items 0..n-1 by a small integer key, in parallel: each thread of OpenMP's
// team counts the items of one contiguous range of the indices, and after one serial prefix over the
// threads' counts places them. The items of a bucket keep their index order, as in the serial sort, so the
// result does not depend on the number of threads. For few buckets (the sediment's columns and layers, a
// thousand or so): the prefix walks threads x buckets counts.
#include <omp.h>

#include <cstddef>
#include <vector>

namespace sedsph {

/// Sorts the items [0, n) by key(i) in [0, buckets) (key(i) == buckets: the item is left out): start gets
/// buckets + 1 offsets (the items of bucket b take the slots [start[b], start[b + 1])), and place(i, slot) is
/// called once for each item kept. key is called twice an item and must give the same value both times.
/// counts is scratch, reused between calls.
template <class Key, class Place>
void bucketSort(std::size_t n, std::size_t buckets, Key&& key, Place&& place, std::vector<std::size_t>& start,
                std::vector<std::size_t>& counts) {
  const auto team = static_cast<std::size_t>(omp_get_max_threads());
  const std::size_t width = buckets + 1;  // the last bucket: left out
  counts.assign(team * width, 0);
  start.assign(buckets + 1, 0);
#pragma omp parallel
  {
    const auto threads = static_cast<std::size_t>(omp_get_num_threads());
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t lo = n * t / threads, hi = n * (t + 1) / threads;
    std::size_t* mine = counts.data() + t * width;
    for (std::size_t i = lo; i < hi; ++i) ++mine[key(i)];
#pragma omp barrier
#pragma omp single
    {
      // Thread t's items of bucket b follow those of the threads before it: counts become first slots.
      std::size_t slot = 0;
      for (std::size_t b = 0; b < buckets; ++b) {
        start[b] = slot;
        for (std::size_t u = 0; u < threads; ++u) {
          const std::size_t c = counts[u * width + b];
          counts[u * width + b] = slot;
          slot += c;
        }
      }
      start[buckets] = slot;
    }
    for (std::size_t i = lo; i < hi; ++i)
      if (const std::size_t b = key(i); b < buckets) place(i, mine[b]++);
  }
}

}  // namespace sedsph
