#pragma once
// Neighbour pairs with their geometry and kernel values, built when the particles have moved too far
// for the last list (Simulation decides), refreshed for every force evaluation and read by every effect.
// Effects never evaluate the kernel themselves. r_ij = r_i - r_j is not stored: a loop computes it from
// the positions (x[i] - x[j], the expression the refresh uses, so the same bits), which costs less than
// writing and reading it back.
#include <omp.h>

#include <cstdint>
#include <vector>

#include "core/cell_list.hpp"
#include "core/kernel.hpp"
#include "core/particle_set.hpp"

namespace sedsph {

/// The loops over the rows of pairs give each thread one contiguous range of rows: the hot ones (the
/// kernel refresh, the velocity gradient, the pair pass) the ranges of about equal pairs cut at each
/// listing (forEachRow), the others an even split (schedule(static)). Rows are independent sums, so no
/// result depends on the split. Since the particles are sorted by cell, a thread's rows and most of their
/// neighbours then lie in its own range and stay in its core's cache. Rows handed out dynamically in
/// chunks of 256 balanced the threads as well, but a particle written by one thread was read as a
/// neighbour by the other, and the cache lines moving between the cores cost more: 2 threads ran 15-33 %
/// faster with the even ranges, 3-6 % more on the breach with the cut ones (README, "Performance").
///
/// Rows per chunk of the loops that do hand rows out dynamically, where the work per row varies much and
/// no neighbour is read (the sediment's grains, whose slope window grows with depth).
inline constexpr int kRowsPerChunk = 256;

/// Rows of pairs: the neighbours of particle i are k in [begin[i], end[i]), j[k] their indices in
/// ascending order. Rows of different blocks of rows may be separated by unused slots; the layout does
/// not depend on the thread count. Self pairs and boundary-boundary pairs (which no effect uses) are
/// left out. The list holds every pair closer than `radius` = support + skin when it was built; a pair
/// beyond the support has w = f = 0, so it adds exactly nothing to any sum. Every sum over a row
/// therefore adds the same numbers in the same order whatever the skin, the thread count and the step
/// at which the list was built: reusing a list over steps changes no result.
struct Neighbours {
  std::vector<std::uint32_t> begin, end;  // size n
  std::vector<std::uint32_t> j;
  std::vector<double> w;                  // W(|r_ij|), 1/m^2
  std::vector<double> f;                  // (dW/dr)/r so that grad_i W_ij = f * r_ij, 1/m^4
  std::size_t pairs = 0;                  // number of listed pairs
  /// The rows of each thread in the loops over the rows (forEachRow): thread t takes [cut[t], cut[t + 1]),
  /// ranges of about equal work cut at the last listing for cut.size() - 1 threads.
  std::vector<std::size_t> cut;
  double radius = 0.0;                    // m, list radius at the last build
  Periodicity period;                     // a periodic x: r_ij is the separation of the nearest images
  double eta2 = 0.0;                      // m^2, 0.01 h^2: the viscous terms' regularisation (eq 7)

