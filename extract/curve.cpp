// extractCurve: member set -> alpha complex -> main components -> contact filter -> offset chains.
#include "curve.hpp"

#include <algorithm>
#include <cmath>

#include "extract_error.hpp"
#include "point_grid.hpp"
#include "text.hpp"

namespace sedsph::extract {
namespace {

/// The exterior side of a boundary edge is probed at its midpoint + kContactProbeDistance dr along the
/// outward normal, within kContactProbeRadius dr: this covers a neighbour whose centre is 0 to 1.5 dr
/// beyond the edge and up to dr/2 along it, i.e. the next lattice row of a wall or of another phase.
/// Dimensionless (units of dr).
constexpr double kContactProbeDistance = 0.75;
constexpr double kContactProbeRadius = 0.75;
/// The centres of boundary particles lie half a spacing inside the material (docs/extract.md).
/// Dimensionless (units of dr).
constexpr double kCentreInset = 0.5;

const std::vector<std::string> kCurveNames = {"bed", "free-surface", "interface"};

struct Selection {
  std::vector<std::string> phases;
  std::vector<bool> inSet;   // per phase index: member phase
  int facing = kNoPhase;     // interface: the phase the kept edges must face
};

Selection select(const Frame& f, const CurveSettings& s) {
  Selection sel;
  sel.inSet.assign(f.phaseNames.size(), false);
  const auto need = [&](std::size_t count, const char* what) {
    if (s.phases.size() != count)
      throw ExtractError("--curve " + curveKindName(s.kind) + " needs " + what + "; got " +
                         std::to_string(s.phases.size()) + " (phases in " + f.file.string() + ": " +
                         joinNames(f.phaseNames) + ")");
  };
  if (s.kind == CurveKind::Bed) {
    sel.phases = s.phases.empty() ? std::vector<std::string>{kDefaultSedimentPhase} : s.phases;
    if (sel.phases.size() != 1) need(1, "one --phase (the sediment)");
  } else if (s.kind == CurveKind::Interface) {
    need(2, "two --phase options (the phase below, then the phase above)");
    sel.phases = s.phases;
    sel.facing = f.phaseIndex(sel.phases[1]);
    sel.phases.resize(1);
  } else {
    sel.phases = s.phases.empty() ? f.phaseNames : s.phases;
  }
  for (const auto& name : sel.phases) sel.inSet[static_cast<std::size_t>(f.phaseIndex(name))] = true;
  if (sel.facing != kNoPhase && sel.inSet[static_cast<std::size_t>(sel.facing)])
    throw ExtractError("--curve interface needs two different phases; got '" + s.phases[0] + "' twice");
  if (s.kind == CurveKind::Interface) sel.phases = s.phases;
  return sel;
}

}  // namespace

CurveKind parseCurveKind(const std::string& name) {
  for (std::size_t k = 0; k < kCurveNames.size(); ++k)
    if (kCurveNames[k] == name) return static_cast<CurveKind>(k);
  throw ExtractError("--curve '" + name + "': unknown curve; valid: " + joinNames(kCurveNames));
}

std::string curveKindName(CurveKind kind) { return kCurveNames[static_cast<std::size_t>(kind)]; }

Curve extractCurve(const Frame& f, const CurveSettings& s) {
  const Selection sel = select(f, s);
  Curve c;
  c.time = f.time;
  c.dr = f.dr;
  c.alphaSquared = (s.alphaK * f.dr) * (s.alphaK * f.dr);
  c.phases = sel.phases;

  std::vector<std::uint32_t> members, others;   // frame indices
  for (std::uint32_t i = 0; i < f.size(); ++i)
    (f.isFluid(i) && sel.inSet[static_cast<std::size_t>(f.phase[i])] ? members : others).push_back(i);
  const std::string where = f.file.string() + " (t = " + formatNumber(f.time) + " s)";
  if (members.empty()) throw ExtractError("no particles of phase " + joinNames(sel.phases, "/") + " in " + where);
  c.members = members.size();

  std::vector<double> px(members.size()), pz(members.size());
  for (std::size_t k = 0; k < members.size(); ++k) {
    px[k] = f.x[members[k]];
    pz[k] = f.z[members[k]];
  }
  const AlphaComplex complex = alphaComplex(px, pz, c.alphaSquared);
  for (const auto size : complex.componentSize)
    if (size < s.minComponentParticles) {
      ++c.droppedComponents;
      c.droppedParticles += size;
    }

  const double probe = kContactProbeDistance * f.dr, radius = kContactProbeRadius * f.dr;
  const PointGrid grid(f.x, f.z, others, radius);
  const auto obstacle = [&](std::uint32_t i) { return !f.isFluid(i); };
  const auto facing = [&](std::uint32_t i) { return f.isFluid(i) && f.phase[i] == sel.facing; };
  std::vector<BoundaryEdge> kept;
  for (const auto& e : complex.edges) {
    if (complex.componentSize[static_cast<std::size_t>(complex.component[e.a])] < s.minComponentParticles) continue;
    const double dx = px[e.b] - px[e.a], dz = pz[e.b] - pz[e.a], len = std::hypot(dx, dz);
    const double qx = 0.5 * (px[e.a] + px[e.b]) + probe * dz / len;
    const double qz = 0.5 * (pz[e.a] + pz[e.b]) - probe * dx / len;
    const bool keep = s.kind == CurveKind::Interface ? grid.anyWithin(qx, qz, radius, facing)
                                                      : !grid.anyWithin(qx, qz, radius, obstacle);
    if (keep) kept.push_back(e);
  }
  if (kept.empty())
    throw ExtractError("no " + curveKindName(s.kind) + " curve in " + where + ": " +
                       (s.kind == CurveKind::Interface ? "phases '" + s.phases[0] + "' and '" + s.phases[1] +
                                                             "' do not touch"
                                                       : "no free boundary on alpha components of at least " +
                                                             std::to_string(s.minComponentParticles) + " particles"));
  c.chains = assembleChains(kept, px, pz, kCentreInset * f.dr);
  return c;
}

}  // namespace sedsph::extract
