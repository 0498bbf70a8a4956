#include "parallel/comm.hpp"

#include <cstdlib>
#include <iostream>

#ifdef SEDSPH_HAVE_MPI
#include <mpi.h>
#endif

namespace sedsph {

namespace {
/// Whether a launcher (mpirun, mpiexec, srun) started this process: each sets its rank in the environment.
[[maybe_unused]] bool launchedByMpi() {
  for (const char* var : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(var) != nullptr) return true;
  return false;
}
/// How many processes the launcher says it started (0 when it does not say).
[[maybe_unused]] int launchedProcesses() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_NTASKS"})
    if (const char* v = std::getenv(var); v != nullptr && std::atoi(v) > 0) return std::atoi(v);
  return 0;
}
}  // namespace

Comm& Comm::world() {
  static Comm comm;
  return comm;
}

#ifdef SEDSPH_HAVE_MPI

namespace {
void allreduce(void* data, int count, MPI_Datatype type, MPI_Op op) {
  MPI_Allreduce(MPI_IN_PLACE, data, count, type, op, MPI_COMM_WORLD);
}
}  // namespace

double Comm::minimum(double v) const {
  if (distributed()) allreduce(&v, 1, MPI_DOUBLE, MPI_MIN);
  return v;
}
double Comm::maximum(double v) const {
  if (distributed()) allreduce(&v, 1, MPI_DOUBLE, MPI_MAX);
  return v;
}
void Comm::minimum(std::vector<double>& v) const {
  if (distributed()) allreduce(v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MIN);
}
void Comm::maximum(std::vector<double>& v) const {
  if (distributed()) allreduce(v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MAX);
}
void Comm::sum(std::vector<long>& v) const {
  if (distributed()) allreduce(v.data(), static_cast<int>(v.size()), MPI_LONG, MPI_SUM);
}
long Comm::sum(long v) const {
  if (distributed()) allreduce(&v, 1, MPI_LONG, MPI_SUM);
  return v;
}
bool Comm::any(bool v) const {
  int flag = v ? 1 : 0;
  if (distributed()) allreduce(&flag, 1, MPI_INT, MPI_MAX);
  return flag != 0;
}
int Comm::firstRankWith(bool v) const {
  int r = v ? rank_ : size_;
  if (distributed()) allreduce(&r, 1, MPI_INT, MPI_MIN);
  return r < size_ ? r : -1;
}
std::vector<long> Comm::allGather(long mine) const {
  std::vector<long> all(static_cast<std::size_t>(size_), mine);
  if (distributed()) MPI_Allgather(&mine, 1, MPI_LONG, all.data(), 1, MPI_LONG, MPI_COMM_WORLD);
  return all;
}
std::vector<double> Comm::allGather(double mine) const {
  std::vector<double> all(static_cast<std::size_t>(size_), mine);
  if (distributed()) MPI_Allgather(&mine, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, MPI_COMM_WORLD);
  return all;
}
std::string Comm::broadcast(const std::string& s, int from) const {
  if (!distributed()) return s;
  long length = static_cast<long>(s.size());
  MPI_Bcast(&length, 1, MPI_LONG, from, MPI_COMM_WORLD);
  std::string out = rank_ == from ? s : std::string(static_cast<std::size_t>(length), '\0');
  MPI_Bcast(out.data(), static_cast<int>(length), MPI_CHAR, from, MPI_COMM_WORLD);
  return out;
}
void Comm::exchange(const std::vector<std::vector<double>>& sendTo, std::vector<std::vector<double>>& received) const {
  received.resize(static_cast<std::size_t>(size_));
  if (!distributed()) {
    received[0] = sendTo[0];
    return;
  }
  std::vector<long> sendCount(static_cast<std::size_t>(size_)), recvCount(sendCount.size());
  for (int q = 0; q < size_; ++q) sendCount[static_cast<std::size_t>(q)] = static_cast<long>(sendTo[static_cast<std::size_t>(q)].size());
  MPI_Alltoall(sendCount.data(), 1, MPI_LONG, recvCount.data(), 1, MPI_LONG, MPI_COMM_WORLD);
  std::vector<MPI_Request> requests;
  requests.reserve(2 * static_cast<std::size_t>(size_));
  for (int q = 0; q < size_; ++q) {
    const auto k = static_cast<std::size_t>(q);
    received[k].resize(static_cast<std::size_t>(recvCount[k]));
    if (recvCount[k] == 0 || q == rank_) continue;
    MPI_Request r;
    MPI_Irecv(received[k].data(), static_cast<int>(recvCount[k]), MPI_DOUBLE, q, 0, MPI_COMM_WORLD, &r);
    requests.push_back(r);
  }
  for (int q = 0; q < size_; ++q) {
    const auto k = static_cast<std::size_t>(q);
    if (sendCount[k] == 0 || q == rank_) continue;
    MPI_Request r;
    MPI_Isend(sendTo[k].data(), static_cast<int>(sendCount[k]), MPI_DOUBLE, q, 0, MPI_COMM_WORLD, &r);
    requests.push_back(r);
  }
  received[static_cast<std::size_t>(rank_)] = sendTo[static_cast<std::size_t>(rank_)];
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}
std::vector<std::vector<double>> Comm::gather(const std::vector<double>& mine) const {
  std::vector<std::vector<double>> out;
  if (!distributed()) {
    out.push_back(mine);
    return out;
  }
  const std::vector<long> counts = allGather(static_cast<long>(mine.size()));
  if (rank_ != 0) {
    if (!mine.empty()) MPI_Send(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, 0, 1, MPI_COMM_WORLD);
    return out;
  }
  out.resize(static_cast<std::size_t>(size_));
  out[0] = mine;
  for (int q = 1; q < size_; ++q) {
    auto& buf = out[static_cast<std::size_t>(q)];
    buf.resize(static_cast<std::size_t>(counts[static_cast<std::size_t>(q)]));
    if (!buf.empty())
      MPI_Recv(buf.data(), static_cast<int>(buf.size()), MPI_DOUBLE, q, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  }
  return out;
}
void Comm::barrier() const {
  if (distributed()) MPI_Barrier(MPI_COMM_WORLD);
}
void Comm::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

bool MpiSession::built() { return true; }

MpiSession::MpiSession(int& argc, char**& argv) {
  // A program not started by a launcher is one rank and never starts MPI: a singleton MPI_Init would start
  // a daemon and shared-memory files for nothing (and fail under a file-size limit, as on a full disk).
  if (!launchedByMpi()) return;
  int provided = 0;
  // OpenMP threads run inside each rank; only the main thread calls MPI.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  started_ = true;
  Comm& c = Comm::world();
  MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &c.size_);
}

