#include "core/neighbours.hpp"

#include <algorithm>
#include <cmath>

#include "core/stopwatch.hpp"

namespace sedsph {

namespace {
/// Headroom of each block's pair capacity over its last count. Dimensionless.
constexpr double kCapacityHeadroom = 1.25;
/// Capacity guess per particle for the first build: the kernel support holds pi (2.4)^2 ~ 18 lattice
/// neighbours at h = 1.2 dr and 25 at h = 1.41 dr; 32 covers both with room for compression.
constexpr std::size_t kFirstGuessPerParticle = 32;
/// The work of a row itself in the loops over the rows, besides its pairs, in pair evaluations (its own
/// loads, the sums' stores): how the rows are cut between the threads (cutRows). A guess: the cut only
/// moves the rows between the threads, never a result.
constexpr double kRowWork = 2.0;
/// Cells per search radius: cells of half the radius, searched two cells out, test (5/2)^2 = 6.25 r^2
/// of area per particle instead of 9 r^2 for cells of the radius (the circle is pi r^2). Dimensionless.
constexpr int kCellsPerRadius = 2;
}  // namespace

std::size_t NeighbourSearch::fillBlock(const ParticleSet& ps, Neighbours& out, std::size_t lo, std::size_t hi,
                                       std::size_t base, std::size_t capacity, double radius,
                                       std::vector<std::uint32_t>& row) const {
  const double radius2 = radius * radius;
  const auto sorted = cells_.sorted();
  const int nx = cells_.nx(), nz = cells_.nz();
  const double* __restrict x = ps.x.data();
  const double* __restrict z = ps.z.data();
  std::size_t at = base;
  const std::size_t limit = base + capacity;
  std::size_t found = 0;
  for (std::size_t i = lo; i < hi; ++i) {
    const bool boundaryI = ps.isBoundary(i);
    const int cx = cells_.cellX(i), cz = cells_.cellZ(i);
    const double xi = x[i], zi = z[i];
    // Row-major cells: the cells cx-R..cx+R of a row are contiguous in sorted order; across a periodic
    // seam they are two runs, [cx-R+nx, nx) and [0, cx+R-nx].
    constexpr int R = kCellsPerRadius;
    int runs[2][2] = {{std::max(cx - R, 0), std::min(cx + R, nx - 1)}, {0, -1}};
    if (cells_.periodicX()) {
      if (cx - R < 0) runs[1][0] = cx - R + nx, runs[1][1] = nx - 1;
      if (cx + R >= nx) runs[1][0] = 0, runs[1][1] = cx + R - nx;
    }
    // The candidates of every run go to `row`, each written and kept or not without a branch: about
    // half the candidates of a search two cells of half the radius out lie outside the radius, a branch
    // the processor cannot predict (the list's content is the same either way).
    std::size_t length = 0;
    for (int zc = std::max(cz - R, 0); zc <= std::min(cz + R, nz - 1); ++zc) {
      const int cellRow = nx * zc;
      for (const auto& run : runs) {
        const std::uint32_t kBegin = cells_.start(cellRow + run[0]), kEnd = cells_.start(cellRow + run[1] + 1);
        if (kEnd <= kBegin) continue;
        if (row.size() < length + (kEnd - kBegin)) row.resize(2 * (length + (kEnd - kBegin)));
        std::uint32_t* __restrict to = row.data();
        for (std::uint32_t k = kBegin; k < kEnd; ++k) {
          const std::uint32_t j = sorted[k];
          const double rx = out.rx(xi, x[j]), rz = zi - z[j];
          const bool listed = (rx * rx + rz * rz < radius2) & (j != i) & !(boundaryI & ps.isBoundary(j));
          to[length] = j;
          length += listed;
        }
      }
    }
    // Rows ascending in j: the order of a row then depends only on which pairs it holds, not on the
    // cells at the time of the build. Right after the particles are sorted by these cells the row is
    // already ascending (cells row-major, stable within a cell) and this costs one comparison a pair.
    std::uint32_t* r = row.data();
    for (std::size_t a = 1; a < length; ++a) {
      const std::uint32_t v = r[a];
      std::size_t b = a;
      for (; b > 0 && r[b - 1] > v; --b) r[b] = r[b - 1];
      r[b] = v;
    }
    found += length;
    out.begin[i] = static_cast<std::uint32_t>(std::min(at, limit));
    // Overflow: keep counting, the caller rebuilds with more room.
    const std::size_t stored = std::min(length, limit - std::min(at, limit));
    std::copy(r, r + stored, out.j.begin() + static_cast<std::ptrdiff_t>(std::min(at, limit)));
    at = std::min(at, limit) + stored;
    out.end[i] = static_cast<std::uint32_t>(at);
  }
  return found;
}

namespace {
template <KernelType T, bool Periodic>
void refreshRows(const ParticleSet& ps, const Kernel& kernel, Neighbours& out, const std::uint8_t* moved) {
  const double invH = kernel.invH(), alpha = kernel.alpha(), alphaOverH2 = kernel.alphaOverH2();
  const double* __restrict x = ps.x.data();
  const double* __restrict z = ps.z.data();
  const std::uint32_t* __restrict js = out.j.data();
  double* __restrict ws = out.w.data();
  double* __restrict fs = out.f.data();
  const auto pairValues = [&](double xi, double zi, std::uint32_t k) {
    const std::uint32_t j = js[k];
    const double rx = Periodic ? out.period.dx(xi - x[j]) : xi - x[j], rz = zi - z[j], r2 = rx * rx + rz * rz;
    double w, f;
    Kernel::evaluate<T>(std::sqrt(r2), invH, alpha, alphaOverH2, w, f);  // 0 beyond the support
    ws[k] = w;
    fs[k] = f;
  };
  forEachRow(out, ps.size(), [&](std::size_t i) {
    const double xi = x[i], zi = z[i];
    const std::uint32_t kBegin = out.begin[i], kEnd = out.end[i];
    if (moved && !moved[i]) {  // a resting row (a wall, a frozen grain): only its pairs with moving particles
      for (std::uint32_t k = kBegin; k < kEnd; ++k)
        if (moved[js[k]] & NeighbourSearch::kMoved) pairValues(xi, zi, k);
      return;
    }
#pragma omp simd
    for (std::uint32_t k = kBegin; k < kEnd; ++k) pairValues(xi, zi, k);
  });
}
}  // namespace

void NeighbourSearch::refresh(const ParticleSet& ps, const Kernel& kernel, Neighbours& out, const std::uint8_t* moved) {
  const bool periodic = out.period.active();
  if (kernel.type() == KernelType::CubicSpline)
    periodic ? refreshRows<KernelType::CubicSpline, true>(ps, kernel, out, moved)
             : refreshRows<KernelType::CubicSpline, false>(ps, kernel, out, moved);
  else
    periodic ? refreshRows<KernelType::WendlandC2, true>(ps, kernel, out, moved)
             : refreshRows<KernelType::WendlandC2, false>(ps, kernel, out, moved);
}

void NeighbourSearch::sizeScratch() {
  const auto threads = static_cast<std::size_t>(std::max(omp_get_max_threads(), 1));
  if (rows_.size() < threads) rows_.resize(threads);
}

double NeighbourSearch::cellEdge(double maxRadius) { return maxRadius / kCellsPerRadius; }

double NeighbourSearch::minimumPeriod(double maxRadius) { return (2 * kCellsPerRadius + 1) * cellEdge(maxRadius); }

void NeighbourSearch::build(const ParticleSet& ps, const Kernel& kernel, Neighbours& out, double skin,
                            double maxRadius, const Periodicity& period) {
  const std::size_t n = ps.size();
  out.radius = kernel.support() + skin;
  out.period = period;
  out.eta2 = constants::kViscousEta2OverH2 * kernel.h() * kernel.h();
  cellEdge_ = cellEdge(std::max(out.radius, maxRadius));
  cells_.rebuild(ps.x, ps.z, cellEdge_, period);
  out.begin.resize(n);
  out.end.resize(n);
  const std::size_t blocks = (n + kRowsPerBlock - 1) / kRowsPerBlock;
  blockStart_.resize(blocks + 1);
  for (std::size_t b = 0; b <= blocks; ++b) blockStart_[b] = std::min(n, b * kRowsPerBlock);
  if (capacity_.size() != blocks) capacity_.assign(blocks, kRowsPerBlock * kFirstGuessPerParticle);
  std::vector<std::size_t>& found = found_;
  found.assign(blocks, 0);
  sizeScratch();

  // Each block of rows is filled straight into its own region of the output; a block that outgrows
  // its region is rebuilt once with the capacity it needed.
  for (int attempt = 0; attempt < 2; ++attempt) {
    std::vector<std::size_t>& base = base_;
    base.assign(blocks + 1, 0);
    for (std::size_t b = 0; b < blocks; ++b) base[b + 1] = base[b] + capacity_[b];
    if (out.j.size() < base[blocks]) {
      for (auto* v : {&out.w, &out.f}) v->resize(base[blocks]);
      out.j.resize(base[blocks]);
    }
    bool overflow = false;
#pragma omp parallel for schedule(dynamic, 1) reduction(|| : overflow)
    for (std::size_t b = 0; b < blocks; ++b) {
      found[b] = fillBlock(ps, out, blockStart_[b], blockStart_[b + 1], base[b], capacity_[b], out.radius, rows_[omp_get_thread_num()]);
      overflow = overflow || found[b] > capacity_[b];
    }
    for (std::size_t b = 0; b < blocks; ++b)
      capacity_[b] = std::max(capacity_[b], static_cast<std::size_t>(kCapacityHeadroom * static_cast<double>(found[b])) + 64);
    if (!overflow) break;
  }
  out.pairs = 0;
  for (std::size_t f : found) out.pairs += f;
  cutRows(out, n);
  const Stopwatch watch(buildRefreshSeconds_);
  refresh(ps, kernel, out);
}

void NeighbourSearch::follow(Neighbours& out, const std::vector<std::uint32_t>& to, std::size_t n) {
  const std::size_t blocks = found_.size();
  // Each block keeps its region and its survivors, which are consecutive in the new order.
  std::vector<std::size_t>& start = startScratch_;
  start.assign(blocks + 1, 0);
  std::size_t survivors = 0, firstGone = to.size();
  for (std::size_t b = 0; b < blocks; ++b) {
    start[b] = survivors;
    for (std::size_t i = blockStart_[b]; i < blockStart_[b + 1]; ++i) {
      if (to[i] == kGone) firstGone = std::min(firstGone, i);
      survivors += to[i] != kGone;
    }
  }
  start[blocks] = survivors;
  beginScratch_.resize(n);
  endScratch_.resize(n);
  std::uint32_t* __restrict js = out.j.data();
  double* __restrict ws = out.w.data();
  double* __restrict fs = out.f.data();
  const auto nBlocks = static_cast<std::ptrdiff_t>(blocks);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t b = 0; b < nBlocks; ++b) {
    std::size_t pairs = 0;
    for (std::size_t i = blockStart_[b]; i < blockStart_[b + 1]; ++i) {
      if (to[i] == kGone) continue;
      // The row keeps its slots and its pairs with survivors, renumbered: the new numbers ascend as the
      // old ones did, so the row stays ascending, and its values stay those of the same two particles.
      // Only the pairs after a removed neighbour move (and the numbers from the first removed particle on).
      std::uint32_t kept = out.begin[i];
      if (out.end[i] > out.begin[i] && js[out.end[i] - 1] >= firstGone)
        for (std::uint32_t k = out.begin[i]; k < out.end[i]; ++k) {
          const std::uint32_t j = to[js[k]];
          if (j == kGone) continue;
          js[kept] = j;
          if (kept != k) ws[kept] = ws[k], fs[kept] = fs[k];
          ++kept;
        }
      else
        kept = out.end[i];
      beginScratch_[to[i]] = out.begin[i];
      endScratch_[to[i]] = kept;
      pairs += kept - out.begin[i];
    }
    found_[b] = pairs;
  }
  // The appended particles: blocks of their own, each with a region of room for the first guess of
  // pairs, and rows empty until the caller relists them.
  for (std::size_t lo = survivors; lo < n; lo += kRowsPerBlock) {
    const std::size_t hi = std::min(n, lo + kRowsPerBlock), first = base_.back();
    for (std::size_t i = lo; i < hi; ++i) beginScratch_[i] = endScratch_[i] = static_cast<std::uint32_t>(first);
    base_.push_back(first + kRowsPerBlock * kFirstGuessPerParticle);
    start.push_back(hi);
    found_.push_back(0);
  }
  if (out.j.size() < base_.back()) {
    for (auto* v : {&out.w, &out.f}) v->resize(base_.back());
    out.j.resize(base_.back());
  }
  out.begin.swap(beginScratch_);
  out.end.swap(endScratch_);
  blockStart_.swap(start);
  out.pairs = 0;
  for (std::size_t f : found_) out.pairs += f;
  cutRows(out, n);
}

