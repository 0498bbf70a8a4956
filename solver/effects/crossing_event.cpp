// A named event: the first time the particles of a phase found at x >= `x` and z >= `z_min` hold at least
// `min_area` (m^2 per unit width, sum of m / rho; default 0: the first particle), or, with `min_discharge`
// (m^2/s per unit width), the first time the discharge of the phase over the band `discharge_from` <= x <
// `x` above z_min, as a running mean over `averaging_time` (s, default 0.1), reaches it. Recorded in
// summary.json "events", where extract-profile --time-origin finds it (e.g. "overtopping_start": the water
// flowing across the embankment crest, paper 7.2, whose profile times count from it). An area or a
// discharge, not a particle count, so that the event means the same at every dr; a discharge, because the
// breach's inflow bore runs up the upstream face and over the crest long before the reservoir overflows
// (a splash at 11.31 L/s; at 15 and 20 L/s a trickle of 2-18 L/s/m for 1.5-1.8 s, which holds more than
// 1e-3 m^2 past the crest; docs/method.md, "The overtopping event").
#include <cmath>
#include <istream>
#include <limits>
#include <ostream>
#include <vector>

#include "effects/registry.hpp"

namespace sedsph {

namespace {

/// Default averaging time of the discharge rule, s: longer than a splash over the crest (about 0.05 s),
/// short against the time the reservoir takes to fill.
constexpr double kAveragingTime = 0.1;

/// The discharge rule: the band's upstream end, the threshold and the averaging time.
struct DischargeRule {
  double from = 0.0;       // m
  double minimum = 0.0;    // m^2/s per unit width; 0: the area rule
  double averaging = 0.0;  // s, time constant of the running mean
};

class CrossingEvent final : public Effect {
 public:
  CrossingEvent(std::string event, std::uint8_t phase, double x, double zMin, double minArea, DischargeRule q)
      : event_(std::move(event)), phase_(phase), x_(x), zMin_(zMin), minArea_(minArea), q_(q) {}
  std::string_view name() const override { return "crossing_event"; }
  Stage stage() const override { return Stage::PostStep; }

  void apply(StepContext& ctx) override {
    if (time_ >= 0.0) return;
    if (q_.minimum > 0.0) return discharge(ctx);
    const ParticleSet& ps = ctx.ps;
    entries_.clear();
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (watched(ps, i) && ps.x[i] >= x_) entries_.push_back({ctx.ranks().key(i), ps.m[i] / ps.rho[i], 0.0});
    ctx.ranks().inKeyOrder(entries_);
    double area = 0.0;  // m^2, summed in the order of one rank's storage
    for (const auto& e : entries_) {
      area += e.a;
      if (area >= minArea_) {
        time_ = ctx.t;
        return;
      }
    }
  }

  // The running mean is saved only with the discharge rule: checkpoints of the area rule keep their layout.
  void save(std::ostream& os) const override {
    os.write(reinterpret_cast<const char*>(&time_), sizeof time_);
    if (q_.minimum > 0.0) os.write(reinterpret_cast<const char*>(&mean_), sizeof mean_);
  }
  void load(std::istream& is) override {
    is.read(reinterpret_cast<char*>(&time_), sizeof time_);
    if (q_.minimum > 0.0) is.read(reinterpret_cast<char*>(&mean_), sizeof mean_);
  }
  void report(EffectReport& r) const override {
    if (time_ >= 0.0) r.events.emplace_back(event_, time_);
  }

 private:
  /// A fluid particle of the watched phase above z_min.
  bool watched(const ParticleSet& ps, std::size_t i) const {
    return ps.isFluid(i) && !ps.isGhost(i) && ps.phase[i] == phase_ && ps.z[i] >= zMin_;
  }

  /// The band's discharge, sum(u_x m / rho) / (x - from), into a running mean that relaxes over the
  /// averaging time (weight 1 - exp(-dt / T): the same mean for steps of any length).
  void discharge(const StepContext& ctx) {
    const ParticleSet& ps = ctx.ps;
    entries_.clear();
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (watched(ps, i) && ps.x[i] >= q_.from && ps.x[i] < x_)
        entries_.push_back({ctx.ranks().key(i), ps.vx[i] * ps.m[i] / ps.rho[i], 0.0});
    ctx.ranks().inKeyOrder(entries_);
    double flux = 0.0;  // m^3/s per unit width, over the band, in the order of one rank's storage
    for (const auto& e : entries_) flux += e.a;
    mean_ += (flux / (x_ - q_.from) - mean_) * -std::expm1(-ctx.dt / q_.averaging);
    if (mean_ >= q_.minimum) time_ = ctx.t;
  }

  std::string event_;
  std::uint8_t phase_;
  double x_, zMin_, minArea_;  // m, m, m^2
  DischargeRule q_;
  double time_ = -1.0;  // s; -1 until it happens
  double mean_ = 0.0;   // m^2/s per unit width, the running mean of the band's discharge
  std::vector<Ranks::Keyed> entries_;  // this step's watched particles: key, area or discharge (reused)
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
  DischargeRule q;
  q.minimum = b.params.number("min_discharge", 0.0);
  if (!(q.minimum >= 0.0 && std::isfinite(q.minimum)))
    b.params.fail("min_discharge", "must be a finite discharge >= 0 (m^2/s per unit width)");
  if (q.minimum > 0.0) {
    if (minArea > 0.0) b.params.fail("min_discharge", "replaces min_area: give one of the two");
    q.from = b.params.number("discharge_from");
    if (!(std::isfinite(q.from) && q.from < x))
      b.params.fail("discharge_from", "must be a finite x upstream of x (m): the band is discharge_from <= x < x");
    q.averaging = b.params.positive("averaging_time", kAveragingTime);
    if (!std::isfinite(q.averaging)) b.params.fail("averaging_time", "must be a finite time > 0 (s)");
  }
  return std::make_unique<CrossingEvent>(event, static_cast<std::uint8_t>(idx), x, zMin, minArea, q);
}

}  // namespace sedsph
