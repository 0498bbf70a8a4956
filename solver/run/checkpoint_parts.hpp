#pragma once
// Checkpoints of a run on several ranks written in parts (docs/output-format.md, "Checkpoints"): every rank
// writes its own particles in the single-rank format (checkpoint/ckpt_S.rRRRR.part), then rank 0, once every
// part is whole, the manifest checkpoint/ckpt_S.bin: the rank count and, per part, its file, size, checksum
// and the order keys of its particles. A checkpoint without its manifest is not listed, so the newest one
// listed is always whole. It is read on any rank count, or on one: the parts merged into one rank's state.
#include <string>
#include <vector>

#include "parallel/comm.hpp"
#include "run/checkpoint.hpp"

namespace sedsph {

/// Whether `path` is a manifest (else a single-rank checkpoint, or not a checkpoint).
bool isCheckpointManifest(const std::string& path);
/// The ranks that wrote the manifest `path` (0 when it is none or cannot be read).
long checkpointRanks(const std::string& path);
/// Collective: this rank's part, then rank 0's manifest `path` (ckpt_S.bin). Throws IoError on every rank
/// if any rank's part or the manifest could not be written (the checkpoints before stay as they were).
void writeCheckpointParts(const std::string& path, Simulation& sim, const RunState& state, const Comm& comm);
/// Every part, checked against the manifest's size and checksum, merged into `sim` in the order of one
/// rank; the run state is part 0's. Throws std::runtime_error naming the part if one is missing or damaged.
RunState readCheckpointParts(const std::string& path, Simulation& sim);
/// Removes a checkpoint: the file and, for a manifest, its parts.
void removeCheckpoint(const std::string& path);

}  // namespace sedsph
