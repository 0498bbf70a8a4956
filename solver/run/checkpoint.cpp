#include "run/checkpoint.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "durable_file.hpp"
#include "run/checkpoint_parts.hpp"

namespace sedsph {

namespace {

constexpr char kMagic[8] = {'S', 'E', 'D', 'S', 'P', 'H', 'C', 'K'};
/// Format version: 7 holds each phase's largest speed so far; 6 names the phases in the order of their
/// indices; 5 holds the values recorded with each frame and the cost spent so far (effect, neighbour
/// search), and no free-surface array (it is free_surface's field); versions 2 (frames without values, cost
/// anew), 4, 5 and 6 are still read.
constexpr std::uint32_t kVersion = 7;
constexpr std::uint32_t kVersionWithoutSpeed = 6;
constexpr std::uint32_t kVersionWithoutPhaseNames = 5;
constexpr std::uint32_t kVersionWithoutSurface = 4;
constexpr std::uint32_t kVersionWithoutCost = 2;
constexpr char kEnd[4] = {'E', 'N', 'D', '!'};
/// Phases a checkpoint can name: a particle's phase is one byte.
constexpr std::uint64_t kMaxPhases = 256;

class Out {
 public:
  explicit Out(std::ostream& os) : os_(os) {}
  template <class T>
  void pod(const T& v) { os_.write(reinterpret_cast<const char*>(&v), sizeof(T)); }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    os_.write(s.data(), static_cast<std::streamsize>(s.size()));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod<std::uint64_t>(v.size());
    os_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  }

 private:
  std::ostream& os_;
};

std::string phaseNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return "[" + out + "]";
}

/// Where a restart's scene numbers the phases differently: the scene file's tables decide the order, and a
/// run directory's scene.toml lists them alphabetically, so the same scene can number them otherwise.
[[noreturn]] void failPhaseOrder(const std::string& path, const std::string& found, const Scene& scene) {
  std::vector<std::string> names;
  for (const auto& p : scene.phases) names.push_back(p.name);
  throw SceneError(path + ": the run numbered its phases " + found + ", this scene file numbers them " +
                   phaseNames(names) + " (the order of the [phases.*] tables; a run directory's scene.toml "
                   "lists them alphabetically): restart with the scene file the run was started with "
                   "(\"scene\" in its summary.json)");
}

void checkPhaseOrder(const std::string& path, const std::vector<std::string>& stored, const Scene& scene) {
  bool same = stored.size() == scene.phases.size();
  for (std::size_t k = 0; same && k < stored.size(); ++k) same = stored[k] == scene.phases[k].name;
  if (!same) failPhaseOrder(path, phaseNames(stored), scene);
}

/// A checkpoint without the phase names: the phases are taken as numbered alike if each phase's fluid
/// particles have, for the most part, densities within its bound about its own rho0 (two phases swapped
/// by a scene that numbers them otherwise show up here unless their densities are alike).
void checkPhaseDensities(const std::string& path, const ParticleSet& ps, const PhaseTable& phases, const Scene& scene) {
  std::vector<std::size_t> count(phases.size(), 0), off(phases.size(), 0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!ps.isFluid(i) || ps.phase[i] >= phases.size()) continue;
    ++count[ps.phase[i]];
    off[ps.phase[i]] += phases[ps.phase[i]].outOfBound(ps.rho[i]);
  }
  for (std::size_t k = 0; k < phases.size(); ++k)
    if (2 * off[k] > count[k]) failPhaseOrder(path, "otherwise (most '" + scene.phases[k].name + "' particles " +
                                                        "have another phase's density)", scene);
}

class In {
 public:
  /// `size`: bytes in the file; no length prefix may claim more than what is left of them.
  In(std::istream& is, std::string path, std::uint64_t size) : is_(is), path_(std::move(path)), size_(size) {}
  template <class T>
  T pod() {
    T v{};
    is_.read(reinterpret_cast<char*>(&v), sizeof(T));
    check();
    return v;
  }
  std::string str() {
    const auto n = pod<std::uint64_t>();
    if (n > left()) fail("string length " + std::to_string(n) + " beyond the end of the file");
    std::string s(n, '\0');
    is_.read(s.data(), static_cast<std::streamsize>(n));
    check();
    return s;
  }
  /// The length prefix of the next array, without consuming it.
  std::size_t peekLength() {
    const auto at = is_.tellg();
    const auto n = pod<std::uint64_t>();
    is_.seekg(at);
    if (n > left()) fail("array length " + std::to_string(n) + " beyond the end of the file");
    return static_cast<std::size_t>(n);
  }
  template <class T>
  void vec(std::vector<T>& v, std::size_t expected) {
    const auto n = pod<std::uint64_t>();
    if (n != expected) fail("array length " + std::to_string(n) + ", expected " + std::to_string(expected));
    if (n > left() / sizeof(T)) fail("array of " + std::to_string(n) + " beyond the end of the file");
    v.resize(n);
    is_.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
    check();
  }
  [[noreturn]] void fail(const std::string& why) const { throw std::runtime_error(path_ + ": damaged checkpoint (" + why + ")"); }

