#pragma once
#include <cstdint>
#include <span>
#include <vector>

namespace sedsph {

/// v[k] <- v[order[k]] using a scratch buffer that is reused between calls (no allocation after the first).
template <class T>
void applyPermutation(std::vector<T>& v, std::span<const std::uint32_t> order, std::vector<T>& scratch) {
  scratch.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = v[order[k]];
  v.swap(scratch);
}

}  // namespace sedsph
