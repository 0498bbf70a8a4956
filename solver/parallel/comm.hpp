#pragma once
// The ranks of a distributed run (MPI, docs/parallel.md) behind a small interface: collective reductions
// and byte exchanges. Built without MPI, or run as one process, it is one rank and every call is the
// identity, so the single-process program pays nothing for it.
#include <cstdint>
#include <string>
#include <vector>

namespace sedsph {

class Comm {
 public:
  /// The run's ranks (MPI_COMM_WORLD once MpiSession has started MPI; else one rank).
  static Comm& world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool distributed() const { return size_ > 1; }
  bool root() const { return rank_ == 0; }

  double minimum(double v) const;
  double maximum(double v) const;
  /// Element-wise, in place, over all ranks.
  void minimum(std::vector<double>& v) const;
  void maximum(std::vector<double>& v) const;
  void sum(std::vector<long>& v) const;
  long sum(long v) const;
  bool any(bool v) const;
  /// The lowest rank whose value is v == true, or -1.
  int firstRankWith(bool v) const;
  /// Every rank's `mine`, in rank order (all ranks receive all).
  std::vector<long> allGather(long mine) const;
  std::vector<double> allGather(double mine) const;
  /// Rank `from`'s string, on every rank.
  std::string broadcast(const std::string& s, int from) const;
  /// Sends sendTo[q] to rank q (every rank calls it with size() entries); received[q] is what rank q sent
  /// here (its storage is reused from call to call: a refresh every evaluation allocates nothing).
  void exchange(const std::vector<std::vector<double>>& sendTo, std::vector<std::vector<double>>& received) const;
  std::vector<std::vector<double>> exchange(const std::vector<std::vector<double>>& sendTo) const {
    std::vector<std::vector<double>> received;
    exchange(sendTo, received);
    return received;
  }
  /// Rank 0 receives every rank's buffer in rank order (its own first); the others get an empty list.
  std::vector<std::vector<double>> gather(const std::vector<double>& mine) const;
  void barrier() const;
  /// Ends every rank's process with `code` (a rank that cannot go on while the others wait for it).
  [[noreturn]] void abort(int code) const;

 private:
  friend class MpiSession;
  int rank_ = 0, size_ = 1;
};

/// Starts MPI for the life of main() when the program was built with it (a no-op otherwise). Without MPI,
/// a launch by mpirun with more than one process is refused here: each process would run the whole scene
/// into the same directory. Returns false (message printed) when the run must not go on.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  bool ok() const { return ok_; }
  /// Whether this build can run on several ranks.
  static bool built();

 private:
  bool ok_ = true, started_ = false;
};

}  // namespace sedsph