void NeighbourSearch::cutRows(Neighbours& out, std::size_t n) const {
  const auto threads = static_cast<std::size_t>(std::max(omp_get_max_threads(), 1));
  const std::size_t blocks = found_.size();
  const auto work = [&](std::size_t b) {
    return static_cast<double>(found_[b]) + kRowWork * static_cast<double>(blockStart_[b + 1] - blockStart_[b]);
  };
  double total = 0.0;
  for (std::size_t b = 0; b < blocks; ++b) total += work(b);
  out.cut.assign(threads + 1, n);
  out.cut[0] = 0;
  double sum = 0.0;
  std::size_t t = 1;
  for (std::size_t b = 0; b < blocks && t < threads; ++b) {
    sum += work(b);
    while (t < threads && sum >= total * static_cast<double>(t) / static_cast<double>(threads))
      out.cut[t++] = blockStart_[b + 1];
  }
}

bool NeighbourSearch::relist(const ParticleSet& ps, Neighbours& out, const std::vector<std::uint8_t>& marked) {
  const std::size_t n = ps.size(), blocks = marked.size();
  if (blocks != found_.size() || base_.size() != blocks + 1 || blockStart_.back() != n) return false;
  cells_.rebuild(ps.x, ps.z, cellEdge_, out.period);
  sizeScratch();
  bool overflow = false;
#pragma omp parallel for schedule(dynamic, 1) reduction(|| : overflow)
  for (std::size_t b = 0; b < blocks; ++b) {
    if (!marked[b]) continue;
    found_[b] = fillBlock(ps, out, blockStart_[b], blockStart_[b + 1], base_[b], base_[b + 1] - base_[b], out.radius, rows_[omp_get_thread_num()]);
    overflow = overflow || found_[b] > base_[b + 1] - base_[b];
  }
  out.pairs = 0;
  for (std::size_t f : found_) out.pairs += f;
  cutRows(out, n);
  return !overflow;
}

}  // namespace sedsph
