#pragma once
// Test support: write scene variants, run sph-solve as a user does, read frames back through VTK.
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace sedsph::test {

/// Absolute path of a file in the source tree, e.g. source("cases/hydrostatic_tank/scene.toml").
std::string source(const std::string& relative);
/// A fresh, empty directory under the build tree's test area.
std::string scratchDir(const std::string& name);
/// Writes `text` to dir/name and returns the path.
std::string writeFile(const std::string& dir, const std::string& name, const std::string& text);
/// A variant scene: `base = "<absolute base>"` followed by `overrides` (TOML).
std::string variant(const std::string& dir, const std::string& name, const std::string& base,
                    const std::string& overrides);

struct Result {
  int exitCode = -1;
  std::string output;  // stdout and stderr
};
/// Runs a shell command; its stdout and stderr, and its exit code.
Result runCommand(const std::string& command);
/// Runs the sph-solve executable with these arguments (quiet unless `verbose`).
Result solve(const std::vector<std::string>& args);
/// Runs sph-solve with no file larger than `maxFileBytes` (RLIMIT_FSIZE, SIGXFSZ ignored): writes past the
/// limit fail with EFBIG, as on a full disk.
Result solveWithFileSizeLimit(const std::vector<std::string>& args, long maxFileBytes);
/// Runs sph-solve (with --quiet among the arguments) and sends it `signalNumber` once `ready()` holds (polled
/// every 20 ms) or after the timeout; its output and exit code.
Result solveSignalled(const std::vector<std::string>& args, const std::function<bool()>& ready, int signalNumber,
                      double timeoutSeconds = 300.0);

/// One frame read with vtkXMLUnstructuredGridReader.
struct Frame {
  double time = 0.0;
  std::vector<double> x, z, vx, vz, p, rho;
  std::vector<long> id;
  std::vector<int> kind, phase, surface;
  std::vector<std::string> phaseNames;
  std::map<std::string, std::vector<double>> extra;  // other point arrays, first component
  std::size_t size() const { return x.size(); }
};
Frame readFrame(const std::string& path);
/// Largest distance between the positions of particle i in two frames of the same particles, m.
double largestDistance(const Frame& a, const Frame& b);
/// Paths of the frames a run's particles.pvd lists, in order.
std::vector<std::string> framesOf(const std::string& runDir);
std::string readText(const std::string& path);

}  // namespace sedsph::test
