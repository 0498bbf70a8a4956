#pragma once
// Particles as a structure of arrays (2D, vertical axis z). Every array has one entry per particle;
// permute() reorders all of them together (cell sorting), so no index can go stale.
#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "core/field_registry.hpp"

namespace sedsph {

enum class Kind : std::uint8_t { Fluid = 0, Wall = 1, Dummy = 2, Buffer = 3 };
inline constexpr std::array<std::string_view, 4> kKindNames = {"fluid", "wall", "dummy", "buffer"};

/// States of the rigid part of the sediment (paper sec 4; ParticleSet::rigid), written with their names in
/// each frame's field data (`rigid_names`). Pressure, gravity and artificial viscosity skip any rigid
/// particle. kShearOnly particles then move by the shear terms alone (paper eqs 16-17); kFrozen particles do
/// not move at all (velocity zero), their density still follows the continuity equation.
namespace rigid {
inline constexpr std::uint8_t kFree = 0, kShearOnly = 1, kFrozen = 2;
inline constexpr std::array<std::string_view, 3> kNames = {"free", "shear_only", "frozen"};
}

/// Phase index of boundary particles (walls, dummies, gates), written as -1.
inline constexpr std::uint8_t kNoPhase = 255;

struct ParticleSet {
  // State (SI units): position m, velocity m/s, density kg/m^3, mass kg (per unit depth).
  std::vector<double> x, z, vx, vz, rho, m;
  // Closures: pressure Pa, dynamic viscosity Pa s (phase value, or a rheology's mu_eff).
  std::vector<double> p, mu;
  // Rates filled by the force effects: acceleration m/s^2, density rate kg/m^3/s.
  std::vector<double> ax, az, drho;
  // Volume m/rho, m^2 per unit depth: derived, refreshed at the start of every force evaluation so the
  // pair loops multiply instead of divide.
  std::vector<double> vol;
  std::vector<std::uint8_t> phase;    // index into the scene's phases; kNoPhase for boundaries
  std::vector<Kind> kind;
  std::vector<std::uint8_t> body;     // 0 = fixed boundary or fluid; k > 0 = moving wall body k
  std::vector<std::uint8_t> rigid;    // rigid::k*: the rigid part of the sediment (paper sec 4)
  std::vector<std::uint32_t> id;      // stable id, survives sorting and recycling
  FieldRegistry extra;
  /// On several ranks (parallel/decomposition): 1 for a ghost, a copy of a particle another rank owns and
  /// steps; its values are that rank's, refreshed before every evaluation, and what it computes itself is
  /// discarded. Empty on one rank (no ghosts). Reordered with the other arrays; not saved in checkpoints.
  std::vector<std::uint8_t> ghost;
  /// Changes whenever particles are added, removed or reordered (resize, add, removeIf, permute): data
  /// indexed by particle (the neighbour list) that was made for another layout is stale.
  std::uint64_t layout = 0;
  /// Within one lineage the particles have only been appended (add) and removed in order (removeIf), and
  /// trace[i] names particle i: it ascends with the index, a survivor keeps its number, an appended
  /// particle takes a number above all before. Data indexed by particle can then follow them instead of
  /// being made anew (the neighbour list over an inflow and an outflow). Any other change (resize,
  /// permute) starts a new lineage, numbered by index.
  std::uint64_t lineage = 0;
  std::vector<std::uint32_t> trace;

  std::size_t size() const { return x.size(); }
  bool isFluid(std::size_t i) const { return kind[i] == Kind::Fluid; }
  /// Wall and dummy particles (fixed or moving walls); fluid and buffer particles carry a phase.
  bool isBoundary(std::size_t i) const { return kind[i] == Kind::Wall || kind[i] == Kind::Dummy; }
  bool isGhost(std::size_t i) const { return !ghost.empty() && ghost[i] != 0; }

  // Ids: new particles take the oldest released id first, else the next unused one (recycling keeps the
  // ids compact and the choice deterministic). Both are saved in checkpoints.
  std::vector<std::uint32_t> freeIds;  // released ids, oldest first
  std::uint32_t nextId = 0;            // the smallest id never used

  void resize(std::size_t n);
  /// Appends one particle with zero velocity and rates and a fresh id; returns its index.
  std::size_t add(double px, double pz, Kind k, std::uint8_t ph, double mass, double density);
  /// Reorders every array: new[k] = old[order[k]].
  void permute(std::span<const std::uint32_t> order);
  /// Removes the particles with remove[i] != 0 (keeping the others' order) and releases their ids.
  void removeIf(const std::vector<std::uint8_t>& remove);

 private:
  void grow(std::size_t n);
  void reorder(std::span<const std::uint32_t> order);
  void startLineage();  // a new lineage, the particles numbered by index
  std::uint32_t nextTrace_ = 0;  // the number of the next particle appended in this lineage
  std::vector<double> scratchReal_;
  std::vector<std::uint8_t> scratchByte_;
  std::vector<Kind> scratchKind_;
  std::vector<std::uint32_t> scratchId_, keep_;
};

}  // namespace sedsph
