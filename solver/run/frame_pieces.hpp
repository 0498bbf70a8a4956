#pragma once
// A frame of a run on several ranks written in pieces (docs/output-format.md, "Parallel frames"): every
// rank writes its own particles as frames/frame_N_rR.vtu, then rank 0, once every piece is whole, the
// frames/frame_N.pvtu that lists them, which the .pvd then lists.
#include <string>

#include "engine/simulation.hpp"
#include "io/vtu_writer.hpp"
#include "parallel/comm.hpp"

namespace sedsph {

/// Collective. `name`: the .pvtu, relative to the run directory `dir` (frames/frame_N.pvtu). Throws
/// IoError on every rank if a piece or the .pvtu could not be written.
void writeFramePieces(const std::string& dir, const std::string& name, const Simulation& sim, const FrameInfo& info,
                      const Comm& comm);

}  // namespace sedsph
