#include "effects/sediment_columns.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <omp.h>

#include "core/bucket_sort.hpp"

namespace sedsph {

namespace {
/// Grains closer than this are in contact: the lattice's first and diagonal neighbours (dr, 1.41 dr),
/// with room for compression and disorder. In units of dr.
constexpr double kContactOverDr = 1.5;
/// A grain below supports one above when dz > this x |dx|: a cone of 63 deg about the downward
/// vertical, which holds the two grains under a grain of a hexagonal packing (dz / |dx| = 1.73) and the
/// diagonals of a square one (1). Dimensionless.
constexpr double kGrainConeDzOverDx = 0.5;
/// A wall particle supports a grain when dz > this x |dx|, a cone of 34 deg: a floor holds what lies on it
/// (its top layer lies dr below the first row of grains and within dr/2 of every grain horizontally,
/// dz / |dx| >= 2), a vertical wall does not hold a grain beside it (its nearest particles below the grain
/// are its diagonals, dz / |dx| = 1). Dimensionless.
constexpr double kWallConeDzOverDx = 1.5;
/// A gap between two particles of a column that ends the water body above a grain (the hydrostatic start
/// joins particles closer than 1.5 dr; 2 dr leaves room for disorder), and a wall chain. In units of dr.
constexpr double kColumnGapOverDr = 2.0;
/// Smallest half-width of the slope window, in columns (3.3 h at h = 1.2 dr): the least-squares slope of 9
/// column heights, each known to +-dr/2, scatters by about 2 deg; over 5 it would scatter by 5 deg, enough to
/// release grains of a 1:2 slope (26.6 deg) as steeper than 31 deg.
constexpr long kMinSlopeHalfWindow = 4;
/// Columns handed to a thread at a time in the per-column scan.
constexpr int kColumnsPerChunk = 8;
}  // namespace

long SedimentColumns::wrapColumn(long c) const {
  const long nc = static_cast<long>(columns_);
  return cfg_.periodic.active() ? (c % nc + nc) % nc : c;
}

std::size_t SedimentColumns::columnOf(double x, double z) const {
  const double dr = cfg_.dr;
  if (!std::isfinite(x) || !std::isfinite(z)) return columns_;  // the watchdog stops such a state
  if (cfg_.periodic.active()) {
    const auto c = static_cast<std::size_t>(std::floor((cfg_.periodic.wrap(x) - cfg_.periodic.x0) / dr));
    return std::min(c, columns_ - 1);
  }
  const double c = std::floor(x / dr) - static_cast<double>(firstColumn_);
  return c >= 0.0 && c < static_cast<double>(columns_) ? static_cast<std::size_t>(c) : columns_;
}

void SedimentColumns::update(const ParticleSet& ps, const Neighbours& nb, const PhaseTable& phases, const Ranks& ranks) {
  Decomposition* const d = ranks.decomposition();
  const std::size_t size = ps.size();
  for (auto* v : {&pw, &sigmaV, &tanSlope}) v->resize(size);
  supported.resize(size);
  if (size == 0 && !d) return;  // on several ranks a rank without particles still joins every exchange
  const auto sn = static_cast<std::ptrdiff_t>(size);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < sn; ++i) {
    pw[i] = sigmaV[i] = tanSlope[i] = 0.0;
    supported[i] = 0;
  }
  sortColumns(ps, d);
  findSupport(ps, nb, d);
  surface_.assign(columns_, 0.0);
  state_.assign(columns_, kNoGround);
  const auto nc = static_cast<std::ptrdiff_t>(columns_);
  // Dynamic: the columns through the embankment hold many grains, those of the channel beyond it few.
#pragma omp parallel for schedule(dynamic, kColumnsPerChunk)
  for (std::ptrdiff_t c = 0; c < nc; ++c) scanColumn(ps, phases, static_cast<std::size_t>(c));
  if (d) shareSurfaces(*d);
  // A column that disorder left without a grain on top, between two higher ones, takes the lower of them.
  std::vector<double> filled = surface_;
  for (long c = 0; c < static_cast<long>(columns_); ++c) {
    const long l = wrapColumn(c - 1), r = wrapColumn(c + 1);
    if (l < 0 || r >= static_cast<long>(columns_) || state_[c] == kNoGround) continue;
    if (state_[l] == kGrainTop && state_[r] == kGrainTop)
      filled[c] = std::max(surface_[c], std::min(surface_[l], surface_[r]));
  }
  surface_.swap(filled);
  findReach(d);
  const double rhoW = cfg_.water < 0 ? 0.0 : phases[static_cast<std::size_t>(cfg_.water)].rho0;
  // Dynamic: a grain's slope window grows with its depth, and the particles are stored by rows of cells
  // upwards, so the deep grains all lie in the first part of the range (halves by index: 4.3 % of a
  // dr = 0.0025 m breach's samples on one thread, 1.0 % on the other). Unlike the loops over the rows of
  // pairs (core/neighbours.hpp), it reads no neighbour's data.
#pragma omp parallel for schedule(dynamic, kRowsPerChunk)
  for (std::ptrdiff_t i = 0; i < sn; ++i) {
    if (!supported[i]) continue;
    const double depth = std::max(surface_[column_[i]] - ps.z[i], 0.0);
    const double rho = phases[ps.phase[i]].rho0 - (pw[i] > 0.0 ? rhoW : 0.0);
    sigmaV[i] = std::max(rho * cfg_.g * depth, 0.0);
    tanSlope[i] = slope(column_[i], depth);
  }
}

