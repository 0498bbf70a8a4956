#pragma once
// One frame of a run (docs/output-format.md), as far as extract needs it: positions, phase and kind of
// every particle and the frame's field data. Read through VTK's XML readers, from a VTU file or from a
// .pvtu and its pieces (the parallel form); no solver code involved.
#include <filesystem>
#include <string>
#include <vector>

namespace sedsph::extract {

/// Values of the point array `kind` (docs/output-format.md, field data `kind_names`).
enum class ParticleKind : int { Fluid = 0, Wall = 1, Dummy = 2, Buffer = 3 };
/// Value of the point array `phase` for wall, dummy and gate particles.
inline constexpr int kNoPhase = -1;

struct Frame {
  std::filesystem::path file;
  double time = 0.0;   // field data TimeValue, s
  double dr = 0.0;     // field data dr (initial particle spacing), m
  std::vector<std::string> phaseNames;
  std::vector<double> x, z;   // particle centres, m (z up)
  std::vector<int> phase;     // index into phaseNames, kNoPhase for boundaries
  std::vector<int> kind;      // ParticleKind values

  std::size_t size() const { return x.size(); }
  bool isFluid(std::size_t i) const { return kind[i] == static_cast<int>(ParticleKind::Fluid) && phase[i] >= 0; }
  /// Index of the phase called `name`; throws naming the file and the phases it has.
  int phaseIndex(const std::string& name) const;
};

/// Reads a frame: a `.pvtu` file with its pieces (points in the order it lists them, field data from the
/// pieces), any other file as VTU. Throws ExtractError when the file or one of its pieces is missing or
/// unreadable, or the frame lacks `phase`, `phase_names` or `dr`. A missing `kind` array means every
/// particle with a phase is fluid.
Frame readFrame(const std::filesystem::path& file);

/// Writes a frame in the contract format (float32 points, zlib, appended raw): used by the test fixtures
/// and extract-bench so that they read back through readFrame exactly as a solver run would be read.
void writeFrame(const Frame& frame, const std::filesystem::path& file);

}  // namespace sedsph::extract
