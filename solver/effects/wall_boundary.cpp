// Wall and dummy particles (paper section 6: one wall line and two dummy lines) with the generalised wall
// condition of Adami, Hu & Adams (2012), J. Comput. Phys. 231:7057 (docs/sources.md#walls):
//   pressure (their eq 27): p_w = [sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf] / sum_f W_wf
//   no-slip (eqs 22-23):    u_ghost = 2 u_w - sum_f u_f W_wf / sum_f W_wf, used by the viscous term only.
// The sum runs over every fluid phase with each neighbour's own density, so sediment resting on a wall
// loads it with its own weight. The wall acceleration a_w is taken as zero: walls here are fixed or move
// at constant velocity. Negative pressure (TrixiParticles #333, #1143), `negative_pressure`:
//   "clip_fluid" (default): the fluid average sum_f p_f W / sum W is clipped at 0, the hydrostatic term is
//     not. Fluid in tension then cannot pull on a wall (no sticking), while a wall particle above a still
//     free surface keeps the hydrostatic continuation p_f - rho g dz < 0 that balances the corner
//     particle as the fluid interior does (clipping it too made a still tank's surface corners shed
//     vortices, measured: 3x the velocity noise after 2 s);
//   "clip": p_w >= 0;  "allow": no clipping.
#include <algorithm>

#include "effects/registry.hpp"

namespace sedsph {

namespace {

class WallBoundary final : public Effect {
 public:
  enum class Negative { ClipFluid, Clip, Allow };
  explicit WallBoundary(Negative negative) : negative_(negative) {}
  std::string_view name() const override { return "wall_boundary"; }
  Stage stage() const override { return Stage::Boundary; }
  bool treatsWalls() const override { return true; }

  void declareFields(FieldRegistry& f) override {
    // Written for every wall particle, ghosts included, in the Boundary stage; read only after it.
    f.add(fields::kWallVx, "m/s", FieldType::Real, FieldUse::Evaluated);
    f.add(fields::kWallVz, "m/s", FieldType::Real, FieldUse::Evaluated);
  }

  void apply(StepContext& ctx) override {
    ParticleSet& ps = ctx.ps;
    const Neighbours& nb = ctx.nb;
    std::vector<double>& gvx = *ps.extra.find(fields::kWallVx);
    std::vector<double>& gvz = *ps.extra.find(fields::kWallVz);
    const double gx = ctx.run.gx, gz = ctx.run.gz;
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (!ps.isBoundary(static_cast<std::size_t>(i))) continue;
      double sw = 0.0, sp = 0.0, srx = 0.0, srz = 0.0, svx = 0.0, svz = 0.0;
      const double xi = ps.x[i], zi = ps.z[i];
      for (std::uint32_t k = nb.begin[i]; k < nb.end[i]; ++k) {
        const std::uint32_t j = nb.j[k];  // a fluid neighbour: boundary pairs are not listed
        const double w = nb.w[k];
        sw += w;
        sp += ps.p[j] * w;
        srx += ps.rho[j] * nb.rx(xi, ps.x[j]) * w;  // rho_f r_wf W_wf
        srz += ps.rho[j] * (zi - ps.z[j]) * w;
        svx += ps.vx[j] * w;
        svz += ps.vz[j] * w;
      }
      if (sw <= 0.0) {
        ps.p[i] = 0.0;
        gvx[i] = ps.vx[i];
        gvz[i] = ps.vz[i];
        continue;
      }
      const double fluid = sp / sw, hydrostatic = (gx * srx + gz * srz) / sw;
      switch (negative_) {
        case Negative::ClipFluid: ps.p[i] = std::max(fluid, 0.0) + hydrostatic; break;
        case Negative::Clip: ps.p[i] = std::max(fluid + hydrostatic, 0.0); break;
        case Negative::Allow: ps.p[i] = fluid + hydrostatic; break;
      }
      gvx[i] = 2.0 * ps.vx[i] - svx / sw;
      gvz[i] = 2.0 * ps.vz[i] - svz / sw;
    }
  }

 private:
  Negative negative_;
};

}  // namespace

std::unique_ptr<Effect> makeWallBoundary(const EffectBuild& b) {
  const std::string mode = b.params.choice("negative_pressure", {"clip_fluid", "clip", "allow"}, "clip_fluid");
  using N = WallBoundary::Negative;
  return std::make_unique<WallBoundary>(mode == "clip_fluid" ? N::ClipFluid : mode == "clip" ? N::Clip : N::Allow);
}

}  // namespace sedsph
