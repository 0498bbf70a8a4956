#include "run/checkpoint_parts.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "durable_file.hpp"
#include "parallel/particle_records.hpp"
#include "run/collective_io.hpp"

namespace sedsph {

namespace fs = std::filesystem;

namespace {

constexpr char kManifestMagic[8] = {'S', 'E', 'D', 'S', 'P', 'H', 'M', 'F'};
constexpr std::uint32_t kManifestVersion = 1;
constexpr char kManifestEnd[4] = {'E', 'N', 'D', '!'};
/// Ranks a manifest can list (a damaged count reads as a damaged manifest, not as an allocation).
constexpr std::uint64_t kMaxRanks = 1u << 20;

/// FNV-1a, 64 bits: the parts' checksum (a part cut short or overwritten is told from a whole one).
std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string partName(const std::string& manifest, int rank) {
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, ".r%04d.part", rank);
  return fs::path(manifest).stem().string() + suffix;
}

std::string readBytes(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  if (!is) throw std::runtime_error(path + ": cannot open");
  std::ostringstream os;
  os << is.rdbuf();
  return os.str();
}

struct Part {
  std::string file;
  std::uint64_t size = 0, checksum = 0;
  std::vector<std::uint64_t> keys;
};

/// Reads a manifest's bytes, each read bounded by what is left.
class ManifestReader {
 public:
  ManifestReader(const std::string& path, const std::string& bytes) : path_(path), bytes_(bytes) {}
  template <class T>
  T pod() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string str() {
    const auto n = pod<std::uint64_t>();
    need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  void expect(const char* marker, std::size_t n, const char* what) {
    need(n);
    if (std::memcmp(bytes_.data() + at_, marker, n) != 0) fail(what);
    at_ += n;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error(path_ + ": damaged checkpoint manifest (" + why + ")");
  }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) fail("truncated");
  }
  std::string path_, bytes_;
  std::size_t at_ = 0;
};

std::vector<Part> readManifest(const std::string& path) {
  const std::string bytes = readBytes(path);
  ManifestReader in(path, bytes);
  in.expect(kManifestMagic, sizeof kManifestMagic, "not a manifest");
  if (in.pod<std::uint32_t>() != kManifestVersion) in.fail("written by another version");
  const auto ranks = in.pod<std::uint64_t>();
  if (ranks == 0 || ranks > kMaxRanks) in.fail(std::to_string(ranks) + " ranks");
  std::vector<Part> parts(ranks);
  for (Part& p : parts) {
    p.file = in.str();
    if (p.file.empty() || p.file.find('/') != std::string::npos) in.fail("part name '" + p.file + "'");
    p.size = in.pod<std::uint64_t>();
    p.checksum = in.pod<std::uint64_t>();
    const auto n = in.pod<std::uint64_t>();
    if (n > p.size) in.fail("more keys than the part has bytes");
    p.keys.resize(n);
    for (auto& k : p.keys) k = in.pod<std::uint64_t>();
  }
  in.expect(kManifestEnd, sizeof kManifestEnd, "missing end marker");
  return parts;
}

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

}  // namespace

bool isCheckpointManifest(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  char magic[sizeof kManifestMagic];
  return is.read(magic, sizeof magic) && std::memcmp(magic, kManifestMagic, sizeof magic) == 0;
}

long checkpointRanks(const std::string& path) {
  try {
    return isCheckpointManifest(path) ? static_cast<long>(readManifest(path).size()) : 0;
  } catch (const std::runtime_error&) {
    return 0;
  }
}

