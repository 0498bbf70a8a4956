#pragma once
// VTU particle frames (docs/output-format.md): appended raw binary, zlib, particles in id order,
// written to NAME.tmp and renamed when complete.
#include <string>
#include <vector>

#include "core/particle_set.hpp"
#include "core/phase.hpp"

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

/// Writes all particles, or only `subset` (indices) when it is not empty.
void writeVtu(const std::string& path, const ParticleSet& ps, const FrameInfo& info,
              const std::vector<std::size_t>& subset = {});

/// Renames `tmp` to `path` atomically (same directory); throws std::runtime_error on failure.
void commitFile(const std::string& tmp, const std::string& path);
/// Writes text to `path` through a temporary file and a rename.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace sedsph
