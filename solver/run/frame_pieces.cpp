#include "run/frame_pieces.hpp"

#include <cstdio>
#include <filesystem>
#include <vector>

#include "run/collective_io.hpp"

namespace sedsph {

namespace {
/// frame_N_rR.vtu, the piece of rank R of the frame whose .pvtu is frame_N.pvtu.
std::string pieceName(const std::string& pvtu, int rank) {
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "_r%d.vtu", rank);
  return std::filesystem::path(pvtu).stem().string() + suffix;
}
}  // namespace

void writeFramePieces(const std::string& dir, const std::string& name, const Simulation& sim, const FrameInfo& info,
                      const Comm& comm) {
  const ParticleSet& ps = sim.particles();
  std::vector<std::size_t> own;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!ps.isGhost(i)) own.push_back(i);
  const std::filesystem::path frames = std::filesystem::path(dir + "/" + name).parent_path();
  std::string declaration;
  onEveryRank(comm, [&] {
    declaration = writeVtuPiece((frames / pieceName(name, comm.rank())).string(), ps, info, own);
  });
  onEveryRank(comm, [&] {
    if (!comm.root()) return;
    std::vector<std::string> pieces;
    for (int r = 0; r < comm.size(); ++r) pieces.push_back(pieceName(name, r));
    writePvtu(dir + "/" + name, declaration, pieces);
  });
}

}  // namespace sedsph
