#pragma once
// The neighbour list of a run and when to rebuild it. A list built with a skin is kept over steps while no
// pair can have closed in by more than the skin (its geometry and kernel values refreshed for every
// evaluation), and rebuilt when one may have, or when the particles were reordered; particles appended and
// removed in order it follows (ParticleSet::trace), relisting the blocks near the new ones. The results do
// not depend on when it was built (see Neighbours), so reuse is pure speed.
// Each block of rows is judged on its own: before every evaluation it adds to its bound the largest
// displacement since the last evaluation among the particles near its rows (its halo: on a grid of edge
// support + skin, the box of cells around its rows, one cell wider on every side), and it is relisted when
// twice that bound could exceed the skin. A few fast particles at an outlet then relist their own blocks,
// not the whole list. Why the bound holds: docs/method.md, "The neighbour list".
#include <cstdint>
#include <vector>

#include "core/neighbours.hpp"

namespace sedsph {

class NeighbourList {
 public:
  struct Policy {
    double dtMax = 0.0;     // s, a bound on every step (the fixed dt, or cfl h / c0)
    int sortInterval = 1;   // steps between reorderings by cell, which rebuild the list
    bool reuse = true;      // false: a search for every evaluation (the straightforward way)
    Periodicity periodic;
  };
  NeighbourList(const Kernel& kernel, Policy policy) : kernel_(kernel), policy_(policy) {}

  /// Before every force evaluation: keeps the list for the current positions (relisting the blocks whose
  /// bound has run out, refreshing the values), or builds it anew when the particles were added, removed
  /// or reordered since.
  void update(const ParticleSet& ps);

  const Neighbours& pairs() const { return nb_; }
  long builds() const { return builds_; }  // list builds so far (the other evaluations refreshed)
  long relists() const { return relists_; }  // relistings of some blocks between builds
  long relistedBlocks() const { return relistedBlocks_; }  // blocks relisted by them
  long follows() const { return follows_; }  // lists kept over appends and removals (ParticleSet::trace)
  /// Wall time spent computing the pairs' kernel values (W, F) so far, builds and refreshes, s: the part of
  /// update() that any SPH code spends, with a list or without.
  double kernelSeconds() const { return refreshSeconds_ + search_.buildRefreshSeconds(); }
  /// The edge of the search grid, which is also the grid to sort the particles by (so that a list built
  /// right after the sort has its rows ascending already), m.
  double gridEdge() const;
  /// The shortest period a periodic x may have with this grid, m.
  double minimumPeriod() const;

 private:
  /// A list has been built for the particles as they are now indexed (none added, removed or sorted since).
  bool matches(const ParticleSet& ps) const { return skin_ >= 0.0 && layout_ == ps.layout; }
  /// How far the fastest particle moves in one step at most, m.
  double stepReach(double vmax) const { return policy_.dtMax * vmax; }
  double skinFor(double vmax) const;
  void build(const ParticleSet& ps, double vmax);
  /// After particles were only appended and removed in order since the list's last update (one lineage):
  /// renumbers the list for them instead of a new build. False if they were otherwise changed.
  bool follow(const ParticleSet& ps);
  /// Keeps the list for the current positions: relists the blocks whose bound has run out (all of them
  /// if a block outgrew its region), then refreshes the values, recomputing only the pairs with a particle
  /// that has moved since the last refresh and the relisted rows.
  void keep(const ParticleSet& ps);
  /// The largest displacement since the last evaluation in each block's halo, added to its bound; marks
  /// the blocks whose bound has run out.
  void boundBlocks(const ParticleSet& ps);

  const Kernel& kernel_;
  Policy policy_;
  NeighbourSearch search_;
  Neighbours nb_;
  std::vector<double> xValues_, zValues_;  // positions the list's values are of (the last refresh), m
  std::vector<std::uint8_t> moved_;        // per particle: NeighbourSearch::kMoved, kRelisted bits
  std::vector<double> shift_;              // per particle: displacement since the last refresh, m
  std::vector<double> closed_;             // per block: bound on how far a pair has closed in since its listing, m
  std::vector<std::uint8_t> marked_;       // per block: to relist
  std::vector<double> cellShift_;          // per halo cell: the largest shift in it, m
  CellList halo_;                          // grid of the halo bounds
  long relists_ = 0, relistedBlocks_ = 0;
  std::uint64_t layout_ = 0;             // ParticleSet::layout at the last build or follow
  std::uint64_t lineage_ = 0;            // ParticleSet::lineage and trace of the particles listed
  std::vector<std::uint32_t> trace_;
  std::vector<std::uint32_t> to_;        // follow(): new index of each listed particle
  std::size_t freshFrom_ = static_cast<std::size_t>(-1);  // particles appended since the last evaluation: [freshFrom_, n)
  long follows_ = 0;
  double refreshSeconds_ = 0.0;          // s, keep()'s refreshes
  /// The values for the current positions (NeighbourSearch::refresh), timed.
  void refresh(const ParticleSet& ps, const std::uint8_t* moved);
  double skin_ = -1.0;                   // skin of the last build, m (< 0: none)
  long builds_ = 0;
};

}  // namespace sedsph
