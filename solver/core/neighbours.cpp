#include "core/neighbours.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace sedsph {

namespace {
template <class T>
void copyInto(std::vector<T>& dst, std::size_t at, const std::vector<T>& src) {
  if (!src.empty()) std::memcpy(dst.data() + at, src.data(), src.size() * sizeof(T));
}
}  // namespace

void NeighbourSearch::build(const ParticleSet& ps, const Kernel& kernel, Neighbours& out) {
  const std::size_t n = ps.size();
  const double support = kernel.support();
  const double support2 = support * support;
  cells_.rebuild(ps.x, ps.z, support);
  rows_.resize(static_cast<std::size_t>(omp_get_max_threads()));
  out.begin.resize(n + 1);
  int usedThreads = 1;

  // Each thread builds the rows of a contiguous block of particles; blocks are then concatenated in
  // particle order, so the result does not depend on the thread count.
#pragma omp parallel
  {
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
#pragma omp single
    usedThreads = static_cast<int>(nt);
    const std::size_t lo = n * t / nt, hi = n * (t + 1) / nt;
    ThreadRows& rows = rows_[t];
    rows.count.assign(hi - lo, 0);
    rows.j.clear();
    rows.rx.clear();
    rows.rz.clear();
    rows.w.clear();
    rows.f.clear();
    const auto sorted = cells_.sorted();
    for (std::size_t i = lo; i < hi; ++i) {
      const bool boundaryI = ps.isBoundary(i);
      const int cx = cells_.cellX(i), cz = cells_.cellZ(i);
      const double xi = ps.x[i], zi = ps.z[i];
      std::uint32_t count = 0;
      // Row-major cells: the three cells (cx-1..cx+1) of a row are contiguous in sorted order.
      const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, cells_.nx() - 1);
      for (int zc = std::max(cz - 1, 0); zc <= std::min(cz + 1, cells_.nz() - 1); ++zc) {
        const int row = cells_.nx() * zc;
        const std::uint32_t kEnd = cells_.start(row + x1 + 1);
        for (std::uint32_t k = cells_.start(row + x0); k < kEnd; ++k) {
          const std::uint32_t j = sorted[k];
          if (j == i || (boundaryI && ps.isBoundary(j))) continue;
          const double rx = xi - ps.x[j], rz = zi - ps.z[j];
          const double r2 = rx * rx + rz * rz;
          if (r2 >= support2) continue;
          const double r = std::sqrt(r2);
          rows.j.push_back(j);
          rows.rx.push_back(rx);
          rows.rz.push_back(rz);
          rows.w.push_back(kernel.w(r));
          rows.f.push_back(kernel.f(r));
          ++count;
        }
      }
      rows.count[i - lo] = count;
    }
  }

  out.begin[0] = 0;
  for (std::size_t t = 0; t < static_cast<std::size_t>(usedThreads); ++t) {
    const std::size_t lo = n * t / static_cast<std::size_t>(usedThreads);
    for (std::size_t k = 0; k < rows_[t].count.size(); ++k)
      out.begin[lo + k + 1] = out.begin[lo + k] + rows_[t].count[k];
  }
  const std::size_t total = out.begin[n];
  out.j.resize(total);
  out.rx.resize(total);
  out.rz.resize(total);
  out.w.resize(total);
  out.f.resize(total);
#pragma omp parallel for schedule(static)
  for (int t = 0; t < usedThreads; ++t) {
    const auto ut = static_cast<std::size_t>(t);
    const std::size_t at = out.begin[n * ut / static_cast<std::size_t>(usedThreads)];
    copyInto(out.j, at, rows_[ut].j);
    copyInto(out.rx, at, rows_[ut].rx);
    copyInto(out.rz, at, rows_[ut].rz);
    copyInto(out.w, at, rows_[ut].w);
    copyInto(out.f, at, rows_[ut].f);
  }
}

}  // namespace sedsph
