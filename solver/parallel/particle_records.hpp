#pragma once
// A particle as a flat record of doubles, every array of the ParticleSet and its registered fields, so that
// ranks can send particles (migration, ghosts, a gathered frame) without knowing which effect owns what.
// Integers (phase, kind, id, the order key) are below 2^53 and travel exactly.
#include <cstdint>
#include <vector>

#include "core/particle_set.hpp"

namespace sedsph {

/// Doubles per record: 17 core values, the order key, one per registered field.
std::size_t recordWidth(const ParticleSet& ps);
/// Appends particle i with its order key (see Decomposition) to out.
void packRecord(const ParticleSet& ps, std::size_t i, std::uint64_t key, std::vector<double>& out);
/// Particle i takes the record's values; returns its key.
std::uint64_t unpackRecord(ParticleSet& ps, std::size_t i, const double* record);

/// A ghost's refresh before an evaluation: only what the evaluation reads before it computes it itself (the
/// state, the pressure, viscosity and rigid state of the last evaluation, the kind, the State fields); the
/// rates, volume, ids, phase, body and key, which do not change or are computed anew, stay.
std::size_t refreshWidth(const ParticleSet& ps);
void packRefresh(const ParticleSet& ps, std::size_t i, std::vector<double>& out);
void unpackRefresh(ParticleSet& ps, std::size_t i, const double* record);

}  // namespace sedsph
