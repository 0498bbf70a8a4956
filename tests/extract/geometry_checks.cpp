// Distances for the curve tests; see geometry_checks.hpp.
#include "geometry_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sedsph::extract::test {

Polyline sampleGraph(const std::function<double(double)>& f, double x0, double x1, double step) {
  Polyline line;
  const long n = std::lround((x1 - x0) / step);
  for (long i = 0; i <= n; ++i) {
    const double x = x0 + (x1 - x0) * static_cast<double>(i) / static_cast<double>(n);
    line.push_back({x, f(x)});
  }
  return line;
}

double distanceTo(const Polyline& truth, Point2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < truth.size(); ++k) {
    const Point2 a = truth[k - 1], b = truth[k];
    const double ux = b.x - a.x, uz = b.z - a.z, len2 = ux * ux + uz * uz;
    const double s = len2 > 0.0 ? std::clamp(((p.x - a.x) * ux + (p.z - a.z) * uz) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(a.x + s * ux - p.x, a.z + s * uz - p.z));
  }
  return best;
}

double maxDistance(const std::vector<Polyline>& chains, const Polyline& truth, double x0, double x1) {
  double worst = 0.0;
  for (const auto& c : chains)
    for (const auto& p : c)
      if (p.x >= x0 && p.x <= x1) worst = std::max(worst, distanceTo(truth, p));
  return worst;
}

std::size_t verticesIn(const std::vector<Polyline>& chains, double x0, double x1) {
  std::size_t n = 0;
  for (const auto& c : chains)
    for (const auto& p : c) n += (p.x >= x0 && p.x <= x1) ? 1 : 0;
  return n;
}

}  // namespace sedsph::extract::test
