#include "core/particle_set.hpp"

#include <atomic>

#include "core/permute.hpp"

namespace sedsph {

namespace {
/// Lineages are numbered across every particle set of the process, so that a set assigned from another
/// does not take up a lineage its list knows.
std::uint64_t newLineage() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}
}  // namespace

void ParticleSet::resize(std::size_t n) {
  grow(n);
  startLineage();
}

void ParticleSet::startLineage() {
  lineage = newLineage();
  for (std::size_t i = 0; i < size(); ++i) trace[i] = static_cast<std::uint32_t>(i);
  nextTrace_ = static_cast<std::uint32_t>(size());
}

void ParticleSet::grow(std::size_t n) {
  ++layout;
  for (auto* v : {&x, &z, &vx, &vz, &rho, &m, &p, &mu, &ax, &az, &drho, &vol}) v->resize(n, 0.0);
  for (auto* v : {&phase, &body, &rigid}) v->resize(n, 0);
  kind.resize(n, Kind::Fluid);
  id.resize(n, 0);
  trace.resize(n, 0);
  if (!ghost.empty()) ghost.resize(n, 0);
  extra.resize(n);
}

std::size_t ParticleSet::add(double px, double pz, Kind k, std::uint8_t ph, double mass, double density) {
  const std::size_t i = size();
  grow(i + 1);
  trace[i] = nextTrace_++;
  x[i] = px;
  z[i] = pz;
  kind[i] = k;
  phase[i] = ph;
  m[i] = mass;
  rho[i] = density;
  if (!freeIds.empty()) {
    id[i] = freeIds.front();
    freeIds.erase(freeIds.begin());
  } else {
    id[i] = nextId++;
  }
  return i;
}

void ParticleSet::removeIf(const std::vector<std::uint8_t>& remove) {
  keep_.clear();
  for (std::size_t i = 0; i < size(); ++i) {
    if (remove[i])
      freeIds.push_back(id[i]);
    else
      keep_.push_back(static_cast<std::uint32_t>(i));
  }
  if (keep_.size() != size()) reorder(keep_);  // in order: the lineage goes on
}

void ParticleSet::permute(std::span<const std::uint32_t> order) {
  reorder(order);
  startLineage();
}

void ParticleSet::reorder(std::span<const std::uint32_t> order) {
  ++layout;
  for (auto* v : {&x, &z, &vx, &vz, &rho, &m, &p, &mu, &ax, &az, &drho, &vol})
    applyPermutation(*v, order, scratchReal_);
  for (auto* v : {&phase, &body, &rigid}) applyPermutation(*v, order, scratchByte_);
  applyPermutation(kind, order, scratchKind_);
  applyPermutation(id, order, scratchId_);
  applyPermutation(trace, order, scratchId_);
  if (!ghost.empty()) applyPermutation(ghost, order, scratchByte_);
  extra.permute(order);
}

}  // namespace sedsph
