#pragma once
// The single-valued upper envelope z(x) = max z over every polyline segment that spans x, on a uniform
// grid x_j = j dx (multiples of dx, so runs and measurements share grid points). Where a front overturns
// the polyline is multi-valued and the envelope keeps its top; where no segment spans x it is NaN.
#include <span>
#include <vector>

#include "curve.hpp"

namespace sedsph::extract {

struct Envelope {
  double dx = 0.0;            // m
  long firstIndex = 0;        // x_0 = firstIndex * dx
  std::vector<double> z;      // m; NaN where no segment spans x_j
  double x(std::size_t j) const { return static_cast<double>(firstIndex + static_cast<long>(j)) * dx; }
};

/// The envelope of `lines` on the multiples of dx within their x range.
Envelope makeEnvelope(const std::vector<Polyline>& lines, double dx);
/// max z of `lines` at each of the sorted abscissae `xs` (NaN where none spans).
std::vector<double> sampleEnvelope(const std::vector<Polyline>& lines, std::span<const double> xs);
/// True when some x is spanned by segments of the lines more than once (the line overturns).
bool isMultiValued(const Polyline& line);

}  // namespace sedsph::extract