void SedimentColumns::sortColumns(const ParticleSet& ps, Decomposition* ranks) {
  const std::size_t size = ps.size();
  if (cfg_.periodic.active()) {
    columns_ = static_cast<std::size_t>(std::llround(cfg_.periodic.length / cfg_.dr));
  } else {
    // Columns span the walls (the domain; a particle beyond them is off any bed), or every particle when
    // the scene has no wall; on several ranks, those of every rank.
    bool walls = std::any_of(ps.kind.begin(), ps.kind.end(), [](Kind kind) { return kind != Kind::Fluid; });
    if (ranks) walls = ranks->comm().any(walls);
    double lo = 1e300, hi = -1e300;
    const auto n = static_cast<std::ptrdiff_t>(size);
#pragma omp parallel for schedule(static) reduction(min : lo) reduction(max : hi)
    for (std::ptrdiff_t i = 0; i < n; ++i)
      if ((ps.isBoundary(static_cast<std::size_t>(i)) || !walls) && std::isfinite(ps.x[i]))
        lo = std::min(lo, ps.x[i]), hi = std::max(hi, ps.x[i]);
    if (ranks) lo = ranks->comm().minimum(lo), hi = ranks->comm().maximum(hi);
    firstColumn_ = lo <= hi ? static_cast<long>(std::floor(lo / cfg_.dr)) : 0;
    columns_ = lo <= hi ? static_cast<std::size_t>(static_cast<long>(std::floor(hi / cfg_.dr)) - firstColumn_ + 1) : 0;
  }
  column_.resize(size);
  const auto n = static_cast<std::ptrdiff_t>(size);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) column_[i] = columnOf(ps.x[i], ps.z[i]);
  byColumn_.resize(size);  // by column in index order; bucket columns_: outside every column
  bucketSort(
      size, columns_ + 1, [&](std::size_t i) { return column_[i]; },
      [&](std::size_t i, std::size_t slot) { byColumn_[slot] = {ps.z[i], ps.id[i], static_cast<std::uint32_t>(i)}; },
      start_, sortCounts_);
}

