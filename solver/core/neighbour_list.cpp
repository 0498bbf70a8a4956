#include "core/neighbour_list.hpp"

#include <algorithm>
#include <cmath>

#include "core/stopwatch.hpp"

namespace sedsph {

namespace {
/// Slack on the bounds, relative, so that round-off in the step cannot lose a pair. Dimensionless.
constexpr double kSkinMargin = 0.05;
/// Largest skin chosen to make a list outlive its step, as a fraction of h. Every listed pair costs
/// the same in every pass, inside the support or not: a skin s lists (1 + s / 2h)^2 times the pairs of
/// the support, 1.05 for s = 0.1 h. The list lives until particles may have closed in by s, at most
/// until the next sort. Dimensionless.
constexpr double kMaxSkinOverH = 0.1;
}  // namespace

double NeighbourList::gridEdge() const { return NeighbourSearch::cellEdge(kernel_.support() + kMaxSkinOverH * kernel_.h()); }

double NeighbourList::minimumPeriod() const {
  return NeighbourSearch::minimumPeriod(kernel_.support() + kMaxSkinOverH * kernel_.h());
}

double NeighbourList::skinFor(double vmax) const {
  // Each particle moves by at most stepReach a step and by half of it to the corrector's positions, so
  // a pair closes in by at most stepReach within the step, and by (2 k + 1) stepReach by the corrector
  // of the k-th step after; the list is rebuilt after the sort, sortInterval - 1 steps later at most.
  const double step = (1.0 + kSkinMargin) * stepReach(vmax);
  const double untilSort = step * (2.0 * policy_.sortInterval - 1.0);
  return std::max(step, std::min(untilSort, kMaxSkinOverH * kernel_.h())) + 1e-9 * kernel_.h();
}

void NeighbourList::build(const ParticleSet& ps, double vmax) {
  skin_ = skinFor(vmax);
  search_.build(ps, kernel_, nb_, skin_, kernel_.support() + kMaxSkinOverH * kernel_.h(), policy_.periodic);
  ++builds_;
  layout_ = ps.layout;
  lineage_ = ps.lineage;
  trace_ = ps.trace;
  xValues_ = ps.x;
  zValues_ = ps.z;
  closed_.assign(search_.blocks(), 0.0);
}

bool NeighbourList::follow(const ParticleSet& ps) {
  const std::size_t listed = trace_.size(), n = ps.size();
  if (ps.lineage == 0 || ps.lineage != lineage_ || ps.trace.size() != n || listed != nb_.begin.size()) return false;
  // Both traces ascend: each listed particle is found again or was removed, and a particle the list does
  // not know must come after all it knows (appended), else this is no append-and-remove (a new build).
  to_.assign(listed, NeighbourSearch::kGone);
  std::size_t k = 0;
  for (std::size_t i = 0; i < listed && k < n; ++i) {
    if (ps.trace[k] < trace_[i]) return false;
    if (ps.trace[k] == trace_[i]) to_[i] = static_cast<std::uint32_t>(k++);
  }
  if (k < n && !trace_.empty() && ps.trace[k] <= trace_.back()) return false;
  const std::size_t survivors = k;
  search_.follow(nb_, to_, n);
  // Positions of the last refresh go with their particles; an appended particle's are its own, and its
  // halo is bounded by the skin in keep(), so that every block near it is relisted.
  std::vector<double>& x = shift_;  // scratch until keep() fills it
  for (auto* values : {&xValues_, &zValues_}) {
    x.assign(n, 0.0);
    for (std::size_t i = 0; i < listed; ++i)
      if (to_[i] != NeighbourSearch::kGone) x[to_[i]] = (*values)[i];
    values->swap(x);
  }
  for (std::size_t i = survivors; i < n; ++i) xValues_[i] = ps.x[i], zValues_[i] = ps.z[i];
  closed_.resize(search_.blocks(), 0.0);
  freshFrom_ = survivors;
  layout_ = ps.layout;
  trace_ = ps.trace;
  ++follows_;
  return true;
}

void NeighbourList::boundBlocks(const ParticleSet& ps) {
  const std::size_t n = ps.size(), blocks = closed_.size();
  // A particle outside a block's halo cells is farther than one cell edge, the list radius, from each of
  // its rows: a pair of them that the list misses has then not closed in at all.
  halo_.rebuild(ps.x, ps.z, nb_.radius, policy_.periodic);
  const int nx = halo_.nx(), nz = halo_.nz();
  cellShift_.assign(static_cast<std::size_t>(nx) * static_cast<std::size_t>(nz), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double& c = cellShift_[static_cast<std::size_t>(halo_.cellOf(i))];
    // A particle appended since the last evaluation counts as one that moved by the whole skin.
    c = std::max(c, i < freshFrom_ ? shift_[i] : skin_);
  }
  freshFrom_ = n;
  marked_.assign(blocks, 0);
  const auto nBlocks = static_cast<std::ptrdiff_t>(blocks);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t b = 0; b < nBlocks; ++b) {
    const std::size_t lo = search_.blockStart(static_cast<std::size_t>(b));
    const std::size_t hi = search_.blockStart(static_cast<std::size_t>(b) + 1);
    int x0 = nx, x1 = -1, z0 = nz, z1 = -1;
    for (std::size_t i = lo; i < hi; ++i) {
      const int cx = halo_.cellX(i), cz = halo_.cellZ(i);
      x0 = std::min(x0, cx), x1 = std::max(x1, cx), z0 = std::min(z0, cz), z1 = std::max(z1, cz);
    }
    // One cell around; with a periodic x, every column of cells (across the seam: a bound, not a tight one).
    if (halo_.periodicX())
      x0 = 0, x1 = nx - 1;
    else
      x0 = std::max(x0 - 1, 0), x1 = std::min(x1 + 1, nx - 1);
    z0 = std::max(z0 - 1, 0), z1 = std::min(z1 + 1, nz - 1);
    double shift = 0.0;
    for (int cz = z0; cz <= z1; ++cz)
      for (int cx = x0; cx <= x1; ++cx) shift = std::max(shift, cellShift_[static_cast<std::size_t>(cx + nx * cz)]);
    closed_[b] += shift;
    // Two particles, each moved by at most the bound since the listing, closed in by at most twice it.
    marked_[b] = 2.0 * (1.0 + kSkinMargin) * closed_[b] > skin_;
  }
}

