// The neighbour search equals brute force on random points, whatever the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <random>
#include <set>

#include "core/neighbours.hpp"

namespace sedsph {
namespace {

ParticleSet randomParticles(std::size_t n, double width, double height, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> ux(0.0, width), uz(0.0, height);
  ParticleSet ps;
  for (std::size_t i = 0; i < n; ++i) ps.add(ux(gen), uz(gen), i % 7 == 0 ? Kind::Wall : Kind::Fluid, 0, 1.0, 1.0);
  return ps;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> listed(const Neighbours& nb, std::size_t n) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = nb.begin[i]; k < nb.end[i]; ++k) out.insert({static_cast<std::uint32_t>(i), nb.j[k]});
  return out;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> bruteForce(const ParticleSet& ps, double radius) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> brute;
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = 0; j < ps.size(); ++j) {
      if (i == j || (ps.isBoundary(i) && ps.isBoundary(j))) continue;
      const double dx = ps.x[i] - ps.x[j], dz = ps.z[i] - ps.z[j];
      if (dx * dx + dz * dz < radius * radius) brute.insert({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
    }
  return brute;
}

/// A fresh search of the particles, expected to list the pairs of brute force; with their count.
std::pair<Neighbours, std::size_t> searchAgainstBruteForce(const ParticleSet& ps, const Kernel& kernel) {
  std::pair<Neighbours, std::size_t> out;
  NeighbourSearch search;
  search.build(ps, kernel, out.first);
  const auto brute = bruteForce(ps, kernel.support());
  EXPECT_EQ(listed(out.first, ps.size()), brute);
  EXPECT_EQ(out.first.pairs, brute.size());
  out.second = brute.size();
  return out;
}

TEST(CellList, PairsEqualBruteForce) {
  const Kernel kernel(KernelType::CubicSpline, 0.012);
  const ParticleSet ps = randomParticles(3000, 1.0, 0.4, 42);
  const auto [nb, pairs] = searchAgainstBruteForce(ps, kernel);
  ASSERT_GT(pairs, 3000u);  // the sample is dense enough to test something

  // Kernel values stored with each pair.
  for (std::size_t i = 0; i < ps.size(); i += 97)
    for (std::uint32_t k = nb.begin[i]; k < nb.end[i]; ++k) {
      const auto j = nb.j[k];
      const double r = std::hypot(ps.x[i] - ps.x[j], ps.z[i] - ps.z[j]);
      const double w = kernel.w(r);  // sqrt(r^2) vs hypot: ulp-level
      EXPECT_NEAR(nb.w[k], w, 1e-12 * w);
      EXPECT_NEAR(nb.f[k], kernel.f(r), 1e-12 * std::abs(kernel.f(r)));
    }
}

TEST(CellList, PairsEqualBruteForceWhereRowsOutgrowTheFirstGuess) {
  // A clump about 40 times denser than a lattice of the kernel's dr: every block overflows the first
  // capacity guess (32 pairs a row) and is filled again with the room it needed, and the rows of several
  // hundred candidates outgrow any first scratch.
  const Kernel kernel(KernelType::CubicSpline, 0.012);
  const ParticleSet ps = randomParticles(2000, 0.06, 0.05, 3);
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    const auto [nb, pairs] = searchAgainstBruteForce(ps, kernel);
    ASSERT_GT(pairs, 200u * ps.size());  // rows far beyond the first guess
    for (std::size_t i = 0; i < ps.size(); ++i) ASSERT_TRUE(std::is_sorted(nb.j.begin() + nb.begin[i], nb.j.begin() + nb.end[i]));
  }
  omp_set_num_threads(omp_get_num_procs());
}

TEST(CellList, RowsDoNotDependOnTheThreadCount) {
  const Kernel kernel(KernelType::WendlandC2, 0.0141);
  const ParticleSet ps = randomParticles(5000, 0.8, 0.8, 7);
  auto rows = [&](int threads) {
    omp_set_num_threads(threads);
    Neighbours nb;
    NeighbourSearch search;
    search.build(ps, kernel, nb);
    std::vector<std::vector<std::uint32_t>> out(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) out[i].assign(nb.j.begin() + nb.begin[i], nb.j.begin() + nb.end[i]);
    return out;
  };
  const auto one = rows(1);
  EXPECT_EQ(one, rows(2));
  EXPECT_EQ(one, rows(3));
  omp_set_num_threads(omp_get_num_procs());
}

}  // namespace
}  // namespace sedsph
