// assembleChains: regular boundary edges -> polylines, offset outward by dr/2 (docs/extract.md).
#include <algorithm>
#include <cmath>

#include "curve.hpp"

namespace sedsph::extract {
namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

struct Normal {
  double x = 0.0, z = 0.0;
};

/// Outward unit normal of a -> b (interior on the left).
Normal outward(const BoundaryEdge& e, const std::vector<double>& px, const std::vector<double>& pz) {
  const double dx = px[e.b] - px[e.a], dz = pz[e.b] - pz[e.a];
  const double len = std::hypot(dx, dz);
  return len > 0.0 ? Normal{dz / len, -dx / len} : Normal{};
}

/// One chain as a sequence of edge ids, following successors from `first` until none is left.
std::vector<std::uint32_t> walk(std::uint32_t first, const std::vector<BoundaryEdge>& edges,
                                const std::vector<std::uint32_t>& outBegin, std::vector<bool>& used) {
  std::vector<std::uint32_t> chain;
  for (std::uint32_t e = first; e != kNone;) {
    used[e] = true;
    chain.push_back(e);
    const std::uint32_t v = edges[e].b;
    e = kNone;
    for (std::uint32_t k = outBegin[v]; k < outBegin[v + 1]; ++k)
      if (!used[k]) {
        e = k;
        break;
      }
  }
  return chain;
}

/// Moves `end` by `length` further along the direction from `next` to `end`.
void extendEnd(Point2& end, const Point2& next, double length) {
  const double dx = end.x - next.x, dz = end.z - next.z, len = std::hypot(dx, dz);
  if (len <= 0.0) return;
  end.x += length * dx / len;
  end.z += length * dz / len;
}

Polyline offsetChain(const std::vector<std::uint32_t>& chain, const std::vector<BoundaryEdge>& edges,
                     const std::vector<double>& px, const std::vector<double>& pz, double offset) {
  const bool closed = edges[chain.back()].b == edges[chain.front()].a;
  const std::size_t m = chain.size();
  Polyline line;
  for (std::size_t k = 0; k <= m; ++k) {   // vertex k sits between edges k-1 and k
    Normal n;
    const auto add = [&](std::size_t e) {
      const Normal u = outward(edges[chain[e]], px, pz);
      n.x += u.x;
      n.z += u.z;
    };
    if (k > 0) add(k - 1);
    else if (closed) add(m - 1);
    if (k < m) add(k);
    else if (closed) add(0);
    const double len = std::hypot(n.x, n.z);
    const std::uint32_t v = k < m ? edges[chain[k]].a : edges[chain[m - 1]].b;
    const double s = len > 0.0 ? offset / len : 0.0;
    line.push_back({px[v] + s * n.x, pz[v] + s * n.z});
  }
  if (!closed && line.size() >= 2) {   // an open end meets a wall or another phase: the material goes on dr/2
    extendEnd(line[0], line[1], offset);
    extendEnd(line[line.size() - 1], line[line.size() - 2], offset);
  }
  std::reverse(line.begin(), line.end());   // material on the right: a top surface runs towards +x
  return line;
}

}  // namespace

std::vector<Polyline> assembleChains(const std::vector<BoundaryEdge>& input, const std::vector<double>& px,
                                     const std::vector<double>& pz, double offset) {
  std::vector<BoundaryEdge> edges = input;
  std::stable_sort(edges.begin(), edges.end(), [](const auto& p, const auto& q) { return p.a < q.a; });
  std::vector<std::uint32_t> outBegin(px.size() + 1, 0), inCount(px.size(), 0);
  for (const auto& e : edges) {
    ++outBegin[e.a + 1];
    ++inCount[e.b];
  }
  for (std::size_t v = 0; v < px.size(); ++v) outBegin[v + 1] += outBegin[v];

  std::vector<bool> used(edges.size(), false);
  std::vector<Polyline> chains;
  for (int pass = 0; pass < 2; ++pass)   // open chains first (start without an incoming edge), then cycles
    for (std::uint32_t e = 0; e < edges.size(); ++e)
      if (!used[e] && (pass == 1 || inCount[edges[e].a] == 0))
        chains.push_back(offsetChain(walk(e, edges, outBegin, used), edges, px, pz, offset));
  std::sort(chains.begin(), chains.end(), [](const Polyline& p, const Polyline& q) {
    return std::pair(p.front().x, p.front().z) < std::pair(q.front().x, q.front().z);
  });
  return chains;
}

}  // namespace sedsph::extract
