// Free-surface flag, paper eq 21: (rho*)_i < beta (rho0)_i, 0.9 < beta < 0.99, in the number-density form
// rho*_i = m_i sum_j W_ij (Hu & Adams volume; docs/sources.md#free-surface): with m_i = rho0_i dr^2 the test reads
// dr^2 sum_j W_ij < beta. Mass-weighted summation would flag a sediment particle half surrounded by water
// (rho*/rho0 ~ 0.69); counting neighbours by number does not. Wall and dummy particles count as full
// support, so a particle resting on a wall is not flagged. No effect reads the flag: it is an Output effect,
// computed for the states the frames record.
#include "effects/registry.hpp"

namespace sedsph {

namespace {

class FreeSurface final : public Effect {
 public:
  explicit FreeSurface(double beta) : beta_(beta) {}
  std::string_view name() const override { return "free_surface"; }
  Stage stage() const override { return Stage::Output; }
  void declareFields(FieldRegistry& f) override { f.add("free_surface", "-", FieldType::Flag, FieldUse::Evaluated); }

  void apply(StepContext& ctx) override {
    ParticleSet& ps = ctx.ps;
    const Neighbours& nb = ctx.nb;
    std::vector<double>& flag = *ps.extra.find("free_surface");
    const double area = ctx.run.dr * ctx.run.dr;
    const double selfW = ctx.kernel.w(0.0);
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (ps.isBoundary(static_cast<std::size_t>(i))) continue;
      double sum = selfW;
      for (std::uint32_t k = nb.begin[i]; k < nb.end[i]; ++k) sum += nb.w[k];
      flag[i] = area * sum < beta_ ? 1.0 : 0.0;
    }
  }

 private:
  double beta_;
};

}  // namespace

std::unique_ptr<Effect> makeFreeSurface(const EffectBuild& b) {
  const double beta = b.params.number("beta", constants::kFreeSurfaceBeta);
  if (!(beta > 0.9 && beta < 0.99)) b.params.fail("beta", "must lie in (0.9, 0.99) (paper eq 21)");
  return std::make_unique<FreeSurface>(beta);
}

}  // namespace sedsph
