// Inflow of a discharge Q0 through an inlet by particle recycling (paper section 6, after Shakibaeinia &
// Jin; docs/sources.md#inflow). Per unit width q = Q0 / b. Upstream of the inlet line x_in lies a buffer of `layers`
// columns of n_z = depth/dr particles (kind "buffer"), moving at U_in = q / (n_z dr), so that exactly
// q = n_z dr U_in enters whatever the lattice rounding of the depth. Buffer particles keep their velocity
// while their density follows the continuity equation, so the buffer pushes like a piston against the
// reservoir it fills. A buffer particle that crosses x_in becomes fluid; each time the buffer has advanced
// dr a new column enters at its upstream end, at the hydrostatic density of the inlet depth
// (rho0 (1 + rho0 g (depth - z) / B)^(1/gamma), DualSPHysics "imposerhop" mode 1), with the ids of
// particles the outflow removed (ParticleSet::freeIds). With `layers` >= ceil(2h/dr) + 1 a fluid
// particle at the inlet always sees a full kernel support (4 at h = 1.2 dr; DualSPHysics uses 6-8).
// State kept across restarts: the position of the upstream column and the mass that entered.
#include <cmath>
#include <istream>
#include <ostream>

#include "core/constants.hpp"
#include "effects/registry.hpp"

namespace sedsph {

namespace {

/// L/s to m^3/s.
constexpr double kLitresPerCubicMetre = 1000.0;

class Inflow final : public Effect {
 public:
  struct Config {
    std::uint8_t phase;
    double q;        // m^2/s, per unit width
    double xIn;      // m, inlet line
    double zBottom;  // m, channel bed at the inlet
    double depth;    // m, inlet depth
    int layers;      // buffer columns
    double start;    // s
  };
  explicit Inflow(Config c) : c_(c) {}
  std::string_view name() const override { return "inflow"; }
  Stage stage() const override { return Stage::PostStep; }

  void start(StepContext& ctx) override {
    nz_ = static_cast<int>(std::floor(c_.depth / ctx.run.dr + 1e-9));
    velocity_ = c_.q / (nz_ * ctx.run.dr);
    upstream_ = c_.xIn - (c_.layers - 0.5) * ctx.run.dr;
    for (int l = 0; l < c_.layers; ++l) addColumn(ctx, c_.xIn - (l + 0.5) * ctx.run.dr, false);
  }

  void apply(StepContext& ctx) override {
    ParticleSet& ps = ctx.ps;
    const bool flowing = ctx.t >= c_.start;
    entered_.clear();
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.kind[i] != Kind::Buffer || ps.phase[i] != c_.phase) continue;
      ps.vx[i] = flowing ? velocity_ : 0.0;
      if (ps.x[i] >= c_.xIn) {
        ps.kind[i] = Kind::Fluid;
        if (!ps.isGhost(i)) entered_.push_back({ctx.ranks().key(i), ps.m[i], 0.0});
      }
    }
    // The same sum on every rank, in the order of one rank's storage.
    ctx.ranks().inKeyOrder(entered_);
    for (const auto& e : entered_) massIn_ += e.a;
    // Every rank adds the columns (the same ids on every rank); the one whose slab holds them keeps them.
    if (!flowing) return;
    upstream_ += velocity_ * ctx.dt;
    while (upstream_ > c_.xIn - (c_.layers - 1.5) * ctx.run.dr) {
      upstream_ -= ctx.run.dr;
      addColumn(ctx, upstream_, true);
    }
  }

  void save(std::ostream& os) const override {
    os.write(reinterpret_cast<const char*>(&upstream_), sizeof upstream_);
    os.write(reinterpret_cast<const char*>(&massIn_), sizeof massIn_);
  }
  void load(std::istream& is) override {
    is.read(reinterpret_cast<char*>(&upstream_), sizeof upstream_);
    is.read(reinterpret_cast<char*>(&massIn_), sizeof massIn_);
  }
  void report(EffectReport& r) const override {
    r.values.emplace_back("inflow_velocity_m_per_s", velocity_);
    r.values.emplace_back("inflow_mass_in_kg_per_m", massIn_);
  }