void NeighbourList::keep(const ParticleSet& ps) {
  const auto n = static_cast<std::ptrdiff_t>(ps.size());
  moved_.resize(ps.size());
  shift_.resize(ps.size());
  bool finite = true;
#pragma omp parallel for schedule(static) reduction(&& : finite)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double dx = policy_.periodic.dx(ps.x[i] - xValues_[i]), dz = ps.z[i] - zValues_[i];
    moved_[i] = ps.x[i] != xValues_[i] || ps.z[i] != zValues_[i] ? NeighbourSearch::kMoved : 0;
    shift_[i] = std::sqrt(dx * dx + dz * dz);
    finite = finite && std::isfinite(shift_[i]);
    xValues_[i] = ps.x[i];
    zValues_[i] = ps.z[i];
  }
  // A position gone non-finite: the values only (as many as can be computed); the watchdog stops the run.
  if (!finite) return refresh(ps, nullptr);
  boundBlocks(ps);
  if (std::find(marked_.begin(), marked_.end(), 1) != marked_.end()) {
    if (!search_.relist(ps, nb_, marked_)) {  // a block outgrew its region: a new list, with room
      double v2max = 0.0;
#pragma omp parallel for schedule(static) reduction(max : v2max)
      for (std::ptrdiff_t i = 0; i < n; ++i) v2max = std::max(v2max, ps.vx[i] * ps.vx[i] + ps.vz[i] * ps.vz[i]);
      build(ps, std::sqrt(v2max));
      return;
    }
    ++relists_;
    const auto blocks = static_cast<std::ptrdiff_t>(marked_.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t b = 0; b < blocks; ++b)
      if (marked_[b])
        for (std::size_t i = search_.blockStart(b); i < search_.blockStart(b + 1); ++i) moved_[i] |= NeighbourSearch::kRelisted;
    for (std::size_t b = 0; b < marked_.size(); ++b)
      if (marked_[b]) closed_[b] = 0.0, ++relistedBlocks_;
  }
  refresh(ps, moved_.data());
}

void NeighbourList::refresh(const ParticleSet& ps, const std::uint8_t* moved) {
  const Stopwatch watch(refreshSeconds_);
  NeighbourSearch::refresh(ps, kernel_, nb_, moved);
}

void NeighbourList::update(const ParticleSet& ps) {
  if (!policy_.reuse) {
    search_.build(ps, kernel_, nb_, 0.0, 0.0, policy_.periodic);
    ++builds_;
    return;
  }
  if (matches(ps) || follow(ps)) return keep(ps);
  double v2max = 0.0;
  const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static) reduction(max : v2max)
  for (std::ptrdiff_t i = 0; i < n; ++i) v2max = std::max(v2max, ps.vx[i] * ps.vx[i] + ps.vz[i] * ps.vz[i]);
  build(ps, std::sqrt(v2max));
}

}  // namespace sedsph
