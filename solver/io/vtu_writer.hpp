#pragma once
// VTU particle frames (docs/output-format.md): appended raw binary, zlib, particles in id order,
// made in memory and written by io/durable_file (checked, flushed, verified, then renamed).
#include <string>
#include <vector>

#include "core/particle_set.hpp"
#include "core/phase.hpp"
#include "durable_file.hpp"

namespace sedsph {

struct FrameInfo {
  double time = 0.0;  // s
  double dr = 0.0, h = 0.0;
  std::string caseName;
  const PhaseTable* phases = nullptr;
  std::vector<std::string> fields;
  bool float64 = false;
  int compressionLevel = 1;
};

/// Writes all particles, or only `subset` (indices) when it is not empty. Throws IoError.
void writeVtu(const std::string& path, const ParticleSet& ps, const FrameInfo& info,
              const std::vector<std::size_t>& subset = {});

/// One piece of a frame written in pieces (docs/output-format.md, "Parallel frames"): the particles `subset`
/// (none is a piece too), by id. Returns the declaration of its points and point arrays for the .pvtu.
std::string writeVtuPiece(const std::string& path, const ParticleSet& ps, const FrameInfo& info,
                          const std::vector<std::size_t>& subset);
/// The .pvtu that lists `pieces` (names relative to its directory), declared as writeVtuPiece returned.
void writePvtu(const std::string& path, const std::string& declaration, const std::vector<std::string>& pieces);

}  // namespace sedsph
