#include "run/failure_report.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "io/vtu_writer.hpp"

namespace sedsph {

void writeOffenders(const std::string& path, const Simulation& sim, const WatchdogFailure& f, double t) {
  std::vector<std::size_t> subset = f.particles;
  const Neighbours& nb = sim.neighbours();
  for (std::size_t i : f.particles)
    if (i < nb.end.size())
      for (std::uint32_t k = nb.begin[i]; k < nb.end[i]; ++k) subset.push_back(nb.j[k]);
  std::sort(subset.begin(), subset.end());
  subset.erase(std::unique(subset.begin(), subset.end()), subset.end());
  const Scene& s = sim.scene();
  FrameInfo info{t, s.dr, s.h(), s.caseName, &sim.phases(), sim.outputFieldNames(), true, 1};
  if (!subset.empty()) writeVtu(path, sim.particles(), info, subset);
}

std::string replaySentence(bool replayed, const std::string& culprit, double tStart) {
  std::ostringstream os;
  if (!replayed)
    os << "the particles changed after the step (the inflow or outflow, or on several ranks the ghosts chosen "
          "again), so its first evaluation cannot be replayed to name an effect.\n";
  else if (!culprit.empty())
    os << "replaying the step's first evaluation from t = " << tStart << " s: effect '" << culprit
       << "' is the first to produce a non-finite value.\n";
  else
    os << "replaying the step's first evaluation from t = " << tStart
       << " s: every effect gives finite values, so the instability grew within the step (check the time-step "
          "limits and the effect parameters).\n";
  return os.str();
}

}  // namespace sedsph
