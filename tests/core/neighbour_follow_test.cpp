// The neighbour list follows particles appended and removed in order (an inflow and an outflow,
// ParticleSet::trace) instead of building anew: 4,000 particles take a random walk over 120 evaluations
// without a sort, and before each a few particles are removed anywhere and a few appended at random
// places. The kept list must give, row by row, the pairs and values (W, F) of a fresh search at the
// current positions, bit for bit, without a single new build. A list that missed an appended particle in
// its neighbours' rows, kept a removed one or renumbered a row wrongly would fail the first; one that
// rebuilt would fail the second. A reordering (the sort) still builds the list anew.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "core/neighbour_list.hpp"
#include "list_rows.hpp"

namespace sedsph {
namespace {

TEST(NeighbourFollow, ListKeptOverAppendsAndRemovalsEqualsAFreshSearch) {
  constexpr double kDr = 0.01, kH = 1.2 * kDr, kStep = 0.001 * kH;  // m, displacement per evaluation
  constexpr double kDt = 1e-4;                                         // s, a step: two evaluations
  const Kernel kernel(KernelType::CubicSpline, kH);
  std::mt19937 gen(2027);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ParticleSet ps;
  for (int a = 0; a < 100; ++a)  // a 1 m x 0.4 m lattice, disordered by a tenth of dr, on a wall
    for (int b = 0; b < 40; ++b)
      ps.add((a + 0.5 + 0.1 * (unit(gen) - 0.5)) * kDr, (b + 0.5 + 0.1 * (unit(gen) - 0.5)) * kDr,
             b < 2 ? Kind::Wall : Kind::Fluid, 0, 1.0, 1.0);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.vx[i] = 2.0 * kStep / kDt;  // the skin's speed
  std::vector<std::uint32_t> order(ps.size());
  std::iota(order.begin(), order.end(), 0u);
  ps.permute(order);  // a lineage of its own, as after the run's sort

  NeighbourList list(kernel, {.dtMax = kDt, .sortInterval = 1000, .reuse = true, .periodic = {}});
  list.update(ps);
  ASSERT_EQ(list.builds(), 1);
  std::size_t compared = 0, removed = 0, appended = 0;
  for (int evaluation = 0; evaluation < 120; ++evaluation) {
    std::vector<std::uint8_t> remove(ps.size(), 0);
    for (int r = 0; r < 3; ++r) {  // anywhere, walls and the first and last particles included now and then
      const auto i = static_cast<std::size_t>(unit(gen) * static_cast<double>(ps.size()));
      removed += remove[std::min(i, ps.size() - 1)] == 0;
      remove[std::min(i, ps.size() - 1)] = 1;
    }
    if (evaluation % 7 == 0) remove.front() = remove.back() = 1;
    if (evaluation % 5 != 4) ps.removeIf(remove);  // some evaluations only append, some only remove
    for (int a = 0; a < (evaluation % 3 == 0 && evaluation % 5 != 4 ? 0 : 4); ++a, ++appended) {
      const std::size_t i = ps.add(unit(gen), 0.02 + 0.38 * unit(gen), Kind::Fluid, 0, 1.0, 1.0);
      ps.vx[i] = 2.0 * kStep / kDt;
    }
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.isBoundary(i)) continue;
      const double angle = 2.0 * 3.14159265358979 * unit(gen);
      ps.x[i] = std::clamp(ps.x[i] + kStep * std::cos(angle), 0.0, 1.0);
      ps.z[i] = std::clamp(ps.z[i] + kStep * std::sin(angle), 0.0, 0.4);
    }
    list.update(ps);
    Neighbours fresh;
    NeighbourSearch search;
    search.build(ps, kernel, fresh);
    ASSERT_EQ(list.pairs().begin.size(), ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const std::vector<test::ListEntry> kept = test::supportRow(list.pairs(), i), truth = test::supportRow(fresh, i);
      ASSERT_EQ(kept, truth) << "evaluation " << evaluation << " row " << i;
      compared += truth.size();
    }
  }
  EXPECT_GT(removed, 250u);
  EXPECT_GT(appended, 300u);
  EXPECT_GT(compared, 120u * 40000u);  // about 17 pairs a particle each time
  EXPECT_EQ(list.builds(), 1);         // followed every time, never built anew
  EXPECT_EQ(list.follows(), 120);

  // A reordering is not followed.
  order.resize(ps.size());
  std::iota(order.rbegin(), order.rend(), 0u);
  ps.permute(order);
  list.update(ps);
  EXPECT_EQ(list.builds(), 2);
}

}  // namespace
}  // namespace sedsph
