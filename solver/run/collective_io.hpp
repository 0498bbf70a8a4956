#pragma once
// Output written by every rank of a distributed run (docs/parallel.md): a failure on any rank (a full disk)
// stops every rank together, with the lowest failing rank's message. One rank: the write as it is.
#include <exception>
#include <string>

#include "durable_file.hpp"
#include "parallel/comm.hpp"

namespace sedsph {

/// Runs `write` on this rank; then, on several ranks, throws IoError on every rank if it failed on any.
template <class F>
void onEveryRank(const Comm& comm, F&& write) {
  if (!comm.distributed()) return write();
  std::string error;
  try {
    write();
  } catch (const std::exception& e) {
    error = "rank " + std::to_string(comm.rank()) + ": " + (std::string(e.what()).empty() ? "output failed" : e.what());
  }
  const int failed = comm.firstRankWith(!error.empty());
  if (failed >= 0) throw IoError(comm.broadcast(error, failed));
}

}  // namespace sedsph