 private:
  void check() const {
    if (!is_) fail("truncated");
  }
  std::uint64_t left() const {
    const auto at = static_cast<std::uint64_t>(is_.tellg());
    return at <= size_ ? size_ - at : 0;
  }
  std::istream& is_;
  std::string path_;
  std::uint64_t size_;
};

}  // namespace

void writeCheckpoint(const std::string& path, const Simulation& sim, const RunState& st) {
  writeFileAtomically(path, checkpointBytes(sim, st));
}

std::string checkpointBytes(const Simulation& sim, const RunState& st) {
  std::ostringstream os(std::ios::binary);
  {
    Out o(os);
    os.write(kMagic, sizeof kMagic);
    o.pod(kVersion);
    o.str(sim.scene().root.dump());
    o.pod<std::uint64_t>(sim.scene().phases.size());
    for (const auto& phase : sim.scene().phases) o.str(phase.name);
    o.pod(st.time);
    o.pod(st.step);
    o.pod(st.frame);
    o.pod(st.nextOutput);
    o.pod(st.wallSeconds);
    o.pod<std::uint64_t>(st.limiterCounts.size());
    for (const auto& [k, v] : st.limiterCounts) {
      o.str(k);
      o.pod(v);
    }
    o.pod<std::uint64_t>(st.frames.size());
    for (const auto& e : st.frames) {
      o.pod(e.time);
      o.str(e.file);
    }
    o.pod<std::uint64_t>(st.frameValues.size());
    for (const auto& values : st.frameValues) {
      o.pod<std::uint64_t>(values.size());
      for (const auto& [k, v] : values) {
        o.str(k);
        o.pod(v);
      }
    }
    o.vec(st.rhoRatioMin);
    o.vec(st.rhoRatioMax);
    o.vec(st.massStart);
    o.vec(st.speedMax);
    const ParticleSet& ps = sim.particles();
    o.pod<std::uint64_t>(ps.size());
    for (const auto* v : {&ps.x, &ps.z, &ps.vx, &ps.vz, &ps.rho, &ps.m, &ps.p, &ps.mu}) o.vec(*v);
    for (const auto* v : {&ps.phase, &ps.body, &ps.rigid}) o.vec(*v);
    o.vec(ps.kind);
    o.vec(ps.id);
    o.vec(ps.freeIds);
    o.pod(ps.nextId);
    o.pod<std::uint64_t>(ps.extra.fields().size());
    for (const auto& f : ps.extra.fields()) {
      o.str(f.name);
      o.vec(f.values);
    }
    o.pod<std::uint64_t>(sim.effects().size());
    for (const auto& e : sim.effects()) {
      std::ostringstream blob;
      e->save(blob);
      o.str(std::string(e->name()));
      o.str(blob.str());
    }
    o.pod<std::uint64_t>(st.effectSeconds.size());
    for (const auto& t : st.effectSeconds) {
      o.str(t.name);
      o.pod(t.seconds);
    }
    o.pod(st.neighbourSeconds);
    o.pod(st.neighbourBuilds);
    os.write(kEnd, sizeof kEnd);
  }
  return os.str();
}