void SedimentColumns::findSupport(const ParticleSet& ps, const Neighbours& nb, Decomposition* ranks) {
  // Bottom up, so that every grain below one has been decided before it: sorted by (z, id), first into
  // layers dr thick (a counting sort), then each layer on its own, in parallel (the same order).
  const auto n = static_cast<std::ptrdiff_t>(ps.size());
  const auto isGrain = [&](std::size_t i) { return active(ps, i) && column_[i] != columns_; };
  double zLow = 1e300, zHigh = -1e300;
  std::size_t count = 0;
#pragma omp parallel for schedule(static) reduction(min : zLow) reduction(max : zHigh) reduction(+ : count)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    if (isGrain(static_cast<std::size_t>(i))) zLow = std::min(zLow, ps.z[i]), zHigh = std::max(zHigh, ps.z[i]), ++count;
  const auto layerOf = [&](std::size_t i) { return static_cast<std::size_t>((ps.z[i] - zLow) / cfg_.dr); };
  const std::size_t layerCount = count > 0 ? static_cast<std::size_t>((zHigh - zLow) / cfg_.dr) + 1 : 0;
  byHeight_.resize(count);
  bucketSort(
      ps.size(), layerCount, [&](std::size_t i) { return isGrain(i) ? layerOf(i) : layerCount; },
      [&](std::size_t i, std::size_t slot) { byHeight_[slot] = {ps.z[i], ps.id[i], static_cast<std::uint32_t>(i)}; },
      layerStart_, sortCounts_);
  const auto layers = static_cast<std::ptrdiff_t>(layerStart_.size()) - 1;
#pragma omp parallel for schedule(dynamic, 4)
  for (std::ptrdiff_t l = 0; l < layers; ++l)
    std::sort(byHeight_.begin() + static_cast<std::ptrdiff_t>(layerStart_[l]),
              byHeight_.begin() + static_cast<std::ptrdiff_t>(layerStart_[l + 1]),
              [](const Entry& a, const Entry& b) { return a.z != b.z ? a.z < b.z : a.id < b.id; });
  // The supported grains are the least set closed under "rests on a wall or on a supported grain in
  // contact below it": any sweep that marks a grain only when one of its supports is marked, and ends with
  // a sweep bottom up over every unmarked grain, finds exactly that set. First each thread sweeps the grains
  // of its own strip of columns bottom up, reading only its own strip's marks (so no thread reads what
  // another writes); then one serial sweep bottom up over the grains left unmarked adds those whose chain
  // crosses a strip's edge. The set, and so every bit after it, does not depend on the number of strips.
  const int strips = std::max(1, std::min({cfg_.strips > 0 ? cfg_.strips : omp_get_max_threads(), int{kNoStrip} - 1,
                                           static_cast<int>(std::min<std::size_t>(columns_, kNoStrip))}));
  const double contact2 = kContactOverDr * kContactOverDr * cfg_.dr * cfg_.dr;
  const auto restsOnSupport = [&](std::uint32_t i, int strip) {
    for (std::uint32_t slot = nb.begin[i]; slot < nb.end[i]; ++slot) {
      const std::uint32_t j = nb.j[slot];
      const double dx = std::abs(nb.rx(ps.x[i], ps.x[j])), dz = ps.z[i] - ps.z[j];
      if (dx * dx + dz * dz >= contact2) continue;
      if (ps.isBoundary(j) ? dz > kWallConeDzOverDx * dx
                           : (strip < 0 || stripOf_[j] == strip) && supported[j] && dz > kGrainConeDzOverDx * dx)
        return true;
    }
    return false;
  };
  if (strips > 1 && !byHeight_.empty()) {
    // Strips of whole columns with about equal numbers of grains (equal numbers of columns gave one thread a
    // tenth of the embankment's grains and the other the rest, and the pass took longer than one sweep).
    std::vector<std::size_t>& stripOfColumn = stripOfColumn_;  // first each column's grains, then its strip
    stripOfColumn.assign(columns_, 0);
    for (const Entry& e : byHeight_) ++stripOfColumn[column_[e.i]];
    const auto stripCount = static_cast<std::size_t>(strips);
    for (std::size_t c = 0, before = 0; c < columns_; ++c) {
      const std::size_t grains = stripOfColumn[c];
      stripOfColumn[c] = std::min(stripCount - 1, before * stripCount / byHeight_.size());
      before += grains;
    }
    stripOf_.assign(ps.size(), kNoStrip);
    for (const Entry& e : byHeight_) stripOf_[e.i] = static_cast<std::uint8_t>(stripOfColumn[column_[e.i]]);
#pragma omp parallel for schedule(static, 1) num_threads(strips)
    for (int strip = 0; strip < strips; ++strip)
      for (const Entry& e : byHeight_)
        if (stripOf_[e.i] == strip && !ps.isGhost(e.i) && restsOnSupport(e.i, strip)) supported[e.i] = 1;
  }
  // On one strip, this is the whole pass. On several ranks a rank marks its own grains only, the ghosts take
  // their owners' marks, and the sweep is made again wherever a ghost's mark changed (a chain that crosses a
  // slab's edge): marks are only ever added where a support is marked, so this ends with the same set.
  const auto sweep = [&] {
    for (const Entry& e : byHeight_)
      if (!supported[e.i] && !ps.isGhost(e.i) && restsOnSupport(e.i, -1)) supported[e.i] = 1;
  };
  sweep();
  while (ranks && ranks->comm().any(ranks->shareFlags(supported))) sweep();
}

