// How much the fluid particles pair up (a diagnostic: it never runs within a step). The tensile
// instability of the cubic spline at small h/dr (Swegle et al. 1995; Monaghan 2000) draws particles
// together in pairs and short chains; on the initial lattice every particle's nearest neighbour is dr away.
// For every fluid particle (kind fluid, any phase) the distance s to its nearest fluid neighbour is found
// (its own cell list, edge kRangeOverDr dr), and each frame records in summary.json "frame_values":
//   paired_share      the share of fluid particles whose nearest neighbour is closer than
//                     kPairedOverDr dr = 0.5 dr: half the lattice spacing, a distance no particle
//                     reaches in a flow that keeps its particles spread (measured: 0 in still water, the
//                     dam break's share is in docs/method.md);
//   nn_mean_over_dr   the mean of s / dr;
//   nn_hist_K         the share of fluid particles with s / dr in [K/10, (K+1)/10), K = 0..14, the last
//                     bin also taking every s >= 1.4 dr (and particles with no neighbour within 1.5 dr):
//                     the nearest-neighbour histogram of the report.
// On several ranks every rank collects the fluid particles of all ranks in the order of one rank's storage
// (a frame's positions, once per frame): the same search and the same sums as on one rank.
// Parameters: none.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/cell_list.hpp"
#include "effects/registry.hpp"
#include "parallel/ranks.hpp"

namespace sedsph {

namespace {

/// A particle is paired when its nearest neighbour is closer than this, in units of dr. Dimensionless.
constexpr double kPairedOverDr = 0.5;
/// Histogram bins of s / dr, each kBinOverDr wide: [0, 0.1), ..., [1.4, inf). Count, dimensionless.
constexpr int kBins = 15;
constexpr double kBinOverDr = 0.1;
/// The search reaches this far, in units of dr: beyond it a particle counts in the last bin with s = range.
constexpr double kRangeOverDr = 1.5;
/// Added to s / (bin width) before it is cut to a bin, so that a lattice distance dr computed with
/// round-off (0.99999... dr) falls in the bin that starts at dr. Dimensionless.
constexpr double kBinRoundOff = 1e-6;

class ParticlePairing final : public Effect {
 public:
  ParticlePairing(double dr, Periodicity periodic) : dr_(dr), periodic_(periodic) {}
  std::string_view name() const override { return "particle_pairing"; }
  Stage stage() const override { return Stage::Diagnostic; }
  void apply(StepContext&) override {}

  void frameValues(const ParticleSet& ps, const Ranks& ranks,
                   std::vector<std::pair<std::string, double>>& out) const override {
    fluid_.clear();
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.isFluid(i) && !ps.isGhost(i)) fluid_.push_back({ranks.key(i), ps.x[i], ps.z[i]});
    ranks.inKeyOrder(fluid_);
    x_.resize(fluid_.size());
    z_.resize(fluid_.size());
    for (std::size_t k = 0; k < fluid_.size(); ++k) x_[k] = fluid_[k].a, z_[k] = fluid_[k].b;
    const std::size_t n = x_.size();
    const double range = kRangeOverDr * dr_;
    nearest_.assign(n, range);
    if (n > 0) cells_.rebuild(x_, z_, range, periodic_);
    const auto sn = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < sn; ++i) {
      const int cx = cells_.cellX(static_cast<std::size_t>(i)), cz = cells_.cellZ(static_cast<std::size_t>(i));
      double best2 = range * range;
      for (int b = std::max(cz - 1, 0); b <= std::min(cz + 1, cells_.nz() - 1); ++b)
        for (int a = cx - 1; a <= cx + 1; ++a) {
          int ax = a;
          if (cells_.periodicX()) ax = (a + cells_.nx()) % cells_.nx();
          else if (a < 0 || a >= cells_.nx()) continue;
          const int c = ax + cells_.nx() * b;
          for (std::uint32_t k = cells_.start(c); k < cells_.start(c + 1); ++k) {
            const std::uint32_t j = cells_.sorted()[k];
            if (j == static_cast<std::uint32_t>(i)) continue;
            const double dx = periodic_.dx(x_[i] - x_[j]), dz = z_[i] - z_[j];
            best2 = std::min(best2, dx * dx + dz * dz);
          }
        }
      nearest_[i] = std::sqrt(best2);
    }
    std::vector<long> hist(kBins, 0);
    long paired = 0;
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {  // in index order: the same sums whatever the thread count
      const double s = nearest_[i] / dr_;
      paired += s < kPairedOverDr ? 1 : 0;
      sum += s;
      ++hist[static_cast<std::size_t>(std::clamp(static_cast<int>(s / kBinOverDr + kBinRoundOff), 0, kBins - 1))];
    }
    const double share = n > 0 ? 1.0 / static_cast<double>(n) : 0.0;
    out.emplace_back("paired_share", static_cast<double>(paired) * share);
    out.emplace_back("nn_mean_over_dr", sum * share);
    for (int k = 0; k < kBins; ++k) {
      char key[16];
      std::snprintf(key, sizeof key, "nn_hist_%02d", k);
      out.emplace_back(key, static_cast<double>(hist[static_cast<std::size_t>(k)]) * share);
    }
  }

 private:
  double dr_;  // m
  Periodicity periodic_;
  // Scratch of one frame (frameValues is const: the effect holds no state of the run).
  mutable std::vector<Ranks::Keyed> fluid_;
  mutable std::vector<double> x_, z_, nearest_;
  mutable CellList cells_;
};

}  // namespace

std::unique_ptr<Effect> makeParticlePairing(const EffectBuild& b) {
  return std::make_unique<ParticlePairing>(b.run.dr, b.run.periodic);
}

}  // namespace sedsph