MpiSession::~MpiSession() {
  if (started_) MPI_Finalize();
}

#else  // one rank: every collective is the identity

double Comm::minimum(double v) const { return v; }
double Comm::maximum(double v) const { return v; }
void Comm::minimum(std::vector<double>&) const {}
void Comm::maximum(std::vector<double>&) const {}
void Comm::sum(std::vector<long>&) const {}
long Comm::sum(long v) const { return v; }
bool Comm::any(bool v) const { return v; }
int Comm::firstRankWith(bool v) const { return v ? 0 : -1; }
std::vector<long> Comm::allGather(long mine) const { return {mine}; }
std::vector<double> Comm::allGather(double mine) const { return {mine}; }
std::string Comm::broadcast(const std::string& s, int) const { return s; }
void Comm::exchange(const std::vector<std::vector<double>>& sendTo, std::vector<std::vector<double>>& received) const {
  received = sendTo;
}
std::vector<std::vector<double>> Comm::gather(const std::vector<double>& mine) const { return {mine}; }
void Comm::barrier() const {}
void Comm::abort(int code) const { std::exit(code); }

bool MpiSession::built() { return false; }

MpiSession::MpiSession(int&, char**&) {
  if (const int n = launchedProcesses(); launchedByMpi() && n > 1) {
    std::cerr << "sph-solve: started as one of " << n << " MPI processes, but this build has no MPI (CMake did not "
                 "find it: install libopenmpi-dev, e.g. with ./setup.sh build, and rebuild); run it without mpirun\n";
    ok_ = false;
  }
}

MpiSession::~MpiSession() = default;

#endif

}  // namespace sedsph