void SedimentColumns::shareSurfaces(Decomposition& ranks) {
  // A column is the rank's whose slab holds its middle; it holds every particle of it (else the ghosts'
  // reach, which is many columns wide, would be broken: stop rather than give a rank's columns wrongly).
  const int me = ranks.comm().rank();
  std::vector<double> state(columns_);
  for (std::size_t c = 0; c < columns_; ++c) {
    const double x0 = (static_cast<double>(firstColumn_) + static_cast<double>(c)) * cfg_.dr;
    if (ranks.ownerAt(x0 + 0.5 * cfg_.dr) == me) {
      if (!ranks.holdsAll(x0, x0 + cfg_.dr))
        throw std::runtime_error("sediment columns: rank " + std::to_string(me) + " does not hold every particle "
                                 "of its column at x = " + std::to_string(x0) + " m");
      state[c] = state_[c];
    } else {
      surface_[c] = -std::numeric_limits<double>::max();
      state[c] = 0.0;
    }
  }
  ranks.comm().maximum(surface_);
  ranks.comm().maximum(state);
  for (std::size_t c = 0; c < columns_; ++c) state_[c] = static_cast<std::uint8_t>(state[c]);
}

void SedimentColumns::scanColumn(const ParticleSet& ps, const PhaseTable& phases, std::size_t column) {
  Entry* first = byColumn_.data() + start_[column];
  Entry* last = byColumn_.data() + start_[column + 1];
  // Top down. Particles come in cell order, rows of cells upwards, so a column reversed is nearly sorted
  // already and an insertion sort takes one comparison a particle, where std::sort took O(n log n). The
  // order (z descending, then id) is total, so any sort gives the same sequence.
  std::reverse(first, last);
  for (Entry* e = first + (first != last); e < last; ++e) {
    const Entry v = *e;
    Entry* at = e;
    for (; at != first && (at[-1].z < v.z || (at[-1].z == v.z && at[-1].id > v.id)); --at) *at = at[-1];
    *at = v;
  }
  const double dr = cfg_.dr, gap = kColumnGapOverDr * dr;
  const double rhoWG = cfg_.water < 0 ? 0.0 : phases[static_cast<std::size_t>(cfg_.water)].rho0 * cfg_.g;
  bool wet = false;
  double eta = 0.0, grainTop = -1e300;  // m: top of the water above; top of the column's supported grains
  for (const Entry* e = first; e != last; ++e) {
    const std::uint32_t i = e->i;
    if (wet) wet = !ps.isBoundary(i) && e[-1].z - e->z <= gap;  // the water body above reaches down to here
    if (ps.isBoundary(i)) continue;
    if (ps.phase[i] == cfg_.water && !wet) eta = e->z + 0.5 * dr;
    wet = wet || ps.phase[i] == cfg_.water;
    if (!active(ps, i)) continue;
    if (wet && cfg_.phases[ps.phase[i]].hydrostatic) pw[i] = std::max(rhoWG * (eta - e->z), 0.0);
    if (supported[i]) grainTop = std::max(grainTop, e->z + 0.5 * dr);
  }
  // Bottom up: the chain of wall particles standing on the column's lowest one (the floor).
  double wallTop = -1e300;
  for (const Entry* e = last; e-- != first;) {
    if (!ps.isBoundary(e->i) || (e + 1 != last && e->z - e[1].z > gap)) break;
    wallTop = e->z + 0.5 * dr;
  }
  if (grainTop > -1e300 && grainTop >= wallTop) {
    surface_[column] = grainTop;
    state_[column] = kGrainTop;
  } else if (wallTop > -1e300) {
    surface_[column] = wallTop;
    state_[column] = kWallTop;
  }
}

