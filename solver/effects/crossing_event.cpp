// A named event: the first time a particle of a phase is found at x >= `x` and z >= `z_min` (e.g.
// "overtopping_start": the first water across the embankment crest, paper 7.2, whose profile times count
// from it). Recorded in summary.json "events", where extract-profile --time-origin finds it.
#include <istream>
#include <limits>
#include <ostream>

#include "effects/registry.hpp"

namespace sedsph {

namespace {

class CrossingEvent final : public Effect {
 public:
  CrossingEvent(std::string event, std::uint8_t phase, double x, double zMin)
      : event_(std::move(event)), phase_(phase), x_(x), zMin_(zMin) {}
  std::string_view name() const override { return "crossing_event"; }
  Stage stage() const override { return Stage::PostStep; }

  void apply(StepContext& ctx) override {
    if (time_ >= 0.0) return;
    const ParticleSet& ps = ctx.ps;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.isFluid(i) && ps.phase[i] == phase_ && ps.x[i] >= x_ && ps.z[i] >= zMin_) {
        time_ = ctx.t;
        return;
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
  double x_, zMin_;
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
  return std::make_unique<CrossingEvent>(event, static_cast<std::uint8_t>(idx), x, zMin);
}

}  // namespace sedsph
