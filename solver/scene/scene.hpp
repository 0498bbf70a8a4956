#pragma once
// The typed scene model: everything a run needs, read and checked from a scene file by
// io/scene_reader. Effects read their own parameters from `params` of their EffectSpec.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/kernel.hpp"
#include "core/periodic.hpp"
#include "io/params.hpp"

namespace sedsph {

struct PhaseSpec {
  std::string name;
  double rho0 = 1000.0;  // reference density, kg/m^3
  double nu = 0.0;       // kinematic viscosity, m^2/s (rheology effects may override mu per particle)
  double maxDensityDeviation = 0.3;  // watchdog bound on |rho/rho0 - 1|
  Params params;         // the [phases.NAME] table; rheology effects read their keys from it
};

struct FillSpec {
  std::string name;
  std::uint8_t phase = 0;
  Region region;
};

struct WallSpec {
  std::string name;
  std::vector<Vec2> polyline;  // the wall surface; particles are placed behind it
  std::optional<Box> box;      // or a solid block of wall particles (a gate)
  bool fluidOnLeft = true;     // fluid side of the polyline, looking along its direction
  int layers = 3;              // wall line + dummy lines (paper section 6)
};

struct EffectSpec {
  std::string name;
  Params params;
};

struct EosSpec {
  double gamma = 7.0;
  std::optional<double> c0;             // m/s; else factor x velocity scale
  double soundSpeedFactor = 10.0;
  std::optional<double> velocityScale;  // m/s; else sqrt(2 g H) of the initial fluid
};

/// How a step takes its first rates: evaluated for the state at its start (the paper's predictor-corrector,
/// two force evaluations a step), or the latest known, those of the previous step's corrector (one a step).
enum class TimeScheme { PredictorCorrector, OneEvaluation };

struct TimeSpec {
  double end = 1.0;                // s
  TimeScheme scheme = TimeScheme::PredictorCorrector;
  double cfl = 0.25;
  double viscousFactor = 0.125;
  double forceFactor = 0.25;
  std::optional<double> fixedDt;   // s; variable dt when absent
  double outputInterval = 0.01;    // s
  std::vector<double> outputTimes; // s, extra frames (e.g. the times of measured profiles), ascending
  int sortInterval = 10;           // steps between particle reordering by cell
};

enum class InitialPressure { Hydrostatic, Zero };

struct OutputSpec {
  std::vector<std::string> fields;  // empty: the defaults (velocity, pressure, density, phase, id, kind and,
                                    // with that effect, free_surface)
  bool float64 = false;
  int compressionLevel = 1;   // zlib level, 1..9
  int checkpointsKept = 2;
  /// On several MPI ranks: below this many particles rank 0 gathers each frame and checkpoint into one file
  /// (the single-rank form); from it on, every rank writes its piece (docs/parallel.md). Particles.
  long gatherBelow = kDefaultGatherBelow;
  /// About 0.3 GB of a frame's state gathered on rank 0 (some 40 values of 8 bytes a particle).
  static constexpr long kDefaultGatherBelow = 1'000'000;
};

struct Scene {
  std::string path;      // the scene file
  std::string caseName;  // [case] name, default: the case directory name
  std::string title;
  double dr = 0.01;      // m
  double hOverDr = 1.2;
  KernelType kernel = KernelType::CubicSpline;
  bool neighboursPerStep = true;  // a list kept over steps while its skin covers them; false: one per evaluation
  bool fusedPairLoops = true;     // the pair terms summed in one pass; false: one loop per effect
  Vec2 gravity{0.0, -9.81};  // m/s^2
  Periodicity periodic;      // [domain] periodic_x: x wraps onto [x0, x1) (inactive by default)
  EosSpec eos;
  InitialPressure initialPressure = InitialPressure::Hydrostatic;
  std::vector<PhaseSpec> phases;
  /// Per phase: named by a fill, an effect or another phase's table (e.g. inflow's phase, water_phase).
  /// The speed of sound is set by the phases in use only; empty means all are.
  std::vector<bool> phaseInUse;
  std::vector<FillSpec> fills;
  std::vector<WallSpec> walls;
  std::vector<EffectSpec> effects;
  TimeSpec time;
  OutputSpec output;
  Params root;

  double h() const { return hOverDr * dr; }
  /// Index of a phase by name, or -1.
  int phaseIndex(const std::string& name) const;
  std::string phaseList() const;  // "water, sediment"
  const WallSpec* wall(const std::string& name) const;
};

}  // namespace sedsph