long SedimentColumns::halfWindow(double depth) const {
  const long half = std::max(kMinSlopeHalfWindow, static_cast<long>(std::ceil(depth / cfg_.dr)));
  return cfg_.periodic.active() ? std::min(half, static_cast<long>(columns_) / 2) : half;
}

void SedimentColumns::findReach(Decomposition* ranks) {
  // Per column, the columns a window may take in on each side before the first that ends it (no ground, or
  // a wall higher than the column's surface), walked once per column up to the widest window one of its
  // grains asks for, instead of once per grain. On several ranks the widest is every rank's largest: the
  // rank holding the whole column has it.
  for (auto& r : reach_) r.assign(columns_, 0);
  widest_.assign(columns_, 0.0);
  const long nc = static_cast<long>(columns_);
#pragma omp parallel for schedule(dynamic, kColumnsPerChunk)
  for (long column = 0; column < nc; ++column) {
    long widest = 0;
    for (std::size_t e = start_[column]; e < start_[column + 1]; ++e)
      if (const std::uint32_t i = byColumn_[e].i; supported[i])
        widest = std::max(widest, halfWindow(std::max(surface_[column] - byColumn_[e].z, 0.0)));
    widest_[column] = static_cast<double>(widest);
  }
  if (ranks) ranks->comm().maximum(widest_);
#pragma omp parallel for schedule(dynamic, kColumnsPerChunk)
  for (long column = 0; column < nc; ++column) {
    const auto widest = static_cast<long>(widest_[column]);
    const double own = surface_[column];
    for (int side = 0; side < 2; ++side)
      for (long offset = 1; offset <= widest; ++offset) {
        const long c = wrapColumn(column + (side == 0 ? -offset : offset));
        if (c < 0 || c >= nc || state_[c] == kNoGround || (state_[c] == kWallTop && surface_[c] > own)) break;
        reach_[side][column] = offset;
      }
  }
}

double SedimentColumns::slope(std::size_t column, double depth) const {
  const long reachMax = halfWindow(depth);
  const long left = std::min(reachMax, reach_[0][column]), right = std::min(reachMax, reach_[1][column]);
  if (left + right == 0) return 0.0;
  // Least squares through the column heights of the window (x in columns from the grain's own). The sums of
  // x, x^2 and the count are integers, exact in any order; the heights are summed from the left as always.
  const double l = static_cast<double>(left), r = static_cast<double>(right);
  const double n = l + r + 1.0, sx = 0.5 * (r * (r + 1.0) - l * (l + 1.0));
  const double sxx = (r * (r + 1.0) * (2.0 * r + 1.0) + l * (l + 1.0) * (2.0 * l + 1.0)) / 6.0;
  double sz = 0.0, sxz = 0.0;
  for (long offset = -left; offset <= right; ++offset) {
    const double x = static_cast<double>(offset), z = surface_[wrapColumn(static_cast<long>(column) + offset)];
    sz += z, sxz += x * z;
  }
  return std::abs((n * sxz - sx * sz) / (n * sxx - sx * sx)) / cfg_.dr;
}

}  // namespace sedsph
