#pragma once
// Synthetic particle sets of known shape and run directories in the contract format
// (docs/output-format.md), so that extract is tested end to end as a user runs it.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "frame.hpp"

namespace sedsph::extract::test {

/// A frame with no particles yet, phases "water" and "sediment" (indices kWater, kSediment).
inline constexpr int kWater = 0;
inline constexpr int kSediment = 1;
Frame emptyFrame(double dr, double time);

void addParticle(Frame& f, double x, double z, int phase, ParticleKind kind = ParticleKind::Fluid);

/// Lattice points ((i + 1/2) dr, (k + 1/2) dr) in [x0, x1] x [z0, z1] for which inside(x, z) holds,
/// each moved by a uniform random offset in [-jitter, jitter] dr per axis (mt19937, fixed seed).
void fillLattice(Frame& f, double x0, double x1, double z0, double z1, int phase,
                 const std::function<bool(double, double)>& inside, double jitter = 0.0, std::uint32_t seed = 1);

/// Columns at x_i = x0 + (i + 1/2) dr, each filled downward from top(x_i) - dr/2 to above zBottom:
/// the boundary-conforming layout of a settled bed, whose top particles lie dr/2 below the surface.
void fillColumns(Frame& f, double x0, double x1, double zBottom, int phase, const std::function<double(double)>& top);

/// Three rows of wall particles (one wall, two dummy) below z = 0 over [x0, x1] (paper sec 6).
void addFloor(Frame& f, double x0, double x1);

struct SummaryFields {
  std::string status = "complete";
  double wallSeconds = 1.5;
  long steps = 100;
  int threads = 1;
  int ranks = 0;              // MPI ranks; 0: no "ranks" in the summary (one written before it had them)
  std::string events = "";   // JSON members, e.g. "\"overtopping_start\": 0.5"
};

/// The parallel form of `frame` (docs/output-format.md): pieces STEM_k.vtu holding, in order, `sizes[k]`
/// of its particles (a size may be 0; the sizes sum to frame.size()), each with the frame's field data,
/// and `pvtu` listing them. Returns the piece files.
std::vector<std::filesystem::path> writePieces(const Frame& frame, const std::vector<std::size_t>& sizes,
                                               const std::filesystem::path& pvtu);

/// RUN/frames/frame_NNNNNN.vtu, RUN/particles.pvd and RUN/summary.json for these frames. With `pieceShares`,
/// each frame is written in the parallel form instead, frame_NNNNNN.pvtu listed in the .pvd: piece k holds
/// that share of its particles (the last piece what is left).
void writeRun(const std::filesystem::path& dir, const std::vector<Frame>& frames, const SummaryFields& summary = {},
              const std::vector<double>& pieceShares = {});

/// A fresh empty directory under the system temp directory, named after the running test.
std::filesystem::path freshDirectory(const std::string& name);

}  // namespace sedsph::extract::test
