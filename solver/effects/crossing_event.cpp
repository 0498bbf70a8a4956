// A named event: the first time the particles of a phase found at x >= `x` and z >= `z_min` hold at least
// `min_area` (m^2 per unit width, sum of m / rho; default 0: the first particle) (e.g. "overtopping_start":
// the water flowing across the embankment crest, paper 7.2, whose profile times count from it). An area, not
// a particle count, so that the event means the same at every dr: the breach's inflow bore runs up the
// upstream face and throws a few particles over the crest long before the reservoir overflows (at dr =
// 0.005 m, 7.5e-4 m^2 of them at 1.3-1.6 s; docs/method.md, "The overtopping event"). Recorded in
// summary.json "events", where extract-profile --time-origin finds it.
#include <cmath>
#include <istream>
#include <limits>
#include <ostream>

#include "effects/registry.hpp"

namespace sedsph {

namespace {

class CrossingEvent final : public Effect {
 public:
  CrossingEvent(std::string event, std::uint8_t phase, double x, double zMin, double minArea)
      : event_(std::move(event)), phase_(phase), x_(x), zMin_(zMin), minArea_(minArea) {}
  std::string_view name() const override { return "crossing_event"; }
  Stage stage() const override { return Stage::PostStep; }

  void apply(StepContext& ctx) override {
    if (time_ >= 0.0) return;
    const ParticleSet& ps = ctx.ps;
    double area = 0.0;  // m^2
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.isFluid(i) && ps.phase[i] == phase_ && ps.x[i] >= x_ && ps.z[i] >= zMin_) {
        area += ps.m[i] / ps.rho[i];
        if (area >= minArea_) {
          time_ = ctx.t;
          return;
        }
      }
  }

  void save(std::ostream& os) const override { os.write(reinterpret_cast<const char*>(&time_), sizeof time_); }
  void load(std::istream& is) override { is.read(reinterpret_cast<char*>(&time_), sizeof time_); }
  void report(EffectReport& r) const override {
    if (time_ >= 0.0) r.events.emplace_back(event_, time_);
  }

 private:
  std::string event_;
  std::uint8_t phase_;
  double x_, zMin_, minArea_;  // m, m, m^2
  double time_ = -1.0;  // s; -1 until it happens
};

}  // namespace

std::unique_ptr<Effect> makeCrossingEvent(const EffectBuild& b) {
  const std::string event = b.params.string("event");
  const std::string phase = b.params.string("phase");
  const int idx = b.scene.phaseIndex(phase);
  if (idx < 0) b.params.fail("phase", "phase '" + phase + "' is not defined; phases: " + b.scene.phaseList());
  const double x = b.params.number("x");
  const double zMin = b.params.number("z_min", -std::numeric_limits<double>::max());
  const double minArea = b.params.number("min_area", 0.0);
  if (!(minArea >= 0.0 && std::isfinite(minArea)))
    b.params.fail("min_area", "must be a finite area >= 0 (m^2 per unit width)");
  return std::make_unique<CrossingEvent>(event, static_cast<std::uint8_t>(idx), x, zMin, minArea);
}

}  // namespace sedsph
