#include "run_case.hpp"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace sedsph::test {

namespace fs = std::filesystem;

std::string source(const std::string& relative) { return std::string(SEDSPH_SOURCE_DIR) + "/" + relative; }

std::string scratchDir(const std::string& name) {
  const fs::path dir = fs::path(SEDSPH_TEST_SCRATCH) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string variant(const std::string& dir, const std::string& name, const std::string& base,
                    const std::string& overrides) {
  return writeFile(dir, name, "base = \"" + base + "\"\n" + overrides);
}

Result solve(const std::vector<std::string>& args) {
  std::string cmd = std::string(SPH_SOLVE_EXE);
  for (const auto& a : args) cmd += " '" + a + "'";
  return runCommand(cmd);
}

Result runCommand(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + cmd);
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

namespace {

/// Starts sph-solve with these arguments, its stdout and stderr into a pipe (returned in `readEnd`);
/// `inChild` runs in the child before the exec.
pid_t spawnSolve(const std::vector<std::string>& args, int& readEnd, void (*inChild)(long), long childArg) {
  int out[2];
  if (pipe(out) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {  // the child: set up, redirect, exec
    if (inChild) inChild(childArg);
    dup2(out[1], STDOUT_FILENO);
    dup2(out[1], STDERR_FILENO);
    close(out[0]);
    close(out[1]);
    std::vector<std::string> argv{SPH_SOLVE_EXE};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> raw;
    for (auto& a : argv) raw.push_back(a.data());
    raw.push_back(nullptr);
    execv(raw[0], raw.data());
    _exit(127);
  }
  close(out[1]);
  readEnd = out[0];
  return pid;
}

/// The child's output to its end and its exit code.
Result collect(pid_t pid, int readEnd) {
  Result r;
  char buf[4096];
  for (ssize_t n; (n = read(readEnd, buf, sizeof buf)) > 0;) r.output.append(buf, static_cast<std::size_t>(n));
  close(readEnd);
  int status = 0;
  waitpid(pid, &status, 0);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

void limitFileSize(long maxFileBytes) {
  const rlimit limit{static_cast<rlim_t>(maxFileBytes), static_cast<rlim_t>(maxFileBytes)};
  setrlimit(RLIMIT_FSIZE, &limit);
  signal(SIGXFSZ, SIG_IGN);
}

/// The stop signals as a user's terminal has them: a background job of a script starts with SIGINT ignored,
/// which sph-solve keeps (run/stop_request.hpp).
void defaultStopSignals(long) {
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) signal(s, SIG_DFL);
}

}  // namespace

Result solveWithFileSizeLimit(const std::vector<std::string>& args, long maxFileBytes) {
  int readEnd = -1;
  const pid_t pid = spawnSolve(args, readEnd, limitFileSize, maxFileBytes);
  return collect(pid, readEnd);
}

Result solveSignalled(const std::vector<std::string>& args, const std::function<bool()>& ready, int signalNumber,
                      double timeoutSeconds) {
  int readEnd = -1;
  const pid_t pid = spawnSolve(args, readEnd, defaultStopSignals, 0);
  const auto start = std::chrono::steady_clock::now();
  // The run must be quiet (--quiet): a child that filled the pipe while nobody reads it would wait forever.
  while (!ready() && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < timeoutSeconds)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, signalNumber);
  return collect(pid, readEnd);
}

Frame readFrame(const std::string& path) {
  if (!fs::exists(path)) throw std::runtime_error("no frame " + path);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  Frame f;
  const vtkIdType n = g->GetNumberOfPoints();
  vtkPointData* pd = g->GetPointData();
  auto column = [&](const char* name, int comp) {
    std::vector<double> out;
    vtkDataArray* a = pd->GetArray(name);
    if (!a) return out;
    out.resize(static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = a->GetComponent(i, comp);
    return out;
  };
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    g->GetPoint(i, p);
    f.x.push_back(p[0]);
    f.z.push_back(p[2]);
  }
  f.vx = column("velocity", 0);
  f.vz = column("velocity", 2);
  f.p = column("pressure", 0);
  f.rho = column("density", 0);
  for (double v : column("id", 0)) f.id.push_back(static_cast<long>(v));
  for (double v : column("kind", 0)) f.kind.push_back(static_cast<int>(v));
  for (double v : column("phase", 0)) f.phase.push_back(static_cast<int>(v));
  for (double v : column("free_surface", 0)) f.surface.push_back(static_cast<int>(v));
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a) {
    const std::string name = pd->GetArrayName(a);
    f.extra[name] = column(name.c_str(), 0);
  }
  vtkFieldData* fd = g->GetFieldData();
  if (auto* t = fd->GetArray("TimeValue")) f.time = t->GetComponent(0, 0);
  if (auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("phase_names")))
    for (vtkIdType k = 0; k < names->GetNumberOfValues(); ++k) f.phaseNames.push_back(names->GetValue(k));
  return f;
}

std::vector<std::string> framesOf(const std::string& runDir) {
  const std::string pvd = readText(runDir + "/particles.pvd");
  std::vector<std::string> out;
  const std::regex file("file=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), file); it != std::sregex_iterator(); ++it)
    out.push_back(runDir + "/" + (*it)[1].str());
  return out;
}

double largestDistance(const Frame& a, const Frame& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    worst = std::max(worst, std::hypot(a.x[i] - b.x[i], a.z[i] - b.z[i]));
  return worst;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace sedsph::test
