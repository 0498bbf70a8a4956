#include "parallel/decomposition.hpp"
// Ownership and ghosts: the slabs, the sort and migration, the choice and refresh of the ghosts. What the
// effects and the output exchange through the decomposition is in decomposition_exchange.cpp.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "parallel/particle_records.hpp"
#include "core/stopwatch.hpp"

namespace sedsph {

Decomposition::Decomposition(const Comm& comm, double edge, double halo, double margin, const Periodicity& period)
    : comm_(comm), edge_(edge), halo_(halo), margin_(margin), period_(period) {}

// The formulas of CellList::rebuild, over the global bounding box (in z, and in x unless it is periodic).
int Decomposition::Grid::cellX(double x) const {
  return std::min(static_cast<int>((period.wrap(x) - x0) * invX), nx - 1);
}
int Decomposition::Grid::cellZ(double z) const { return std::min(static_cast<int>((z - z0) * inv), nz - 1); }

Decomposition::Grid Decomposition::grid(const ParticleSet& ps, bool local) const {
  double lo = std::numeric_limits<double>::max();
  std::vector<double> low{lo, lo}, high{-lo, -lo};
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!std::isfinite(ps.x[i] + ps.z[i])) throw std::runtime_error("decomposition: non-finite particle position");
    low[0] = std::min(low[0], ps.x[i]), low[1] = std::min(low[1], ps.z[i]);
    high[0] = std::max(high[0], ps.x[i]), high[1] = std::max(high[1], ps.z[i]);
  }
  if (!local) comm_.minimum(low), comm_.maximum(high);
  Grid g;
  g.x0 = low[0];
  g.z0 = low[1];
  g.inv = 1.0 / edge_;
  g.nx = static_cast<int>((high[0] - low[0]) * g.inv) + 1;
  g.nz = static_cast<int>((high[1] - low[1]) * g.inv) + 1;
  g.invX = g.inv;
  g.period = period_;
  if (period_.active()) {
    g.x0 = period_.x0;
    g.nx = std::max(1, static_cast<int>(std::floor(period_.length / edge_)));
    g.invX = g.nx / period_.length;
  }
  return g;
}

std::vector<int> Decomposition::slabs(const std::vector<long>& perColumn) const {
  const long total = std::accumulate(perColumn.begin(), perColumn.end(), 0L);
  const int ranks = comm_.size(), nx = static_cast<int>(perColumn.size());
  std::vector<int> bounds(static_cast<std::size_t>(ranks) + 1, nx);
  bounds[0] = 0;
  long below = 0;
  int r = 1;
  for (int c = 0; c < nx && r < ranks; ++c) {
    while (r < ranks && below * ranks >= total * r) bounds[static_cast<std::size_t>(r++)] = c;
    below += perColumn[static_cast<std::size_t>(c)];
  }
  return bounds;
}

int Decomposition::ownerOf(const std::vector<int>& bounds, int column) const {
  const auto it = std::upper_bound(bounds.begin() + 1, bounds.end() - 1, column);
  return static_cast<int>(it - bounds.begin()) - 1;
}

void Decomposition::distribute(ParticleSet& ps) {
  ps.ghost.assign(ps.size(), 0);
  key_.resize(ps.size());
  std::iota(key_.begin(), key_.end(), std::uint64_t{0});
  const Grid g = grid(ps, true);  // every rank holds the whole state
  std::vector<long> perColumn(static_cast<std::size_t>(g.nx), 0);
  for (std::size_t i = 0; i < ps.size(); ++i) ++perColumn[static_cast<std::size_t>(g.cellX(ps.x[i]))];
  const std::vector<int> bounds = slabs(perColumn);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.ghost[i] = ownerOf(bounds, g.cellX(ps.x[i])) != comm_.rank();
  grid_ = g, bounds_ = bounds, total_ = ps.size();
  keepOwned(ps);
  selectGhosts(ps);
}

void Decomposition::keepOwned(ParticleSet& ps) {
  std::vector<std::uint32_t> keep;
  std::vector<std::uint64_t> keys;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!ps.ghost[i]) keep.push_back(static_cast<std::uint32_t>(i)), keys.push_back(key_[i]);
  if (keep.size() != ps.size()) ps.permute(keep);
  key_ = std::move(keys);
  owned_ = ps.size();
}

