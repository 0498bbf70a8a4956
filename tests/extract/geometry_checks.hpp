#pragma once
// Distances between a recovered curve and the true boundary of a synthetic shape, for the tests.
#include <functional>
#include <vector>

#include "curve.hpp"

namespace sedsph::extract::test {

/// The true curve z = f(x) on [x0, x1] as a polyline, sampled every `step` m.
Polyline sampleGraph(const std::function<double(double)>& f, double x0, double x1, double step);
/// Distance from p to the polyline `truth`, m.
double distanceTo(const Polyline& truth, Point2 p);
/// Largest distance to `truth` over the vertices of `chains` whose x lies in [x0, x1], m (0 if none).
double maxDistance(const std::vector<Polyline>& chains, const Polyline& truth, double x0, double x1);
/// Vertices of `chains` with x in [x0, x1]. Count.
std::size_t verticesIn(const std::vector<Polyline>& chains, double x0, double x1);

}  // namespace sedsph::extract::test
