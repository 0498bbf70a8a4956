#pragma once
// A uniform bucket grid over a subset of the particles, for the one query the curve filters need:
// "is there a particle of this class within r of q?" (counting sort into cells, deterministic).
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace sedsph::extract {

class PointGrid {
 public:
  /// Indexes the points `members` of (x, z) in cells of side >= `cell` (m); the side grows when the
  /// bounding box would need more than a few cells per point.
  PointGrid(std::span<const double> x, std::span<const double> z, const std::vector<std::uint32_t>& members,
            double cell);

  /// True when some indexed point i with |p_i - q| <= r satisfies pred(i).
  template <class Pred>
  bool anyWithin(double qx, double qz, double r, Pred pred) const {
    if (order_.empty()) return false;
    const long i0 = cellIndex(qx - r, x0_, nx_), i1 = cellIndex(qx + r, x0_, nx_);
    const long k0 = cellIndex(qz - r, z0_, nz_), k1 = cellIndex(qz + r, z0_, nz_);
    for (long k = k0; k <= k1; ++k)
      for (long i = i0; i <= i1; ++i) {
        const std::size_t c = static_cast<std::size_t>(k * nx_ + i);
        for (std::uint32_t s = start_[c]; s < start_[c + 1]; ++s) {
          const std::uint32_t p = order_[s];
          const double dx = x_[p] - qx, dz = z_[p] - qz;
          if (dx * dx + dz * dz <= r * r && pred(p)) return true;
        }
      }
    return false;
  }

 private:
  long cellIndex(double v, double origin, long count) const {
    const long c = static_cast<long>(std::floor((v - origin) / cell_));
    return c < 0 ? 0 : (c >= count ? count - 1 : c);
  }
  std::span<const double> x_, z_;
  double cell_ = 1.0, x0_ = 0.0, z0_ = 0.0;
  long nx_ = 1, nz_ = 1;
  std::vector<std::uint32_t> start_, order_;
};

}  // namespace sedsph::extract
