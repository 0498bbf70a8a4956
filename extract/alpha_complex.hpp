#pragma once
// The regularised alpha complex of a 2D point set (Edelsbrunner, Kirkpatrick & Seidel 1983), the
// Delaunay faces whose squared circumradius is <= alpha, with its regular boundary edges and its
// connected components. This is the only translation unit that includes CGAL.
//
// For one fixed alpha, classifying the faces of a plain Delaunay_triangulation_2 by squared circumradius
// gives exactly the REGULAR edges of CGAL::Alpha_shape_2 in REGULARIZED mode (a face is INTERIOR iff
// its squared radius <= alpha, an edge is REGULAR iff one incident face is interior and the other not),
// 2-8 times faster because the alpha spectrum is never built (docs/extract.md; tested against
// Alpha_shape_2 in tests/extract/alpha_complex_test.cpp).
#include <cstdint>
#include <span>
#include <vector>

namespace sedsph::extract {

/// A regular boundary edge between input points a and b, oriented so that the interior (the alpha
/// complex) lies on the left of a -> b: the outward normal is (dz, -dx) / |d| for d = b - a.
struct BoundaryEdge {
  std::uint32_t a = 0, b = 0;
};

struct AlphaComplex {
  std::vector<BoundaryEdge> edges;            // sorted by (a, b)
  std::vector<std::int32_t> component;        // per input point; -1 when in no interior face
  std::vector<std::uint32_t> componentSize;   // points per component; ids ordered by smallest point index
};

/// `alphaSquared` is the squared radius of the alpha disk, m^2.
AlphaComplex alphaComplex(std::span<const double> x, std::span<const double> z, double alphaSquared);

}  // namespace sedsph::extract
