// The fast alpha complex (Delaunay faces classified by squared circumradius) has exactly the REGULAR
// edges of CGAL::Alpha_shape_2 in REGULARIZED mode, and its components are the connected pieces.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>

#include <CGAL/Alpha_shape_2.h>
#include <CGAL/Alpha_shape_face_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "alpha_complex.hpp"
#include "curve.hpp"

namespace sedsph::extract::test {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Alpha_shape_vertex_base_2<K, CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>>;
using Fb = CGAL::Alpha_shape_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using AlphaShape = CGAL::Alpha_shape_2<CGAL::Delaunay_triangulation_2<K, Tds>>;

constexpr double kDr = 0.01;            // m
/// Disorder of the sample, per axis, in dr: stronger than SPH at rest, so that faces of every size occur.
constexpr double kJitterDr = 0.3;
constexpr std::uint32_t kSeed = 7;

using EdgeSet = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

EdgeSet referenceRegularEdges(const std::vector<double>& x, const std::vector<double>& z, double alpha) {
  std::vector<std::pair<K::Point_2, std::uint32_t>> pts;
  for (std::uint32_t i = 0; i < x.size(); ++i) pts.push_back({K::Point_2(x[i], z[i]), i});
  AlphaShape shape(pts.begin(), pts.end(), alpha, AlphaShape::REGULARIZED);
  EdgeSet edges;
  for (auto e = shape.alpha_shape_edges_begin(); e != shape.alpha_shape_edges_end(); ++e) {
    if (shape.classify(*e) != AlphaShape::REGULAR) continue;
    const auto a = e->first->vertex(AlphaShape::ccw(e->second))->info();
    const auto b = e->first->vertex(AlphaShape::cw(e->second))->info();
    edges.push_back(std::minmax(a, b));
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

/// A jittered lattice slab with a sine top and a round hole, plus a detached blob: all face sizes occur.
void sample(std::vector<double>& x, std::vector<double>& z) {
  std::mt19937 rng(kSeed);
  const auto jitter = [&] { return kJitterDr * kDr * (2.0 * rng() / 4294967295.0 - 1.0); };
  for (int i = 0; i < 80; ++i)
    for (int k = 0; k < 30; ++k) {
      const double px = (i + 0.5) * kDr, pz = (k + 0.5) * kDr;
      const bool hole = std::hypot(px - 0.4, pz - 0.12) < 0.05;
      if (!hole && pz < 0.25 + 0.03 * std::sin(px * 20.0)) {
        x.push_back(px + jitter());
        z.push_back(pz + jitter());
      }
    }
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 5; ++k) {
      x.push_back(0.3 + i * kDr + jitter());
      z.push_back(0.45 + k * kDr + jitter());
    }
}

TEST(AlphaComplex, RegularEdgesEqualCgalAlphaShape2) {
  std::vector<double> x, z;
  sample(x, z);
  for (const double k : {1.0, kDefaultAlphaK, 2.5}) {   // below, at and above the default K
    const double alpha = (k * kDr) * (k * kDr);
    const AlphaComplex fast = alphaComplex(x, z, alpha);
    EdgeSet mine;
    for (const auto& e : fast.edges) mine.push_back(std::minmax(e.a, e.b));
    std::sort(mine.begin(), mine.end());
    const EdgeSet reference = referenceRegularEdges(x, z, alpha);
    EXPECT_GT(reference.size(), 100u) << "K = " << k;
    EXPECT_EQ(mine, reference) << "K = " << k;
  }
}

TEST(AlphaComplex, ComponentsAndOrientation) {
  std::vector<double> x, z;
  sample(x, z);
  const AlphaComplex c = alphaComplex(x, z, (kDefaultAlphaK * kDr) * (kDefaultAlphaK * kDr));
  ASSERT_EQ(c.componentSize.size(), 2u);   // the slab and the blob
  EXPECT_EQ(c.componentSize[1], 30u);
  EXPECT_EQ(c.componentSize[0] + c.componentSize[1], x.size());
  // Interior on the left: the signed area enclosed by all boundary edges is positive
  // (outer boundaries counter-clockwise, the hole clockwise, so the sum is the material's area).
  double twiceArea = 0.0;
  for (const auto& e : c.edges) twiceArea += x[e.a] * z[e.b] - x[e.b] * z[e.a];
  EXPECT_GT(twiceArea, 0.0);
}

}  // namespace
}  // namespace sedsph::extract::test
