#pragma once
// Neighbour pairs with their geometry and kernel values, built once per force evaluation and read by
// every effect. Effects never evaluate the kernel themselves.
#include <cstdint>
#include <vector>

#include "core/cell_list.hpp"
#include "core/kernel.hpp"
#include "core/particle_set.hpp"

namespace sedsph {

/// Compressed rows: the neighbours of i are k in [begin[i], begin[i+1]), j[k] their indices.
/// Self pairs are excluded; boundary-boundary pairs are excluded (no effect uses them).
struct Neighbours {
  std::vector<std::uint32_t> begin;  // size n + 1
  std::vector<std::uint32_t> j;
  std::vector<double> rx, rz;        // r_ij = r_i - r_j, m
  std::vector<double> w;             // W(|r_ij|), 1/m^2
  std::vector<double> f;             // (dW/dr)/r so that grad_i W_ij = f * r_ij, 1/m^4
  std::size_t pairs() const { return j.size(); }
};

class NeighbourSearch {
 public:
  /// Rebuilds the cell list and the pair list for the current positions.
  void build(const ParticleSet& ps, const Kernel& kernel, Neighbours& out);
  const CellList& cells() const { return cells_; }

 private:
  struct ThreadRows {
    std::vector<std::uint32_t> count, j;
    std::vector<double> rx, rz, w, f;
  };
  CellList cells_;
  std::vector<ThreadRows> rows_;
};

}  // namespace sedsph
