// Synthetic particle sets and run directories; see synthetic.hpp.
#include "synthetic.hpp"

#include <cmath>
#include <fstream>
#include <random>

namespace sedsph::extract::test {
namespace {

/// Rows of boundary particles below the floor: one wall row and two dummy rows (paper sec 6). Count.
constexpr int kFloorRows = 3;

/// Uniform in [-1, 1] from raw mt19937 output (the standard distributions are not portable).
double symmetricUnit(std::mt19937& rng) { return 2.0 * (static_cast<double>(rng()) / 4294967295.0) - 1.0; }

/// The elements [begin, begin + n) of v.
template <class T>
std::vector<T> slice(const std::vector<T>& v, std::size_t begin, std::size_t n) {
  const auto first = v.begin() + static_cast<std::ptrdiff_t>(begin);
  return {first, first + static_cast<std::ptrdiff_t>(n)};
}

/// Piece k holds shares[k] of n particles, the last piece what is left.
std::vector<std::size_t> pieceSizes(std::size_t n, const std::vector<double>& shares) {
  std::vector<std::size_t> sizes;
  std::size_t left = n;
  for (std::size_t k = 0; k + 1 < shares.size(); ++k)
    left -= sizes.emplace_back(static_cast<std::size_t>(shares[k] * static_cast<double>(n)));
  sizes.push_back(left);
  return sizes;
}

}  // namespace

Frame emptyFrame(double dr, double time) {
  Frame f;
  f.dr = dr;
  f.time = time;
  f.phaseNames = {"water", "sediment"};
  return f;
}

void addParticle(Frame& f, double x, double z, int phase, ParticleKind kind) {
  f.x.push_back(x);
  f.z.push_back(z);
  f.phase.push_back(kind == ParticleKind::Fluid ? phase : kNoPhase);
  f.kind.push_back(static_cast<int>(kind));
}

void fillLattice(Frame& f, double x0, double x1, double z0, double z1, int phase,
                 const std::function<bool(double, double)>& inside, double jitter, std::uint32_t seed) {
  std::mt19937 rng(seed);
  const long ni = std::lround((x1 - x0) / f.dr), nk = std::lround((z1 - z0) / f.dr);
  for (long k = 0; k < nk; ++k)
    for (long i = 0; i < ni; ++i) {
      const double x = x0 + (static_cast<double>(i) + 0.5) * f.dr, z = z0 + (static_cast<double>(k) + 0.5) * f.dr;
      const double jx = jitter * f.dr * symmetricUnit(rng), jz = jitter * f.dr * symmetricUnit(rng);
      if (inside(x, z)) addParticle(f, x + jx, z + jz, phase);
    }
}

void fillColumns(Frame& f, double x0, double x1, double zBottom, int phase, const std::function<double(double)>& top) {
  const long ni = std::lround((x1 - x0) / f.dr);
  for (long i = 0; i < ni; ++i) {
    const double x = x0 + (static_cast<double>(i) + 0.5) * f.dr;
    for (double z = top(x) - 0.5 * f.dr; z > zBottom; z -= f.dr) addParticle(f, x, z, phase);
  }
}

void addFloor(Frame& f, double x0, double x1) {
  const long ni = std::lround((x1 - x0) / f.dr);
  for (int row = 0; row < kFloorRows; ++row)
    for (long i = 0; i < ni; ++i)
      addParticle(f, x0 + (static_cast<double>(i) + 0.5) * f.dr, -(row + 0.5) * f.dr, kNoPhase,
                  row == 0 ? ParticleKind::Wall : ParticleKind::Dummy);
}

std::vector<std::filesystem::path> writePieces(const Frame& frame, const std::vector<std::size_t>& sizes,
                                               const std::filesystem::path& pvtu) {
  std::vector<std::filesystem::path> files;
  std::ofstream out(pvtu);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "<PUnstructuredGrid GhostLevel=\"0\">\n<PPointData>\n"   // the arrays and types writeFrame writes
      << "  <PDataArray type=\"Int32\" Name=\"phase\"/>\n  <PDataArray type=\"Int32\" Name=\"kind\"/>\n</PPointData>\n"
      << "<PPoints><PDataArray type=\"Float32\" NumberOfComponents=\"3\"/></PPoints>\n";
  std::size_t begin = 0;
  for (const std::size_t n : sizes) {
    Frame piece = frame;
    piece.x = slice(frame.x, begin, n);
    piece.z = slice(frame.z, begin, n);
    piece.phase = slice(frame.phase, begin, n);
    piece.kind = slice(frame.kind, begin, n);
    begin += n;
    files.push_back(pvtu.parent_path() / (pvtu.stem().string() + "_" + std::to_string(files.size()) + ".vtu"));
    writeFrame(piece, files.back());
    out << "<Piece Source=\"" << files.back().filename().string() << "\"/>\n";
  }
  out << "</PUnstructuredGrid>\n</VTKFile>\n";
  return files;
}

void writeRun(const std::filesystem::path& dir, const std::vector<Frame>& frames, const SummaryFields& s,
              const std::vector<double>& pieceShares) {
  std::filesystem::create_directories(dir / "frames");
  std::ofstream pvd(dir / "particles.pvd");
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (std::size_t k = 0; k < frames.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, pieceShares.empty() ? "frame_%06zu.vtu" : "frame_%06zu.pvtu", k);
    if (pieceShares.empty())
      writeFrame(frames[k], dir / "frames" / name);
    else
      writePieces(frames[k], pieceSizes(frames[k].size(), pieceShares), dir / "frames" / name);
    pvd << "  <DataSet timestep=\"" << frames[k].time << "\" group=\"\" part=\"0\" file=\"frames/" << name << "\"/>\n";
  }
  pvd << "</Collection>\n</VTKFile>\n";
  const Frame& last = frames.back();
  std::ofstream summary(dir / "summary.json");
  summary << "{\n  \"status\": \"" << s.status << "\", \"case\": \"synthetic\", \"dr\": " << last.dr
          << ", \"threads\": " << s.threads << (s.ranks > 0 ? ", \"ranks\": " + std::to_string(s.ranks) : "")
          << ", \"steps\": " << s.steps << ", \"time_end\": " << last.time
          << ", \"wall_seconds\": " << s.wallSeconds << ",\n  \"particles\": {\"total\": " << last.size()
          << "}, \"frames\": " << frames.size() << ",\n  \"events\": {" << s.events << "}\n}\n";
}

std::filesystem::path freshDirectory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sedsph-extract-test-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace sedsph::extract::test
