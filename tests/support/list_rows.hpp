#pragma once
// A row of a neighbour list as the sums see it, for tests that compare a kept list with a fresh search.
#include <cstdint>
#include <vector>

#include "core/neighbours.hpp"

namespace sedsph::test {

/// One listed pair with its values.
struct ListEntry {
  std::uint32_t j;
  double w, f;
  bool operator==(const ListEntry&) const = default;
};

/// The pairs of row i inside the support (values not both zero), in list order: the pairs beyond it add
/// exact zeros to every sum, so two lists with these rows equal give the same bits.
inline std::vector<ListEntry> supportRow(const Neighbours& nb, std::size_t i) {
  std::vector<ListEntry> out;
  for (std::uint32_t k = nb.begin[i]; k < nb.end[i]; ++k)
    if (nb.w[k] != 0.0 || nb.f[k] != 0.0) out.push_back({nb.j[k], nb.w[k], nb.f[k]});
  return out;
}

}  // namespace sedsph::test