  /// x_i - x_j of the nearest images (the plain difference when x is not periodic), m.
  double rx(double xi, double xj) const { return period.dx(xi - xj); }
  /// The viscous terms' factor F / (|r_ij|^2 + eta^2) of a pair, 1/m^6. Computed where it is used rather
  /// than stored: at the paper's finest dr the pairs outgrow the caches, and a stored factor costs 8 bytes
  /// written and read again per pair and evaluation (docs/method.md, "The neighbour list").
  double viscousFactor(double f, double r2) const { return f / (r2 + eta2); }
};

/// Runs body(i) for every row i in [0, n), each thread over its own contiguous range: that of nb.cut when
/// it was cut for this team and these rows, else an even split. Rows are independent sums, so no result
/// depends on the ranges.
template <class Body>
void forEachRow(const Neighbours& nb, std::size_t n, Body&& body) {
#pragma omp parallel
  {
    const auto threads = static_cast<std::size_t>(omp_get_num_threads());
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const bool fits = nb.cut.size() == threads + 1 && nb.cut.back() == n;
    const std::size_t lo = fits ? nb.cut[t] : n * t / threads, hi = fits ? nb.cut[t + 1] : n * (t + 1) / threads;
    for (std::size_t i = lo; i < hi; ++i) body(i);
  }
}

class NeighbourSearch {
 public:
  /// Bits of the per-particle state that refresh() reads.
  static constexpr std::uint8_t kMoved = 1, kRelisted = 2;
  /// Rebuilds the cell list and the pairs closer than support + skin for the current positions, on
  /// cells sized for a radius of at least `maxRadius` (so that the grid is the same for every skin up
  /// to maxRadius - support: the grid Simulation sorts the particles by).
  void build(const ParticleSet& ps, const Kernel& kernel, Neighbours& out, double skin = 0.0,
             double maxRadius = 0.0, const Periodicity& period = {});
  /// Edge of the search cells for a list radius up to maxRadius, m.
  static double cellEdge(double maxRadius);
  /// The shortest period a periodic x may have for a list radius up to maxRadius: the cells searched
  /// around a particle must not meet themselves across the seam, m.
  static double minimumPeriod(double maxRadius);
  /// Recomputes r_ij, W and F of the listed pairs for the current positions (same particles, same
  /// order as the last build). Exact as long as no pair has closed in by more than the skin. With
  /// `moved` (per particle: bit kMoved, it has moved since the last refresh; bit kRelisted, its row was
  /// relisted since), a pair of two particles that have not moved keeps its values: they are the same
  /// function of the same positions, so the same bits.
  static void refresh(const ParticleSet& ps, const Kernel& kernel, Neighbours& out,
                      const std::uint8_t* moved = nullptr);
  /// Relists the rows of the blocks marked (block b: rows [blockStart(b), blockStart(b + 1))) for the current
  /// positions with the last build's radius, each in its own region of the list; the other rows keep their
  /// pairs. Leaves the values of the relisted rows to the caller's refresh. Returns false, with the list
  /// unusable until the next build, if a block outgrew its region.
  bool relist(const ParticleSet& ps, Neighbours& out, const std::vector<std::uint8_t>& marked);
  /// Follows the particles over appends and removals in order (ParticleSet::trace): to[i] is the new
  /// index of the listed particle i, or kGone, and the particles the list does not know are the last,
  /// from the survivors' count to n. A survivor's row keeps its pairs with survivors, renumbered, and
  /// their values; each block keeps its region and its survivors; the appended particles get blocks
  /// and regions of their own with empty rows, for the caller to relist (with every row that may have
  /// one of them as a neighbour).
  void follow(Neighbours& out, const std::vector<std::uint32_t>& to, std::size_t n);
  static constexpr std::uint32_t kGone = 0xFFFFFFFFu;
  /// Rows per block of the list at a build: each block fills its own region, blocks are handed to the
  /// threads dynamically, so the layout of the list does not depend on the thread count. Removals shrink
  /// the blocks until the next build.
  static constexpr std::size_t kRowsPerBlock = 64;
  /// Wall time of the kernel values computed by build() so far, s (a benchmark's share of the search).
  double buildRefreshSeconds() const { return buildRefreshSeconds_; }
  std::size_t blocks() const { return found_.size(); }
  /// Rows of block b: [blockStart(b), blockStart(b + 1)).
  std::size_t blockStart(std::size_t b) const { return blockStart_[b]; }

 private:
  /// Lists the neighbours j of particles [lo, hi) from slot `base` on, at most `capacity` of them;
  /// returns the number found (which may exceed the capacity).
  /// `row`: the calling thread's scratch for one row's candidates.
  std::size_t fillBlock(const ParticleSet& ps, Neighbours& out, std::size_t lo, std::size_t hi,
                        std::size_t base, std::size_t capacity, double radius, std::vector<std::uint32_t>& row) const;
  /// One scratch row per thread of the largest team.
  void sizeScratch();
  /// Cuts the rows into one range of whole blocks a thread of OpenMP's team, of about equal work (the
  /// blocks' pairs as last listed, and kRowWork a row).
  void cutRows(Neighbours& out, std::size_t n) const;

  CellList cells_;
  std::vector<std::size_t> capacity_;  // per block of rows, from the previous build
  std::vector<std::size_t> base_;      // first slot of each block's region at the last build
  std::vector<std::size_t> found_;     // pairs of each block at its last listing
  std::vector<std::size_t> blockStart_; // first row of each block, and the row count
  std::vector<std::vector<std::uint32_t>> rows_;  // per thread: fillBlock's candidates of a row
  std::vector<std::size_t> startScratch_;
  std::vector<std::uint32_t> beginScratch_, endScratch_;
  double cellEdge_ = 0.0;              // m, of the last build's grid
  double buildRefreshSeconds_ = 0.0;   // s
};

}  // namespace sedsph
