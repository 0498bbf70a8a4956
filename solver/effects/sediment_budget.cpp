// Where the sediment is, per frame (a diagnostic: it never runs within a step). For the particles of the
// phases listed (`phases = ["sediment"]`), each frame records in summary.json "frame_values":
//   sediment_area_m2  the area they fill, sum m / rho0, m^2 per unit width (it falls as sand leaves the
//                     domain through an outflow);
//   deposit_area_m2   the same for those at x >= `deposit_from_x` (m), e.g. the downstream toe of an
//                     embankment: the deposit past it.
#include <limits>

#include "effects/registry.hpp"

namespace sedsph {

namespace {

class SedimentBudget final : public Effect {
 public:
  SedimentBudget(std::vector<std::uint8_t> active, std::vector<double> rho0, double depositFromX)
      : active_(std::move(active)), rho0_(std::move(rho0)), depositFromX_(depositFromX) {}
  std::string_view name() const override { return "sediment_budget"; }
  Stage stage() const override { return Stage::Diagnostic; }
  void apply(StepContext&) override {}

  void frameValues(const ParticleSet& ps, const Ranks& ranks, std::vector<std::pair<std::string, double>>& out) const override {
    std::vector<Ranks::Keyed> areas;  // key, area, the area if in the deposit (else none)
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!ps.isFluid(i) || ps.isGhost(i) || !active_[ps.phase[i]]) continue;
      areas.push_back({ranks.key(i), ps.m[i] / rho0_[ps.phase[i]], ps.x[i] >= depositFromX_ ? 1.0 : 0.0});
    }
    double total = 0.0, deposit = 0.0;  // m^2, summed in the order of one rank's storage
    ranks.inKeyOrder(areas);
    for (const auto& e : areas) {
      total += e.a;
      if (e.b > 0.0) deposit += e.a;
    }
    out.emplace_back("sediment_area_m2", total);
    out.emplace_back("deposit_area_m2", deposit);
  }

 private:
  std::vector<std::uint8_t> active_;  // by phase index
  std::vector<double> rho0_;          // kg/m^3, by phase index
  double depositFromX_;               // m
};

}  // namespace

std::unique_ptr<Effect> makeSedimentBudget(const EffectBuild& b) {
  std::vector<std::uint8_t> active = listedPhases(b);
  std::vector<double> rho0;
  for (const auto& p : b.phases) rho0.push_back(p.rho0);
  const double from = b.params.number("deposit_from_x", std::numeric_limits<double>::max());
  return std::make_unique<SedimentBudget>(std::move(active), std::move(rho0), from);
}

}  // namespace sedsph
