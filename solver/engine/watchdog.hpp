#pragma once
// Stops a run that has gone unstable before it writes meaningless frames: non-finite values, a density
// outside its phase's bound |rho/rho0 - 1| <= max_density_deviation, a particle that has gone through a
// wall (into its last layer) or left the domain.
#include <optional>
#include <string>
#include <vector>

#include "engine/simulation.hpp"

namespace sedsph {

struct WatchdogFailure {
  std::string check;                  // "non-finite", "density", "wall", "domain"
  std::vector<std::size_t> particles; // indices (at most kMaxOffenders)
  std::size_t count = 0;              // how many particles failed in all
};

class Watchdog {
 public:
  explicit Watchdog(const Simulation& sim);
  std::optional<WatchdogFailure> check(const Simulation& sim) const;
  /// Human-readable diagnosis: the offenders with id, phase, position, velocity, rho/rho0, pressure
  /// and neighbour ids (from the last neighbour list).
  static std::string describe(const Simulation& sim, const WatchdogFailure& f);
  /// What a check means, e.g. "left the domain (outside the walls' bounding box)".
  static const std::string& explain(const std::string& check);
  static constexpr std::size_t kMaxOffenders = 20;

 private:
  static bool nonFinite(const ParticleSet& ps, std::size_t i);
  static bool outOfDensity(const Simulation& sim, std::size_t i);
  bool outOfDomain(const ParticleSet& ps, std::size_t i) const;
  /// Particle i has reached the last particle layer of wall w (a polyline).
  bool behindWall(const Simulation& sim, std::size_t w, std::size_t i) const;

  double xmin_, xmax_, zmin_, zmax_;  // the domain: walls' bounding box, open above
  std::vector<Box> wallBounds_;       // per wall: where a particle can be behind it
};

}  // namespace sedsph
