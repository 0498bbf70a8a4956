#include "effects/registry.hpp"

namespace sedsph {

const std::vector<EffectInfo>& effectCatalogue() {
  static const std::vector<EffectInfo> catalogue = {
      {"gate", "a wall body moved at constant velocity (the dam-break gate)",
       "wall: the wall body it moves (its name in [wall.NAME]); velocity: [vx, vz], m/s; "
       "travel: distance moved, m; start: time it starts, s (0); "
       "acceleration: from rest at this rate up to the velocity, m/s^2 (none: at the velocity at once)",
       makeGate},
      {"tait_eos", "pressure from density, Tait equation (paper eq 20)",
       "none (rho0, c0 and gamma come from each [phase.NAME])",
       makeTaitEos},
      {"free_surface", "free-surface flag, number-density form of paper eq 21",
       "beta: threshold of the number density m_i sum_j W_ij / rho0 (0.95)",
       makeFreeSurface},
      {"wall_boundary", "wall and dummy particles: extrapolated pressure, no-slip (Adami et al. 2012)",
       "negative_pressure: clip_fluid | clip | allow, which negative pressures the walls see (clip_fluid)",
       makeWallBoundary},
      {"sps_turbulence", "Smagorinsky sub-particle-scale stress of paper eqs 4 and 7 (Dalrymple & Rogers 2006)",
       "phases: the phases it acts on (e.g. [\"water\"]); cs: Smagorinsky constant C_s (0.12); "
       "ci: isotropic constant C_I (0.0066)",
       makeSpsTurbulence},
      {"bingham_sediment", "Bingham sediment viscosity and the rigid/pseudo-fluid switch (paper sec 4, eqs 8-11)",
       "phases: the sediment phases; "
       "below_yield: frozen | rigid | viscous, what a grain below the switch does (frozen); "
       "in each sediment phase's [phases.NAME] table: mu0: Bingham viscosity, Pa s; "
       "alpha: switch factor (100); yield: mohr_coulomb | constant (mohr_coulomb); "
       "phi_deg: friction angle, deg (mohr_coulomb); tau_y: yield stress, Pa (constant); "
       "pore_pressure: hydrostatic | none (hydrostatic); normal_stress: overburden | pressure (overburden); "
       "water_phase: the pore fluid's phase (water)",
       makeBinghamSediment},
      {"gravity", "body force g on fluid particles",
       "none (g comes from [domain] gravity)",
       makeGravity},
      {"pressure_gradient", "pressure term of paper eq 7 across phases",
       "normalisation: none | lattice, divide by M_zz of the kernel on the initial lattice (none)",
       makePressureGradient},
      {"laminar_viscosity", "laminar viscous term of paper eq 7 across phases",
       "mean: paper | harmonic, the mean of mu_i and mu_j (paper)",
       makeLaminarViscosity},
      {"artificial_viscosity", "Monaghan (1992) artificial viscosity, a numerical dissipation",
       "alpha: Monaghan's alpha, dimensionless",
       makeArtificialViscosity},
      {"continuity", "density rate, paper eq 6 in volume form",
       "none",
       makeContinuity},
      {"density_diffusion", "delta-SPH density diffusion between same-phase pairs",
       "delta: coefficient, dimensionless (0.1); "
       "variant: fourtakas | molteni, with or without the hydrostatic part (fourtakas)",
       makeDensityDiffusion},
      {"inflow", "a discharge through an inlet by a buffer of recycled particles (paper sec 6)",
       "phase: the phase it feeds; discharge_lps: Q0, L/s; channel_width: b, m; x: the inlet line, m; "
       "depth: inflow depth, m; z_bottom: channel bottom, m (0); layers: buffer columns (4); "
       "start: time it starts, s (0)",
       makeInflow},
      {"outflow", "removes fluid leaving through the outlet, ids recycled to the inflow",
       "x: the outlet line, m; z_below: only particles below this height leave, m (no limit)",
       makeOutflow},
      {"crossing_event", "records when a phase first crosses a line (e.g. overtopping_start)",
       "event: its name in summary.json; phase: the phase watched; x: the line, m; "
       "z_min: only particles above this height count, m (no limit); min_area: the area of the phase there "
       "that makes the event, m^2 per unit width (0: the first particle); min_discharge: instead, the discharge "
       "of the phase over the band discharge_from <= x < x that makes it, m^2/s per unit width; discharge_from: "
       "the band's upstream end, m; averaging_time: of the discharge's running mean, s (0.1)",
       makeCrossingEvent},
      {"sediment_budget", "per frame: the sediment area in the domain and deposited past a section",
       "phases: the sediment phases; deposit_from_x: the section a deposit is counted from, m (none)",
       makeSedimentBudget},
      {"particle_shifting", "particle shifting with a free-surface treatment (Lind et al. 2012; Sun et al. 2017)",
       "phases: the fluid phases shifted (e.g. [\"water\"]); "
       "reference_velocity: U of the shifting coefficient D = 4 h U dt, m/s (c0 / 10)",
       makeParticleShifting},
      {"particle_pairing", "per frame: the share of paired fluid particles and their nearest-neighbour histogram",
       "none",
       makeParticlePairing},
      {"settling", "a settling phase: fluid velocities damped until a named time (dynamic relaxation)",
       "duration: the settling phase, s; damping_time: tau of u <- u exp(-dt / tau), s",
       makeSettling},
  };
  return catalogue;
}

std::vector<std::uint8_t> listedPhases(const EffectBuild& b) {
  const std::vector<std::string> names = b.params.strings("phases");
  if (names.empty()) b.params.fail("phases", "names no phase (" + b.scene.phaseList() + ")");
  std::vector<std::uint8_t> listed(b.scene.phases.size(), 0);
  for (const auto& name : names) {
    const int k = b.scene.phaseIndex(name);
    if (k < 0) b.params.fail("phases", "no phase '" + name + "'; phases: " + b.scene.phaseList());
    listed[static_cast<std::size_t>(k)] = 1;
  }
  return listed;
}

std::string effectNames() {
  std::string out;
  for (const auto& e : effectCatalogue()) out += (out.empty() ? "" : ", ") + std::string(e.name);
  return out;
}

std::vector<std::unique_ptr<Effect>> buildEffects(const Scene& scene, const PhaseTable& phases,
                                                  const RunConstants& run) {
  for (const auto& spec : scene.effects) {
    bool known = false;
    for (const auto& e : effectCatalogue()) known = known || e.name == spec.name;
    if (!known)
      throw SceneError(spec.params.where() + ": unknown effect '" + spec.name + "'; valid: " + effectNames());
  }
  std::vector<std::unique_ptr<Effect>> out;
  for (const auto& info : effectCatalogue()) {
    for (const auto& spec : scene.effects) {
      if (spec.name != info.name) continue;
      // Built even when disabled, so that its parameters are still checked.
      const bool enabled = spec.params.boolean("enabled", true);
      auto effect = info.make(EffectBuild{scene, spec.params, phases, run});
      spec.params.finish();
      if (enabled) out.push_back(std::move(effect));
    }
  }
  return out;
}

}  // namespace sedsph