 private:
  void addColumn(StepContext& ctx, double x, bool moving) {
    const Phase& ph = ctx.phases[c_.phase];
    const double g = std::abs(ctx.run.gz), dr = ctx.run.dr;
    for (int k = 0; k < nz_; ++k) {
      const double z = c_.zBottom + (k + 0.5) * dr;
      const double rho = ph.density(ph.rho0 * g * (c_.depth - (z - c_.zBottom)));
      const std::size_t i = ctx.ps.add(x, z, Kind::Buffer, c_.phase, rho * dr * dr, rho);
      ctx.ps.mu[i] = ph.rho0 * ph.nu;
      ctx.ps.vx[i] = moving ? velocity_ : 0.0;
      ctx.ps.p[i] = ph.pressure(rho);
    }
  }

  Config c_;
  int nz_ = 0;
  double velocity_ = 0.0;   // m/s
  double upstream_ = 0.0;   // m, x of the most upstream buffer column
  double massIn_ = 0.0;     // kg per m of width
  std::vector<Ranks::Keyed> entered_;  // this step's buffer particles that became fluid: key, mass
};

}  // namespace

std::unique_ptr<Effect> makeInflow(const EffectBuild& b) {
  const std::string phase = b.params.string("phase");
  const int idx = b.scene.phaseIndex(phase);
  if (idx < 0) b.params.fail("phase", "phase '" + phase + "' is not defined; phases: " + b.scene.phaseList());
  Inflow::Config c{};
  c.phase = static_cast<std::uint8_t>(idx);
  const double q0 = b.params.positive("discharge_lps") / kLitresPerCubicMetre;  // Q0, m^3/s
  c.q = q0 / b.params.positive("channel_width");
  c.xIn = b.params.number("x");
  c.zBottom = b.params.number("z_bottom", 0.0);
  c.depth = b.params.positive("depth");
  if (c.depth < b.scene.dr) b.params.fail("depth", "must hold at least one particle (>= dr)");
  c.layers = static_cast<int>(b.params.integer("layers", 4));
  const int minimum = static_cast<int>(std::ceil(2.0 * b.scene.hOverDr)) + 1;
  if (c.layers < minimum)
    b.params.fail("layers", "must be >= ceil(2 h / dr) + 1 = " + std::to_string(minimum) + " (a full kernel support)");
  c.start = b.params.number("start", 0.0);
  // Faster than sound, the buffer would enter more than a spacing in a step of cfl h / c0 (and the columns
  // a first step adds would have no bound); WCSPH wants |u| near c0 / 10 (eq 20).
  const double velocity = c.q / (std::floor(c.depth / b.scene.dr + 1e-9) * b.scene.dr);
  if (!(velocity < b.run.c0))
    b.params.fail("discharge_lps", "gives an inlet velocity q / depth = " + std::to_string(velocity) +
                                       " m/s, not below the speed of sound c0 = " + std::to_string(b.run.c0) +
                                       " m/s; lower the discharge or raise c0 ([eos] c0 or velocity_scale)");
  // The buffer must lie within the walls' extent (grown by the kernel support), the watchdog's domain:
  // particles beyond it would stop the run at its first step, and a huge buffer would fill the memory.
  if (!b.scene.walls.empty()) {
    Region all;
    for (const auto& w : b.scene.walls) {
      const std::vector<Vec2> pts = w.box ? std::vector<Vec2>{w.box->min, w.box->max} : w.polyline;
      all.polygon.insert(all.polygon.end(), pts.begin(), pts.end());
    }
    const Box e = all.bounds();
    const double reach = constants::kSupportOverH * b.scene.h();
    const double x0 = c.xIn - c.layers * b.scene.dr, z1 = c.zBottom + c.depth;
    const bool xOut = c.xIn < e.min[0] - reach || c.xIn > e.max[0] + reach;
    const char* key = xOut ? "x" : x0 < e.min[0] - reach ? "layers" : c.zBottom < e.min[1] - reach ? "z_bottom" : "depth";
    if (xOut || x0 < e.min[0] - reach || c.zBottom < e.min[1] - reach || z1 > e.max[1] + reach)
      b.params.fail(key, "the buffer [" + std::to_string(x0) + ", " + std::to_string(c.xIn) + "] x [" +
                    std::to_string(c.zBottom) + ", " + std::to_string(z1) + "] m (x - layers dr to x, z_bottom to "
                    "z_bottom + depth) reaches outside the walls' extent [" + std::to_string(e.min[0]) + ", " +
                    std::to_string(e.max[0]) + "] x [" + std::to_string(e.min[1]) + ", " + std::to_string(e.max[1]) +
                    "] m");
  }
  return std::make_unique<Inflow>(c);
}

}  // namespace sedsph
