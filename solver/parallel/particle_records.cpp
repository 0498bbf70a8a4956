#include "parallel/particle_records.hpp"

namespace sedsph {

namespace {
constexpr std::size_t kCoreValues = 17;  // 12 real arrays, phase, body, rigid, kind, id

template <class PS, class F>
void forEachReal(PS& ps, F&& f) {
  for (auto* v : {&ps.x, &ps.z, &ps.vx, &ps.vz, &ps.rho, &ps.m, &ps.p, &ps.mu, &ps.ax, &ps.az, &ps.drho, &ps.vol}) f(*v);
}
}  // namespace

std::size_t recordWidth(const ParticleSet& ps) { return kCoreValues + 1 + ps.extra.fields().size(); }

void packRecord(const ParticleSet& ps, std::size_t i, std::uint64_t key, std::vector<double>& out) {
  forEachReal(ps, [&](const std::vector<double>& v) { out.push_back(v[i]); });
  out.push_back(ps.phase[i]);
  out.push_back(ps.body[i]);
  out.push_back(ps.rigid[i]);
  out.push_back(static_cast<double>(static_cast<std::uint8_t>(ps.kind[i])));
  out.push_back(ps.id[i]);
  out.push_back(static_cast<double>(key));
  for (const auto& f : ps.extra.fields()) out.push_back(f.values[i]);
}

std::uint64_t unpackRecord(ParticleSet& ps, std::size_t i, const double* record) {
  const double* r = record;
  forEachReal(ps, [&](std::vector<double>& v) { v[i] = *r++; });
  ps.phase[i] = static_cast<std::uint8_t>(*r++);
  ps.body[i] = static_cast<std::uint8_t>(*r++);
  ps.rigid[i] = static_cast<std::uint8_t>(*r++);
  ps.kind[i] = static_cast<Kind>(static_cast<std::uint8_t>(*r++));
  ps.id[i] = static_cast<std::uint32_t>(*r++);
  const auto key = static_cast<std::uint64_t>(*r++);
  for (auto& f : ps.extra.fields()) f.values[i] = *r++;
  return key;
}

namespace {
template <class PS, class F>
void forEachRefreshed(PS& ps, F&& f) {
  for (auto* v : {&ps.x, &ps.z, &ps.vx, &ps.vz, &ps.rho, &ps.m, &ps.p, &ps.mu}) f(*v);
}
constexpr std::size_t kRefreshedCore = 10;  // 8 real arrays, rigid, kind
}  // namespace

std::size_t refreshWidth(const ParticleSet& ps) {
  std::size_t n = kRefreshedCore;
  for (const auto& f : ps.extra.fields()) n += f.use == FieldUse::State ? 1 : 0;
  return n;
}

void packRefresh(const ParticleSet& ps, std::size_t i, std::vector<double>& out) {
  forEachRefreshed(ps, [&](const std::vector<double>& v) { out.push_back(v[i]); });
  out.push_back(ps.rigid[i]);
  out.push_back(static_cast<double>(static_cast<std::uint8_t>(ps.kind[i])));
  for (const auto& f : ps.extra.fields())
    if (f.use == FieldUse::State) out.push_back(f.values[i]);
}

void unpackRefresh(ParticleSet& ps, std::size_t i, const double* record) {
  const double* r = record;
  forEachRefreshed(ps, [&](std::vector<double>& v) { v[i] = *r++; });
  ps.rigid[i] = static_cast<std::uint8_t>(*r++);
  ps.kind[i] = static_cast<Kind>(static_cast<std::uint8_t>(*r++));
  for (auto& f : ps.extra.fields())
    if (f.use == FieldUse::State) f.values[i] = *r++;
}

}  // namespace sedsph