std::vector<std::uint32_t> Decomposition::orderByKey(ParticleSet& ps) {
  std::vector<std::uint32_t> order(ps.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key_[a] < key_[b]; });
  ps.permute(order);
  std::vector<std::uint64_t> keys(order.size());
  std::vector<std::uint32_t> newIndex(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) keys[k] = key_[order[k]], newIndex[order[k]] = static_cast<std::uint32_t>(k);
  key_ = std::move(keys);
  return newIndex;
}

void Decomposition::sort(ParticleSet& ps) {
  const Stopwatch watch(seconds_);
  keepOwned(ps);
  const Grid g = grid(ps, false);
  std::vector<long> perColumn(static_cast<std::size_t>(g.nx), 0);
  for (std::size_t i = 0; i < ps.size(); ++i) ++perColumn[static_cast<std::size_t>(g.cellX(ps.x[i]))];
  comm_.sum(perColumn);
  const std::vector<int> bounds = slabs(perColumn);
  grid_ = g, bounds_ = bounds;

  // Migration: a particle whose column lies in another rank's slab goes to that rank with its key.
  const int me = comm_.rank();
  std::vector<std::vector<double>> out(static_cast<std::size_t>(comm_.size()));
  std::vector<std::uint32_t> stay;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const int q = ownerOf(bounds, g.cellX(ps.x[i]));
    if (q == me)
      stay.push_back(static_cast<std::uint32_t>(i));
    else
      packRecord(ps, i, key_[i], out[static_cast<std::size_t>(q)]), ++migrated_;
  }
  out[static_cast<std::size_t>(me)].clear();
  const auto in = comm_.exchange(out);
  std::vector<std::uint64_t> keys;
  for (std::uint32_t i : stay) keys.push_back(key_[i]);
  if (stay.size() != ps.size()) ps.permute(stay);
  const std::size_t width = recordWidth(ps);
  for (int q = 0; q < comm_.size(); ++q) {
    if (q == me) continue;
    const auto& buf = in[static_cast<std::size_t>(q)];
    for (std::size_t at = 0; at < buf.size(); at += width) {
      const std::size_t i = ps.size();
      ps.resize(i + 1);
      keys.push_back(unpackRecord(ps, i, buf.data() + at));
    }
  }
  ps.ghost.resize(ps.size(), 0);  // as in selectGhosts: a rank that owned none has no flag list
  key_ = std::move(keys);
  owned_ = ps.size();

  // The single rank's order: row-major cells, within a cell the previous order (the old key).
  std::vector<int> cell(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) cell[i] = g.cellX(ps.x[i]) + g.nx * g.cellZ(ps.z[i]);
  std::vector<std::uint32_t> order(ps.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return cell[a] != cell[b] ? cell[a] < cell[b] : key_[a] < key_[b];
  });
  ps.permute(order);
  // New key: the index in the single storage. A rank's particles of one cell row follow those of the
  // ranks to its left in that row, which follow all rows below.
  const auto nz = static_cast<std::size_t>(g.nz), ranks = static_cast<std::size_t>(comm_.size());
  std::vector<long> rows(nz * ranks, 0);
  std::vector<std::size_t> rowOf(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    rowOf[k] = static_cast<std::size_t>(cell[order[k]] / g.nx);
    ++rows[static_cast<std::size_t>(me) * nz + rowOf[k]];
  }
  comm_.sum(rows);
  std::vector<long> base(nz, 0);
  long below = 0;
  for (std::size_t z = 0; z < nz; ++z) {
    long left = 0;
    for (std::size_t r = 0; r < ranks; ++r) {
      if (r == static_cast<std::size_t>(me)) base[z] = below + left;
      left += rows[r * nz + z];
    }
    below += left;
  }
  for (std::size_t k = 0; k < order.size(); ++k) key_[k] = static_cast<std::uint64_t>(base[rowOf[k]]++);
  selectGhosts(ps);
}

