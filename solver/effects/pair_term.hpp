#pragma once
// Force terms that are one sum over each fluid particle's pairs, and the loop that sums any number of
// them in one pass (the pair arrays and the neighbours' fields are then read once for all of them).
// Each term lives in its effect's header (effects/pressure_gradient.hpp, ...) and in the one list of
// effects/pair_terms.hpp. With the scene's pair_loops = "fused" (the default) Simulation sums all the
// scene's terms in one pass (effects/pair_pass.cpp); with "per_effect", each in a pass of its own; both
// finish the terms in the list's order, so they add the same numbers in the same order. A term provides
//   struct Row                               the accumulators of one particle's row
//   Row row(i) const                         a fluid particle's row begins
//   void pair(Row&, const Pair&) const       one listed neighbour
//   void finish(i, const Row&) const         adds the row's sums to particle i's rates
//   static constexpr bool kMomentum          it adds to the acceleration (not the density rate)
// and prepare(StepContext&), which binds it to the current arrays before every pass. A frozen grain
// (rigid::kFrozen) stays where it stands whatever its acceleration (integrate/predictor_corrector.cpp), so
// its row sums only the density-rate terms; the momentum terms leave its acceleration at zero.
#include <cstddef>
#include <cstdint>
#include <tuple>

#include "core/neighbours.hpp"
#include "core/particle_set.hpp"
#include "effects/effect.hpp"
#include "effects/pair_terms.hpp"

namespace sedsph {

/// One listed pair of the row of particle i.
struct Pair {
  std::uint32_t j;
  double rx, rz;  // r_i - r_j, m
  double f;       // grad_i W_ij = f r_ij, 1/m^4
  double fv;      // f / (|r_ij|^2 + 0.01 h^2), 1/m^6
};

/// One row of sumPairs: every term, or with DensityOnly the terms that are not momentum terms.
template <bool DensityOnly, class... Term>
inline void sumRow(const ParticleSet& ps, const Neighbours& nb, std::size_t row, const Term&... terms) {
  std::tuple<typename Term::Row...> rows{terms.row(row)...};
  const double xi = ps.x[row], zi = ps.z[row];
  const std::uint32_t kEnd = nb.end[row];
  for (std::uint32_t k = nb.begin[row]; k < kEnd; ++k) {
    const std::uint32_t j = nb.j[k];
    const double rx = nb.rx(xi, ps.x[j]), rz = zi - ps.z[j], f = nb.f[k];
    const Pair q{j, rx, rz, f, nb.viscousFactor(f, rx * rx + rz * rz)};
    std::apply([&](auto&... r) {
      ([&] { if constexpr (!DensityOnly || !Term::kMomentum) terms.pair(r, q); }(), ...);
    }, rows);
  }
  std::apply([&](const auto&... r) {
    ([&] { if constexpr (!DensityOnly || !Term::kMomentum) terms.finish(row, r); }(), ...);
  }, rows);
}

/// Sums the terms over the pairs of every fluid particle (boundary rows are skipped: walls get no
/// force), finishing each row in the order the terms are given.
template <class... Term>
void sumPairs(const ParticleSet& ps, const Neighbours& nb, const Term&... terms) {
  forEachRow(nb, ps.size(), [&](std::size_t row) {
    if (ps.isBoundary(row)) return;
    if (ps.rigid[row] == rigid::kFrozen)
      sumRow<true>(ps, nb, row, terms...);
    else
      sumRow<false>(ps, nb, row, terms...);
  });
}

/// A Force-stage effect made of one pair term: it offers the term to the pass over the pairs.
template <class Term>
class PairTermEffect : public Effect {
 public:
  explicit PairTermEffect(Term term = {}) : term_(term) {}
  Stage stage() const override { return Stage::Force; }
  void apply(StepContext&) override {}  // its work is the term, summed by the pass
  bool offerPairTerm(StepContext& ctx, PairTerms& terms) override {
    term_.prepare(ctx);
    terms.add(&term_);
    return true;
  }

 protected:
  Term term_;
};

}  // namespace sedsph
