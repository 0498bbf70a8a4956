#include "engine/watchdog.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "parallel/comm.hpp"
#include "scene/initial_state.hpp"

namespace sedsph {

namespace {
/// Room above the initial walls and fluid that a splash may use before it counts as lost, in units of
/// the domain height. Dimensionless.
constexpr double kHeadroomOverHeight = 1.0;
}  // namespace

Watchdog::Watchdog(const Simulation& sim) {
  const ParticleSet& ps = sim.particles();
  xmin_ = zmin_ = std::numeric_limits<double>::max();
  xmax_ = zmax_ = -xmin_;
  // On several ranks each holds a slab: the domain is that of all of them (a collective call).
  const Comm& comm = Comm::world();
  const bool anyWall =
      comm.any(std::any_of(ps.kind.begin(), ps.kind.end(), [](Kind k) { return k != Kind::Fluid; }));
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (anyWall && !ps.isBoundary(i)) continue;
    xmin_ = std::min(xmin_, ps.x[i]);
    xmax_ = std::max(xmax_, ps.x[i]);
    zmin_ = std::min(zmin_, ps.z[i]);
    zmax_ = std::max(zmax_, ps.z[i]);
  }
  for (std::size_t i = 0; i < ps.size(); ++i) zmax_ = std::max(zmax_, ps.z[i]);
  xmin_ = comm.minimum(xmin_), zmin_ = comm.minimum(zmin_);
  xmax_ = comm.maximum(xmax_), zmax_ = comm.maximum(zmax_);
  const double margin = sim.kernel().support();
  for (const auto& w : sim.scene().walls) {  // each polyline's band: its points' box grown by its reach
    Region line;
    line.polygon = w.polyline;
    Box b = w.box ? *w.box : line.bounds();
    const double reach = w.layers * sim.scene().dr + margin;
    b.min = {b.min[0] - reach, b.min[1] - reach};
    b.max = {b.max[0] + reach, b.max[1] + reach};
    wallBounds_.push_back(b);
  }
  xmin_ -= margin;
  xmax_ += margin;
  zmin_ -= margin;
  zmax_ += kHeadroomOverHeight * (zmax_ - zmin_) + margin;
}

bool Watchdog::nonFinite(const ParticleSet& ps, std::size_t i) {
  return !std::isfinite(ps.x[i] + ps.z[i] + ps.vx[i] + ps.vz[i] + ps.rho[i]);
}

bool Watchdog::outOfDensity(const Simulation& sim, std::size_t i) {
  const ParticleSet& ps = sim.particles();
  return sim.phases()[ps.phase[i]].outOfBound(ps.rho[i]);
}

bool Watchdog::outOfDomain(const ParticleSet& ps, std::size_t i) const {
  return ps.x[i] < xmin_ || ps.x[i] > xmax_ || ps.z[i] < zmin_ || ps.z[i] > zmax_;
}

bool Watchdog::behindWall(const Simulation& sim, std::size_t w, std::size_t i) const {
  const ParticleSet& ps = sim.particles();
  const WallSpec& wall = sim.scene().walls[w];
  if (wall.box) return false;  // a moving block: its particles repel, there is no "behind"
  const Box& b = wallBounds_[w];
  if (ps.x[i] < b.min[0] || ps.x[i] > b.max[0] || ps.z[i] < b.min[1] || ps.z[i] > b.max[1])
    return false;  // outside the wall's band: cannot be behind it
  const double dr = sim.scene().dr, reach = wall.layers * dr + sim.kernel().support();
  const double depth = depthBehindWall(wall, ps.x[i], ps.z[i]);
  return depth > (wall.layers - 0.5) * dr && depth < reach;
}

std::optional<WatchdogFailure> Watchdog::check(const Simulation& sim) const {
  const ParticleSet& ps = sim.particles();
  const std::size_t walls = sim.scene().walls.size();
  // Every step passes this: first whether anything is wrong, in parallel; only then the diagnosis, in
  // index order (the same offenders whatever the thread count).
  bool any = false;
  const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static) reduction(|| : any)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (ps.isBoundary(i) || ps.isGhost(i) || any) continue;  // a ghost is its owner's to check
    any = nonFinite(ps, i) || outOfDensity(sim, i) || outOfDomain(ps, i);
    for (std::size_t w = 0; w < walls && !any; ++w) any = behindWall(sim, w, i);
  }
  if (!any) return std::nullopt;
  WatchdogFailure f;
  auto flag = [&](const char* check, std::size_t i) {
    if (f.check.empty()) f.check = check;
    if (f.check != check) return;
    ++f.count;
    if (f.particles.size() < kMaxOffenders) f.particles.push_back(i);
  };
  auto scan = [&](const char* check, auto&& fails) {  // the first check that fails names the failure
    if (!f.check.empty() && f.check != check) return;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (!ps.isBoundary(i) && !ps.isGhost(i) && fails(i)) flag(check, i);
  };
  scan("non-finite", [&](std::size_t i) { return nonFinite(ps, i); });
  scan("density", [&](std::size_t i) { return outOfDensity(sim, i); });
  scan("domain", [&](std::size_t i) { return outOfDomain(ps, i); });
  for (std::size_t w = 0; w < walls; ++w) scan("wall", [&](std::size_t i) { return behindWall(sim, w, i); });
  if (f.check.empty()) return std::nullopt;
  return f;
}

const std::string& Watchdog::explain(const std::string& check) {
  static const std::map<std::string, std::string> what = {
      {"non-finite", "a non-finite position, velocity or density"},
      {"density", "density outside the phase's bound |rho/rho0 - 1| <= max_density_deviation"},
      {"domain", "left the domain (outside the walls' bounding box)"},
      {"wall", "went through a wall (reached its last particle layer)"}};
  return what.at(check);
}

std::string Watchdog::describe(const Simulation& sim, const WatchdogFailure& f) {
  const ParticleSet& ps = sim.particles();
  const Neighbours& nb = sim.neighbours();
  std::ostringstream os;
  os << f.count << " particle(s) with " << explain(f.check) << "; the first " << f.particles.size() << ":\n";
  for (std::size_t i : f.particles) {
    const bool fluid = ps.phase[i] != kNoPhase;
    os << "  id " << ps.id[i] << " phase " << (fluid ? sim.phases()[ps.phase[i]].name : "-") << " at (" << ps.x[i]
       << ", " << ps.z[i] << ") m, u = (" << ps.vx[i] << ", " << ps.vz[i] << ") m/s, rho/rho0 = "
       << (fluid ? ps.rho[i] / sim.phases()[ps.phase[i]].rho0 : 0.0) << ", p = " << ps.p[i] << " Pa";
    if (i < nb.end.size()) {
      os << ", " << nb.end[i] - nb.begin[i] << " neighbours:";
      for (std::uint32_t k = nb.begin[i]; k < nb.end[i] && k < nb.begin[i] + 12; ++k) os << ' ' << ps.id[nb.j[k]];
    }
    os << '\n';
  }
  return os.str();
}

}  // namespace sedsph