void Decomposition::selectGhosts(ParticleSet& ps) {
  keepOwned(ps);
  ++selections_;
  const int me = comm_.rank(), ranks = comm_.size();
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  // In a periodic x an owned particle that crossed the seam since the sort counts at its image nearest the
  // slab's middle, so that the extent stays that of the slab.
  const auto me0 = static_cast<std::size_t>(me);
  const double middle = grid_.x0 + 0.5 * (bounds_[me0] + bounds_[me0 + 1]) / grid_.invX;
  for (std::size_t i = 0; i < owned_; ++i) {
    const double x = period_.active() ? middle + period_.dx(ps.x[i] - middle) : ps.x[i];
    lo = std::min(lo, x), hi = std::max(hi, x);
  }
  // Every particle within halo of [lo, hi] comes here; none can move by more than half the margin before
  // they are chosen again (refresh).
  band_[0] = lo - halo_ + 0.5 * margin_, band_[1] = hi + halo_ - 0.5 * margin_;
  changed_ = false;
  const std::vector<double> los = comm_.allGather(lo), his = comm_.allGather(hi);
  send_.assign(static_cast<std::size_t>(ranks), {});
  recv_.assign(static_cast<std::size_t>(ranks), {});
  std::vector<std::vector<double>> out(static_cast<std::size_t>(ranks));
  for (int q = 0; q < ranks; ++q) {
    const auto k = static_cast<std::size_t>(q);
    if (q == me || los[k] > his[k]) continue;  // itself, or a rank without particles
    for (std::size_t i = 0; i < owned_; ++i)
      if (within(ps.x[i], los[k] - halo_, his[k] + halo_)) {
        send_[k].push_back(static_cast<std::uint32_t>(i));
        packRecord(ps, i, key_[i], out[k]);
      }
  }
  const auto in = comm_.exchange(out);
  const std::size_t width = recordWidth(ps);
  for (int q = 0; q < ranks; ++q) {
    if (q == me) continue;
    const auto& buf = in[static_cast<std::size_t>(q)];
    const std::size_t count = buf.size() / width, first = ps.size();
    ps.resize(first + count);
    ps.ghost.resize(ps.size(), 0);  // ParticleSet::resize leaves an empty flag list empty (a rank that held none)
    key_.resize(first + count);
    for (std::size_t g = 0; g < count; ++g) {
      key_[first + g] = unpackRecord(ps, first + g, buf.data() + g * width);
      ps.ghost[first + g] = 1;
      recv_[static_cast<std::size_t>(q)].push_back(static_cast<std::uint32_t>(first + g));
    }
  }
  const std::vector<std::uint32_t> newIndex = orderByKey(ps);
  for (auto* lists : {&send_, &recv_})
    for (auto& list : *lists)
      for (auto& i : list) i = newIndex[i];
  xSel_ = ps.x;
  zSel_ = ps.z;
}

double Decomposition::drift(const ParticleSet& ps) const {
  double drift2 = 0.0;
  const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static) reduction(max : drift2)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double dx = period_.dx(ps.x[i] - xSel_[i]), dz = ps.z[i] - zSel_[i];
    drift2 = std::max(drift2, std::isfinite(dx + dz) ? dx * dx + dz * dz : std::numeric_limits<double>::max());
  }
  return std::sqrt(comm_.maximum(drift2));
}

bool Decomposition::within(double x, double lo, double hi) const {
  if (x >= lo && x <= hi) return true;
  const double l = period_.length;
  return period_.active() && ((x + l >= lo && x + l <= hi) || (x - l >= lo && x - l <= hi));
}

bool Decomposition::renew(ParticleSet& ps) {
  const Stopwatch watch(seconds_);
  if (drift(ps) <= 0.25 * margin_) return false;
  selectGhosts(ps);
  return true;
}

void Decomposition::refresh(ParticleSet& ps) {
  const Stopwatch watch(seconds_);
  if (const double d = drift(ps); d > 0.5 * margin_)
    throw std::runtime_error("decomposition: a particle moved by " + std::to_string(d) + " m within a step, more than "
                             "the ghosts' margin allows (" + std::to_string(0.25 * margin_) + " m)");
  out_.resize(send_.size());
  for (std::size_t q = 0; q < send_.size(); ++q) {
    out_[q].clear();  // the capacity stays
    for (std::uint32_t i : send_[q]) packRefresh(ps, i, out_[q]);
    valuesSent_ += static_cast<long>(out_[q].size());
  }
  comm_.exchange(out_, in_);
  const auto& in = in_;
  const std::size_t width = refreshWidth(ps);
  for (std::size_t q = 0; q < recv_.size(); ++q) {
    if (static_cast<int>(q) == comm_.rank()) continue;
    if (in[q].size() != recv_[q].size() * width) throw std::logic_error("decomposition: ghost message of the wrong size");
    for (std::size_t g = 0; g < recv_[q].size(); ++g) unpackRefresh(ps, recv_[q][g], in[q].data() + g * width);
  }
}

}  // namespace sedsph
