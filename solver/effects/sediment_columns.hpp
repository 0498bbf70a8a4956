#pragma once
// The grain skeleton of the sediment (docs/method.md, "The grain skeleton"). For every grain (a
// particle of an active phase):
//   supported  it rests on the bed: a grain or wall in contact below it (closer than kContactOverDr dr,
//              inside a cone about the downward vertical) that rests on the bed in turn, down to a wall.
//              Water or air under a grain breaks the chain: a lone grain in water is not on the bed.
//   pw         the hydrostatic pore pressure rho_w |g| (eta - z) under the water body above (eta: its top
//              particle + dr/2) in the grain's column (pore_pressure = "hydrostatic"), else 0, Pa;
//   sigmaV     sigma'_v, the effective vertical overburden of a supported grain, (rho0 - rho_w) |g| d
//              where wet, rho0 |g| d where dry, d its depth below the skeleton surface of its column; 0
//              for a grain off the bed, Pa;
//   tanSlope   |tan theta| of the skeleton surface: the least-squares slope of the column surfaces within a
//              window of half-width max(4 dr, d) around the grain's column; a column topped by a wall higher
//              than the grain's surface ends the window (a wall holds the sand, it is not a slope).
// Columns have width dr (cells floor(x / dr), as the hydrostatic start; with a periodic x, of the period).
#include <cstdint>
#include <vector>

#include "core/neighbours.hpp"
#include "core/particle_set.hpp"
#include "core/periodic.hpp"
#include "core/phase.hpp"
#include "parallel/ranks.hpp"

namespace sedsph {

struct SkeletonPhase {
  bool active = false;       // a granular phase of the skeleton
  bool hydrostatic = false;  // pore pressure under water
};

class SedimentColumns {
 public:
  struct Config {
    std::vector<SkeletonPhase> phases;  // by phase index
    int water = -1;                     // phase index of the pore water, -1 if none
    double dr = 0.0;                    // m
    double g = 0.0;                     // |g|, m/s^2
    Periodicity periodic;
    int strips = 0;  // strips of columns the support chain is first swept in (0: one per thread); any
                     // number gives the same result (tests set it)
  };
  explicit SedimentColumns(Config config) : cfg_(std::move(config)) {}

  /// On several ranks (docs/parallel.md) each rank decides its own grains' support, sharing the ghosts' until
  /// no rank changes one, computes the surfaces of the columns its slab holds and takes the others' from
  /// their ranks: every grain within the ghosts' reach gets the values of one rank.
  void update(const ParticleSet& ps, const Neighbours& nb, const PhaseTable& phases, const Ranks& ranks = Ranks());

  // Per particle, for the grains after update() (0 elsewhere).
  std::vector<double> pw, sigmaV, tanSlope;  // Pa, Pa, -
  std::vector<std::uint8_t> supported;

  /// States of a column's skeleton surface.
  static constexpr std::uint8_t kNoGround = 0, kGrainTop = 1, kWallTop = 2;
  /// As of the last update(), for tests: each particle's column (columnCount() for none), and per column
  /// the surface (m) and its state.
  const std::vector<std::size_t>& particleColumns() const { return column_; }
  std::size_t columnCount() const { return columns_; }
  const std::vector<double>& surfaces() const { return surface_; }
  const std::vector<std::uint8_t>& states() const { return state_; }

 private:
  struct Entry {
    double z;
    std::uint32_t id, i;
  };
  bool active(const ParticleSet& ps, std::size_t i) const {
    return ps.isFluid(i) && cfg_.phases[ps.phase[i]].active;
  }
  void sortColumns(const ParticleSet& ps, Decomposition* ranks);
  void findSupport(const ParticleSet& ps, const Neighbours& nb, Decomposition* ranks);
  /// On several ranks: every rank's surfaces of the columns its slab holds.
  void shareSurfaces(Decomposition& ranks);
  void scanColumn(const ParticleSet& ps, const PhaseTable& phases, std::size_t column);
  /// Half-width of the slope window of a grain this deep, in columns (before the walls and gaps end it).
  long halfWindow(double depth) const;
  void findReach(Decomposition* ranks);
  double slope(std::size_t column, double depth) const;
  /// The column of a position, or columns_ for one outside every column (or not finite).
  std::size_t columnOf(double x, double z) const;
  long wrapColumn(long c) const;

  Config cfg_;
  long firstColumn_ = 0;  // global index of column 0 (x not periodic)
  std::size_t columns_ = 0;
  std::vector<std::size_t> column_, start_;
  std::vector<Entry> byColumn_, byHeight_;
  std::vector<std::size_t> layerStart_;  // findSupport's sort by layers of height: the first grain of each
  std::vector<std::size_t> sortCounts_;  // the bucket sorts' scratch
  static constexpr std::uint8_t kNoStrip = 0xFF;
  std::vector<std::uint8_t> stripOf_;  // findSupport: per particle, the strip of a grain, else kNoStrip
  std::vector<std::size_t> stripOfColumn_;  // findSupport: per column, its strip
  std::vector<double> surface_;       // per column: top of its skeleton (supported grains, else walls), m
  std::vector<std::uint8_t> state_;   // per column: kNoGround, kGrainTop or kWallTop
  std::vector<long> reach_[2];        // per column: columns a slope window may take in to the left, right
  std::vector<double> widest_;        // per column: the widest window one of its grains asks for, columns
};

}  // namespace sedsph
