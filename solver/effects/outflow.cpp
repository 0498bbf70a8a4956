// Outflow by particle removal (paper section 6: "motion of particles ... outward of the solution domain
// based on the recycling strategy"; paper 7.2: eroded sediment that leaves is removed). Fluid particles
// of any phase downstream of the outlet line x_out (or below z_below, having fallen off the end of the
// channel) are removed after each step; their ids go to ParticleSet::freeIds, from which the inflow
// takes the ids of the particles it adds, so ids stay compact. The mass that left, per phase, is in
// the run summary (values outflow_mass_out_<phase>_kg_per_m) and kept across restarts.
#include <istream>
#include <limits>
#include <ostream>

#include "effects/registry.hpp"

namespace sedsph {

namespace {

class Outflow final : public Effect {
 public:
  Outflow(double xOut, double zBelow, std::vector<std::string> phaseNames)
      : xOut_(xOut), zBelow_(zBelow), names_(std::move(phaseNames)), massOut_(names_.size(), 0.0) {}
  std::string_view name() const override { return "outflow"; }
  Stage stage() const override { return Stage::PostStep; }

  void apply(StepContext& ctx) override {
    ParticleSet& ps = ctx.ps;
    remove_.assign(ps.size(), 0);
    gone_.clear();
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!ps.isFluid(i) || ps.isGhost(i) || (ps.x[i] <= xOut_ && ps.z[i] >= zBelow_)) continue;
      remove_[i] = 1;
      gone_.push_back({ctx.ranks().key(i), ps.m[i], static_cast<double>(ps.phase[i])});
    }
    // Per phase, the same sum on every rank, in the order of one rank's storage.
    const bool anyHere = !gone_.empty();
    ctx.ranks().inKeyOrder(gone_);
    for (const auto& g : gone_) massOut_[static_cast<std::size_t>(g.b)] += g.a;
    ctx.ranks().removeIf(ps, remove_, anyHere);
  }

  void save(std::ostream& os) const override {
    os.write(reinterpret_cast<const char*>(massOut_.data()), static_cast<std::streamsize>(massOut_.size() * sizeof(double)));
  }
  void load(std::istream& is) override {
    is.read(reinterpret_cast<char*>(massOut_.data()), static_cast<std::streamsize>(massOut_.size() * sizeof(double)));
  }
  void report(EffectReport& r) const override {
    for (std::size_t p = 0; p < names_.size(); ++p)
      r.values.emplace_back("outflow_mass_out_" + names_[p] + "_kg_per_m", massOut_[p]);
  }

 private:
  double xOut_, zBelow_;
  std::vector<std::string> names_;
  std::vector<double> massOut_;  // kg per m of width, per phase
  std::vector<std::uint8_t> remove_;
  std::vector<Ranks::Keyed> gone_;  // this step's: key, mass, phase
};

}  // namespace

std::unique_ptr<Effect> makeOutflow(const EffectBuild& b) {
  std::vector<std::string> names;
  for (const auto& p : b.scene.phases) names.push_back(p.name);
  const double x = b.params.number("x");
  const double zBelow = b.params.number("z_below", -std::numeric_limits<double>::max());
  return std::make_unique<Outflow>(x, zBelow, names);
}

}  // namespace sedsph
