#pragma once
// Curves extracted from a frame: which particles and which boundary edges make a `bed`, a
// `free-surface` or an `interface`, and the settings that decide it (docs/extract.md).
#include <cstddef>
#include <string>
#include <vector>

#include "alpha_complex.hpp"
#include "frame.hpp"

namespace sedsph::extract {

enum class CurveKind { Bed, FreeSurface, Interface };
/// "bed" | "free-surface" | "interface"; throws listing the valid names.
CurveKind parseCurveKind(const std::string& name);
std::string curveKindName(CurveKind kind);

/// Default K of alpha = (K dr)^2: above the circumradius of a lattice cell (dr / sqrt 2 = 0.71 dr) with
/// room for the disorder of SPH particles, below the kernel support 2h = 2.4 dr (h = 1.2 dr, paper
/// sec 3), so the curve bridges gaps up to 2K dr = 3 dr and no wider (docs/extract.md). Dimensionless.
inline constexpr double kDefaultAlphaK = 1.5;
/// Default smallest alpha component kept, in particles: smaller clumps (suspended grains, spray) are
/// not the bed or the free surface of the main body; a 4 x 5 patch of particles (docs/extract.md). Count.
inline constexpr std::size_t kDefaultMinComponentParticles = 20;
/// The phase `bed` uses when no --phase is given.
inline constexpr const char* kDefaultSedimentPhase = "sediment";

struct CurveSettings {
  CurveKind kind = CurveKind::Bed;
  /// bed: one phase (default kDefaultSedimentPhase); interface: two phases, the curve is the boundary of
  /// the first facing the second; free-surface: the liquid phases (empty = every fluid phase).
  std::vector<std::string> phases;
  double alphaK = kDefaultAlphaK;
  std::size_t minComponentParticles = kDefaultMinComponentParticles;
};

struct Point2 {
  double x = 0.0, z = 0.0;
};
using Polyline = std::vector<Point2>;

struct Curve {
  double time = 0.0;            // frame time on the run's clock, s
  double dr = 0.0;              // m
  double alphaSquared = 0.0;    // (K dr)^2, m^2
  std::vector<std::string> phases;   // the phases actually used
  /// Boundary polylines, moved outward by dr/2, oriented with the material on the right (a top
  /// surface runs towards +x); a closed chain repeats its first point.
  std::vector<Polyline> chains;
  std::size_t members = 0;            // particles in the set
  std::size_t droppedComponents = 0;  // alpha components below minComponentParticles
  std::size_t droppedParticles = 0;
};

/// Extracts one curve; throws ExtractError naming the frame for an unknown or empty phase and for a
/// frame where no curve exists (no component large enough, phases that do not touch).
Curve extractCurve(const Frame& frame, const CurveSettings& settings);

/// Chains the kept boundary edges (indices into px, pz) and moves every vertex by `offset` (m) along the
/// mean outward normal of its adjacent chain edges; the two ends of an open chain (where it meets a wall
/// or another phase) also move by `offset` along the chain, as the material extends that far beyond the
/// last centre. Deterministic for a given edge order.
std::vector<Polyline> assembleChains(const std::vector<BoundaryEdge>& edges, const std::vector<double>& px,
                                     const std::vector<double>& pz, double offset);

}  // namespace sedsph::extract
