#pragma once
// Run-time phase data and run constants, derived once from the scene.
#include <cmath>
#include <string>
#include <vector>

#include "core/periodic.hpp"

namespace sedsph {

/// One phase with its Tait equation of state (paper eq 20): p = B ((rho/rho0)^gamma - 1),
/// B = rho0 c0^2 / gamma with a sound speed c0 common to all phases (docs/sources.md#time-step).
struct Phase {
  std::string name;
  double rho0 = 1000.0;  // kg/m^3
  double nu = 0.0;       // m^2/s
  double B = 0.0;        // Pa
  double gamma = 7.0;
  double maxDensityDeviation = 0.3;

  double pressure(double rho) const { return B * (std::pow(rho / rho0, gamma) - 1.0); }
  double density(double p) const { return rho0 * std::pow(p / B + 1.0, 1.0 / gamma); }
  /// A density outside the phase's bound |rho / rho0 - 1| <= maxDensityDeviation (the watchdog's).
  bool outOfBound(double rho) const { return std::abs(rho / rho0 - 1.0) > maxDensityDeviation; }
};
using PhaseTable = std::vector<Phase>;

struct RunConstants {
  double dr = 0.01;     // initial spacing, m
  double h = 0.012;     // smoothing length, m
  double c0 = 10.0;     // numerical sound speed, m/s
  double gamma = 7.0;   // Tait exponent
  double gx = 0.0, gz = -9.81;  // gravity, m/s^2
  Periodicity periodic;         // a periodic x (scene [domain] periodic_x), else inactive
  double wallVolume() const { return dr * dr; }  // m^2 per unit depth
};

}  // namespace sedsph
