// alphaComplex: Delaunay triangulation (CGAL, exact predicates) classified by squared circumradius.
#include "alpha_complex.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

namespace sedsph::extract {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel>;
using FaceBase = CGAL::Triangulation_face_base_with_info_2<bool, Kernel>;   // info: in the alpha complex
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;

/// Union-find with path halving over point indices.
struct DisjointSets {
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<std::uint32_t> parent;
};

}  // namespace

AlphaComplex alphaComplex(std::span<const double> x, std::span<const double> z, double alphaSquared) {
  const std::size_t n = x.size();
  std::vector<std::pair<Kernel::Point_2, std::uint32_t>> points(n);
  for (std::size_t i = 0; i < n; ++i) points[i] = {Kernel::Point_2(x[i], z[i]), static_cast<std::uint32_t>(i)};
  Delaunay dt;
  dt.insert(points.begin(), points.end());   // spatially sorted insertion; duplicates are merged

  AlphaComplex out;
  out.component.assign(n, -1);
  std::vector<bool> inFace(n, false);
  DisjointSets sets(n);
  for (auto f = dt.all_faces_begin(); f != dt.all_faces_end(); ++f) {
    f->info() = !dt.is_infinite(f) && CGAL::squared_radius(f->vertex(0)->point(), f->vertex(1)->point(),
                                                           f->vertex(2)->point()) <= alphaSquared;
    if (!f->info()) continue;
    for (int i = 0; i < 3; ++i) inFace[f->vertex(i)->info()] = true;
    sets.unite(f->vertex(0)->info(), f->vertex(1)->info());
    sets.unite(f->vertex(0)->info(), f->vertex(2)->info());
  }
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    if (!f->info()) continue;
    for (int i = 0; i < 3; ++i)
      if (!f->neighbor(i)->info())
        out.edges.push_back({f->vertex(Delaunay::ccw(i))->info(), f->vertex(Delaunay::cw(i))->info()});
  }
  std::sort(out.edges.begin(), out.edges.end(),
            [](const BoundaryEdge& p, const BoundaryEdge& q) { return std::pair(p.a, p.b) < std::pair(q.a, q.b); });

  std::vector<std::int32_t> idOfRoot(n, -1);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!inFace[i]) continue;
    const std::uint32_t root = sets.find(i);
    if (idOfRoot[root] < 0) {
      idOfRoot[root] = static_cast<std::int32_t>(out.componentSize.size());
      out.componentSize.push_back(0);
    }
    out.component[i] = idOfRoot[root];
    ++out.componentSize[static_cast<std::size_t>(idOfRoot[root])];
  }
  return out;
}

}  // namespace sedsph::extract