RunState readCheckpoint(const std::string& path, Simulation& sim) {
  if (isCheckpointManifest(path)) return readCheckpointParts(path, sim);
  std::ifstream is(path, std::ios::binary | std::ios::ate);
  if (!is) throw std::runtime_error(path + ": cannot open checkpoint");
  const auto size = static_cast<std::uint64_t>(is.tellg());
  is.seekg(0);
  In in(is, path, size);
  char magic[sizeof kMagic];
  is.read(magic, sizeof magic);
  if (!is || std::memcmp(magic, kMagic, sizeof kMagic) != 0) in.fail("not a sedsph checkpoint");
  const auto version = in.pod<std::uint32_t>();
  if (version != kVersion && version != kVersionWithoutSpeed && version != kVersionWithoutPhaseNames &&
      version != kVersionWithoutSurface && version != kVersionWithoutCost)
    in.fail("written by another version");
  if (in.str() != sim.scene().root.dump())
    throw SceneError(path + ": the scene has changed since this checkpoint was written; restart needs the "
                     "same scene (use --end to run further)");
  if (version > kVersionWithoutPhaseNames) {
    const auto count = in.pod<std::uint64_t>();
    if (count > kMaxPhases) in.fail(std::to_string(count) + " phases");
    std::vector<std::string> names(count);
    for (auto& name : names) name = in.str();
    checkPhaseOrder(path, names, sim.scene());
  }
  RunState st;
  st.time = in.pod<double>();
  st.step = in.pod<long>();
  st.frame = in.pod<long>();
  st.nextOutput = in.pod<double>();
  st.wallSeconds = in.pod<double>();
  for (auto n = in.pod<std::uint64_t>(); n > 0; --n) {
    std::string k = in.str();
    st.limiterCounts[k] = in.pod<long>();
  }
  for (auto n = in.pod<std::uint64_t>(); n > 0; --n) {
    const double t = in.pod<double>();
    st.frames.push_back({t, in.str()});
  }
  if (version != kVersionWithoutCost)
    for (auto n = in.pod<std::uint64_t>(); n > 0; --n) {
      auto& values = st.frameValues.emplace_back();
      for (auto m = in.pod<std::uint64_t>(); m > 0; --m) {
        std::string k = in.str();
        values.emplace_back(std::move(k), in.pod<double>());
      }
    }
  st.frameValues.resize(st.frames.size());  // frames of a version 2 checkpoint: no values
  const std::size_t nPhases = sim.phases().size();
  in.vec(st.rhoRatioMin, nPhases);
  in.vec(st.rhoRatioMax, nPhases);
  in.vec(st.massStart, nPhases);
  if (version > kVersionWithoutSpeed)
    in.vec(st.speedMax, nPhases);
  else
    st.speedMax.assign(nPhases, 0.0);  // not recorded: the largest speed counts from the restart
  ParticleSet& ps = sim.particles();
  const auto n = in.pod<std::uint64_t>();
  ps.resize(n);
  for (auto* v : {&ps.x, &ps.z, &ps.vx, &ps.vz, &ps.rho, &ps.m, &ps.p, &ps.mu}) in.vec(*v, n);
  for (auto* v : {&ps.phase, &ps.body, &ps.rigid}) in.vec(*v, n);
  if (version <= kVersionWithoutPhaseNames) checkPhaseDensities(path, ps, sim.phases(), sim.scene());
  if (version <= kVersionWithoutSurface) {  // the free-surface flag was a particle array; now free_surface's field
    std::vector<std::uint8_t> surface;
    in.vec(surface, n);
  }
  in.vec(ps.kind, n);
  in.vec(ps.id, n);
  ps.freeIds.resize(in.peekLength());
  in.vec(ps.freeIds, ps.freeIds.size());
  ps.nextId = in.pod<std::uint32_t>();
  for (auto nf = in.pod<std::uint64_t>(); nf > 0; --nf) {
    const std::string name = in.str();
    std::vector<double>* f = ps.extra.find(name);
    if (!f) in.fail("field '" + name + "' that no effect of this scene declares");
    in.vec(*f, n);
  }
  const auto ne = in.pod<std::uint64_t>();
  if (ne != sim.effects().size()) in.fail("different effect list");
  for (const auto& e : sim.effects()) {
    if (in.str() != e->name()) in.fail("different effect list");
    std::istringstream blob(in.str());
    e->load(blob);
  }
  if (version != kVersionWithoutCost) {
    for (auto nt = in.pod<std::uint64_t>(); nt > 0; --nt) {
      EffectTiming t;
      t.name = in.str();
      t.seconds = in.pod<double>();
      st.effectSeconds.push_back(std::move(t));
    }
    st.neighbourSeconds = in.pod<double>();
    st.neighbourBuilds = in.pod<long>();
  }
  char end[sizeof kEnd];
  is.read(end, sizeof end);
  if (!is || std::memcmp(end, kEnd, sizeof kEnd) != 0) in.fail("missing end marker");
  return st;
}

std::vector<std::string> checkpointsNewestFirst(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<std::string> all;
  if (!fs::is_directory(dir, ec)) return all;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("ckpt_", 0) == 0 && e.path().extension() == ".bin") all.push_back(e.path().string());
  }
  std::sort(all.rbegin(), all.rend());  // the step number is zero-padded: names sort by step
  return all;
}

RunState readNewestCheckpoint(const std::string& runDir, Simulation& sim, std::string& path,
                              std::vector<std::string>& damaged) {
  // Each read overwrites every restored array and effect state, so a damaged file leaves nothing behind.
  for (const auto& candidate : checkpointsNewestFirst(runDir + "/checkpoint")) {
    try {
      RunState st = readCheckpoint(candidate, sim);
      path = candidate;
      return st;
    } catch (const SceneError&) {
      throw;
    } catch (const std::runtime_error& e) {
      damaged.push_back(e.what());
    }
  }
  throw std::runtime_error(runDir + ": no complete checkpoint to restart from" +
                           (damaged.empty() ? std::string() : " (" + damaged.front() + ")"));
}

}  // namespace sedsph
