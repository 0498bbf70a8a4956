// PointGrid construction: bounding box, cell size, counting sort.
#include "point_grid.hpp"

#include <algorithm>

namespace sedsph::extract {
namespace {

/// Upper bound of cells per indexed point before the cell side is enlarged (memory guard for sparse,
/// tall domains). Dimensionless.
constexpr double kMaxCellsPerPoint = 4.0;
/// Cells allowed whatever the point count. Count.
constexpr double kMinCellBudget = 1024.0;

}  // namespace

PointGrid::PointGrid(std::span<const double> x, std::span<const double> z, const std::vector<std::uint32_t>& members,
                     double cell)
    : x_(x), z_(z), cell_(cell) {
  if (members.empty()) return;
  double x1 = x[members[0]], z1 = z[members[0]];
  x0_ = x1;
  z0_ = z1;
  for (const auto p : members) {
    x0_ = std::min(x0_, x[p]);
    x1 = std::max(x1, x[p]);
    z0_ = std::min(z0_, z[p]);
    z1 = std::max(z1, z[p]);
  }
  const double budget = std::max(kMinCellBudget, kMaxCellsPerPoint * static_cast<double>(members.size()));
  while (((x1 - x0_) / cell_ + 1.0) * ((z1 - z0_) / cell_ + 1.0) > budget) cell_ *= 2.0;
  nx_ = static_cast<long>((x1 - x0_) / cell_) + 1;
  nz_ = static_cast<long>((z1 - z0_) / cell_) + 1;
  const auto cells = static_cast<std::size_t>(nx_ * nz_);
  std::vector<std::uint32_t> cellOf(members.size());
  start_.assign(cells + 1, 0);
  for (std::size_t s = 0; s < members.size(); ++s) {
    const auto c = static_cast<std::uint32_t>(cellIndex(z[members[s]], z0_, nz_) * nx_ + cellIndex(x[members[s]], x0_, nx_));
    cellOf[s] = c;
    ++start_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  order_.resize(members.size());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t s = 0; s < members.size(); ++s) order_[fill[cellOf[s]]++] = members[s];
}

}  // namespace sedsph::extract
