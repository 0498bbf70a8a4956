#include "run/summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/json_writer.hpp"

namespace sedsph {

std::vector<double> massPerPhase(const Simulation& sim) {
  const ParticleSet& ps = sim.particles();
  std::vector<Ranks::Keyed> fluid;  // key, mass, phase
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.isFluid(i) && !ps.isGhost(i)) fluid.push_back({sim.ranks().key(i), ps.m[i], static_cast<double>(ps.phase[i])});
  std::vector<double> mass(sim.phases().size(), 0.0);
  sim.ranks().inKeyOrder(fluid);
  for (const auto& e : fluid) mass[static_cast<std::size_t>(e.b)] += e.a;
  return mass;
}

ParticleTotals particleTotals(const Simulation& sim) {
  const ParticleSet& ps = sim.particles();
  ParticleTotals t;
  t.perPhase.assign(sim.phases().size(), 0);
  std::vector<long> counts(4 + t.perPhase.size(), 0);  // the kinds, then the fluid per phase
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.isGhost(i)) continue;
    ++counts[static_cast<std::size_t>(ps.kind[i])];
    if (ps.isFluid(i)) ++counts[4 + ps.phase[i]];
  }
  if (const Decomposition* d = sim.ranks().decomposition()) d->comm().sum(counts);
  for (std::size_t k = 0; k < 4; ++k) t.kinds[k] = counts[k], t.total += counts[k];
  for (std::size_t p = 0; p < t.perPhase.size(); ++p) t.perPhase[p] = counts[4 + p];
  t.mass = massPerPhase(sim);
  return t;
}

void startStats(const Simulation& sim, RunState& st) {
  const std::size_t n = sim.phases().size();
  st.rhoRatioMin.assign(n, std::numeric_limits<double>::max());
  st.rhoRatioMax.assign(n, -std::numeric_limits<double>::max());
  st.massStart = massPerPhase(sim);
  st.speedMax.assign(n, 0.0);
  sampleStats(sim, st);
}

void sampleStats(const Simulation& sim, RunState& st) {
  const ParticleSet& ps = sim.particles();
  const auto& phases = sim.phases();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!ps.isFluid(i) || ps.isGhost(i)) continue;  // on several ranks, the owner samples it
    const double r = ps.rho[i] / phases[ps.phase[i]].rho0;
    st.rhoRatioMin[ps.phase[i]] = std::min(st.rhoRatioMin[ps.phase[i]], r);
    st.rhoRatioMax[ps.phase[i]] = std::max(st.rhoRatioMax[ps.phase[i]], r);
    // A square root only when the bound rises (rarely, after the first steps): this loop runs every step.
    const double v2 = ps.vx[i] * ps.vx[i] + ps.vz[i] * ps.vz[i];
    double& bound = st.speedMax[ps.phase[i]];
    if (v2 > bound * bound) bound = std::max(bound, std::sqrt(v2));
  }
}

std::string summaryJson(const Simulation& sim, const RunState& st, const SummaryContext& c) {
  const Scene& s = sim.scene();
  const auto& phases = sim.phases();
  JsonWriter j;
  j.beginObject();
  j.value("status", c.status).value("case", s.caseName).value("scene", s.path).value("title", s.title);
  j.value("dr", s.dr).value("h", s.h()).value("kernel", kernelName(s.kernel)).value("c0", sim.constants().c0);
  j.value("threads", c.threads).value("ranks", c.ranks).value("steps", st.step).value("time", st.time).value("time_end", c.timeEnd);
  j.value("steps_on_one_thread", c.stepsOnOneThread);
  j.value("wall_seconds", c.wallSeconds).value("frames", static_cast<long>(st.frames.size()));

  const ParticleTotals& totals = c.totals;
  j.beginObject("particles").value("total", totals.total);
  for (int k = 0; k < 4; ++k) j.value(kKindNames[static_cast<std::size_t>(k)], totals.kinds[k]);
  j.beginObject("per_phase");
  for (std::size_t p = 0; p < phases.size(); ++p) j.value(phases[p].name, totals.perPhase[p]);
  j.endObject().endObject();

  j.beginArray("effects");
  for (const auto& t : c.effectSeconds) j.beginObject().value("name", t.name).value("seconds", t.seconds).endObject();
  j.endArray();
  j.value("neighbour_search_seconds", c.neighbourSeconds);
  j.value("neighbour_builds", c.neighbourBuilds);  // over the whole run, restarts included

  j.beginObject("dt_limiter_counts");
  for (const auto& [k, v] : st.limiterCounts) j.value(k, v);
  j.endObject();

  const std::vector<double>& massEnd = totals.mass;
  j.beginObject("rho_over_rho0");
  for (std::size_t p = 0; p < phases.size(); ++p) {
    j.beginObject(phases[p].name);
    if (phaseSampled(st, p))
      j.value("min", st.rhoRatioMin[p]).value("max", st.rhoRatioMax[p]);
    else  // the phase has no particle
      j.null("min").null("max");
    j.endObject();
  }
  j.endObject();
  // The largest speed of each phase's fluid after any step, and over c0: the Mach number the weakly
  // compressible model assumes small (docs/output-format.md).
  j.beginObject("largest_speed");
  for (std::size_t p = 0; p < phases.size(); ++p) {
    j.beginObject(phases[p].name);
    if (phaseSampled(st, p))
      j.value("m_per_s", st.speedMax[p]).value("mach", st.speedMax[p] / sim.constants().c0);
    else  // the phase has no particle
      j.null("m_per_s").null("mach");
    j.endObject();
  }
  j.endObject();
  j.beginObject("mass");
  for (std::size_t p = 0; p < phases.size(); ++p)
    j.beginObject(phases[p].name).value("start", st.massStart[p]).value("end", massEnd[p]).endObject();
  j.endObject();

  EffectReport report;
  for (const auto& e : sim.effects()) e->report(report);
  j.beginObject("events");
  for (const auto& [k, v] : report.events) j.value(k, v);
  j.endObject();
  j.beginObject("values");
  for (const auto& [k, v] : report.values) j.value(k, v);
  j.endObject();
  j.beginArray("frame_values");  // one object per frame: its time and what the effects recorded
  for (std::size_t f = 0; f < st.frameValues.size() && f < st.frames.size(); ++f) {
    j.beginObject().value("time", st.frames[f].time);
    for (const auto& [k, v] : st.frameValues[f]) j.value(k, v);
    j.endObject();
  }
  j.endArray();
  if (!c.failure.empty()) j.value(c.status == "stopped" ? "stop" : "failure", c.failure);  // why it ended
  j.endObject();
  return j.str();
}

}  // namespace sedsph
