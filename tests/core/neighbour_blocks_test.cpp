// The neighbour list judges each block of rows on its own (core/neighbour_list.hpp): a block is relisted
// when the displacements near its rows could have closed a pair in by the skin. Here 4,000 particles take
// a random walk over 150 evaluations without a sort, those beyond x = 0.78 m (an "outlet", the last fifth
// of the rows) 30 times as far per evaluation as the others and upstream, into the next blocks, by about h
// in all: before every evaluation the kept list must give, row by row, the pairs and the values (W, F,
// the viscous factor) of a fresh search at the current positions, bit for bit, while relisting only the
// blocks near the fast particles. A bound that ignored a neighbour block's fast particles, or a refresh
// that skipped a moved pair, would fail the first; relisting every block would fail the second.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/neighbour_list.hpp"
#include "list_rows.hpp"

namespace sedsph {
namespace {

TEST(NeighbourBlocks, KeptListEqualsAFreshSearchAndRelistsOnlyWhereParticlesRun) {
  constexpr double kDr = 0.01, kH = 1.2 * kDr;
  constexpr double kSlow = 0.0002 * kH, kFast = 30.0 * kSlow;  // displacement per evaluation, m
  const Kernel kernel(KernelType::CubicSpline, kH);
  std::mt19937 gen(2026);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ParticleSet ps;
  for (int a = 0; a < 100; ++a)  // a 1 m x 0.4 m lattice, disordered by a tenth of dr
    for (int b = 0; b < 40; ++b)
      ps.add((a + 0.5 + 0.1 * (unit(gen) - 0.5)) * kDr, (b + 0.5 + 0.1 * (unit(gen) - 0.5)) * kDr,
             b < 2 ? Kind::Wall : Kind::Fluid, 0, 1.0, 1.0);
  std::vector<double> step(ps.size());
  constexpr double kDt = 1e-4;  // s, a step: two evaluations
  for (std::size_t i = 0; i < ps.size(); ++i) {
    step[i] = ps.isBoundary(i) ? 0.0 : (ps.x[i] > 0.78 ? kFast : kSlow);
    ps.vx[i] = 2.0 * step[i] / kDt;  // the speeds the list sizes its skin by (0.1 h here)
  }

  NeighbourList list(kernel, {.dtMax = kDt, .sortInterval = 1000, .reuse = true, .periodic = {}});
  list.update(ps);
  ASSERT_EQ(list.builds(), 1);
  std::size_t compared = 0;
  for (int evaluation = 0; evaluation < 150; ++evaluation) {
    for (std::size_t i = 0; i < ps.size(); ++i) {  // a random walk in the box; the fast ones run upstream
      const double angle = step[i] == kFast ? 3.14159265358979 * (0.75 + 0.5 * unit(gen)) : 2.0 * 3.14159265358979 * unit(gen);
      ps.x[i] = std::clamp(ps.x[i] + step[i] * std::cos(angle), 0.0, 1.0);
      ps.z[i] = std::clamp(ps.z[i] + step[i] * std::sin(angle), 0.0, 0.4);
    }
    list.update(ps);
    Neighbours fresh;
    NeighbourSearch search;
    search.build(ps, kernel, fresh);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const std::vector<test::ListEntry> kept = test::supportRow(list.pairs(), i), truth = test::supportRow(fresh, i);
      ASSERT_EQ(kept, truth) << "evaluation " << evaluation << " row " << i;
      compared += truth.size();
    }
  }
  EXPECT_GT(compared, 150u * 40000u);  // about 17 pairs a particle were compared each time
  EXPECT_EQ(list.builds(), 1);         // no block outgrew its region
  // The fast particles close pairs in by the skin (0.1 h) in about 8 evaluations, the slow ones in 250.
  EXPECT_GE(list.relists(), 10);
  // Each time, the outlet's blocks (a fifth of the rows) and their neighbours, not every block.
  const long blocks = static_cast<long>((ps.size() + NeighbourSearch::kRowsPerBlock - 1) / NeighbourSearch::kRowsPerBlock);
  EXPECT_LT(2 * list.relistedBlocks(), blocks * list.relists()) << list.relistedBlocks() << " of " << blocks << " blocks";
}

}  // namespace
}  // namespace sedsph