void writeCheckpointParts(const std::string& path, Simulation& sim, const RunState& state, const Comm& comm) {
  const Decomposition* d = sim.decomposition();
  if (!d) throw std::logic_error("checkpoint parts: the run is not distributed");
  ParticleSet mine;
  std::vector<std::uint64_t> keys;
  d->owned(sim.particles(), mine, keys);
  sim.swapParticles(mine);  // the part holds this rank's own particles, in the single-rank format
  std::string bytes;
  try {
    bytes = checkpointBytes(sim, state);
  } catch (...) {
    sim.swapParticles(mine);
    throw;
  }
  sim.swapParticles(mine);
  const fs::path dir = fs::path(path).parent_path();
  const std::string file = partName(path, comm.rank());
  onEveryRank(comm, [&] { writeFileAtomically((dir / file).string(), bytes); });
  // Rank 0 lists the parts once all are whole: size and checksum (two 32-bit halves travel exactly as
  // doubles, as do the keys, below 2^53), then the keys.
  const std::uint64_t sum = fnv1a(bytes);
  std::vector<double> record{static_cast<double>(bytes.size()), static_cast<double>(sum >> 32),
                             static_cast<double>(sum & 0xffffffffu)};
  for (const std::uint64_t k : keys) record.push_back(static_cast<double>(k));
  const std::vector<std::vector<double>> all = comm.gather(record);
  onEveryRank(comm, [&] {
    if (!comm.root()) return;
    std::string manifest(kManifestMagic, sizeof kManifestMagic);
    put(manifest, kManifestVersion);
    put(manifest, static_cast<std::uint64_t>(all.size()));
    for (std::size_t r = 0; r < all.size(); ++r) {
      const std::string name = partName(path, static_cast<int>(r));
      put(manifest, static_cast<std::uint64_t>(name.size()));
      manifest += name;
      const auto& a = all[r];
      put(manifest, static_cast<std::uint64_t>(a[0]));
      put(manifest, (static_cast<std::uint64_t>(a[1]) << 32) | static_cast<std::uint64_t>(a[2]));
      put(manifest, static_cast<std::uint64_t>(a.size() - 3));
      for (std::size_t k = 3; k < a.size(); ++k) put(manifest, static_cast<std::uint64_t>(a[k]));
    }
    manifest.append(kManifestEnd, sizeof kManifestEnd);
    writeFileAtomically(path, manifest);
  });
}

RunState readCheckpointParts(const std::string& path, Simulation& sim) {
  const std::vector<Part> parts = readManifest(path);
  const fs::path dir = fs::path(path).parent_path();
  std::vector<double> records;
  std::vector<std::uint64_t> keys;
  RunState state;
  ParticleSet& ps = sim.particles();
  // Part 0 last: its run state (the frame list, rank 0's) and its effect states are the ones kept.
  for (std::size_t r = parts.size(); r-- > 0;) {
    const Part& p = parts[r];
    const std::string file = (dir / p.file).string();
    const std::string bytes = readBytes(file);
    if (bytes.size() != p.size || fnv1a(bytes) != p.checksum)
      throw std::runtime_error(path + ": damaged checkpoint (its part " + file + " has " + std::to_string(bytes.size()) +
                               " bytes" + (bytes.size() == p.size ? " that differ from those" : "") + ", the manifest " +
                               "lists " + std::to_string(p.size) + ")");
    state = readCheckpoint(file, sim);
    if (ps.size() != p.keys.size())
      throw std::runtime_error(path + ": damaged checkpoint (part " + file + " holds " + std::to_string(ps.size()) +
                               " particles, the manifest " + std::to_string(p.keys.size()) + " keys)");
    for (std::size_t i = 0; i < ps.size(); ++i) packRecord(ps, i, p.keys[i], records);
    keys.insert(keys.end(), p.keys.begin(), p.keys.end());
  }
  ParticleSet whole;
  whole.extra = ps.extra;
  whole.freeIds = ps.freeIds;
  whole.nextId = ps.nextId;
  whole.resize(keys.size());
  const std::size_t width = recordWidth(ps);
  for (std::size_t i = 0; i < keys.size(); ++i) unpackRecord(whole, i, records.data() + i * width);
  std::vector<std::uint32_t> order(keys.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
  for (std::size_t k = 0; k < order.size(); ++k)
    if (keys[order[k]] != k) throw std::runtime_error(path + ": damaged checkpoint (the parts' order keys are not 0..n-1)");
  whole.permute(order);
  sim.swapParticles(whole);
  return state;
}

void removeCheckpoint(const std::string& path) {
  std::vector<std::string> parts;
  if (isCheckpointManifest(path)) {
    const std::string stem = fs::path(path).stem().string() + ".r";
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(fs::path(path).parent_path(), ec))
      if (const std::string n = e.path().filename().string(); n.rfind(stem, 0) == 0 && e.path().extension() == ".part")
        parts.push_back(e.path().string());
  }
  std::error_code ec;
  if (!fs::remove(path, ec) && ec) throw IoError("cannot remove the old checkpoint " + path + ": " + ec.message());
  for (const auto& p : parts)
    if (!fs::remove(p, ec) && ec) throw IoError("cannot remove the old checkpoint part " + p + ": " + ec.message());
}

}  // namespace sedsph
