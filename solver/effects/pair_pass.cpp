// The fused pass: the present terms of PairTermList summed in one loop over the pairs. It is compiled for a
// few recipes, the term sets of the shipped scenes, in which each pair adds exactly the terms present; any
// other set runs one generic loop that asks each term of the list whether it is present. A recipe and the
// generic loop add the same numbers in the same order, so which one runs changes no bit.
#include <array>
#include <utility>

#include "effects/artificial_viscosity.hpp"
#include "effects/continuity.hpp"
#include "effects/density_diffusion.hpp"
#include "effects/laminar_viscosity.hpp"
#include "effects/pressure_gradient.hpp"
#include "effects/sps_turbulence.hpp"

namespace sedsph {

namespace {

constexpr unsigned bit(std::size_t k) { return 1u << k; }
/// Term indices in PairTermList.
enum : std::size_t { kPressure, kLaminar, kArtificial, kSps, kContinuity, kDiffusion };
static_assert(std::is_same_v<std::tuple_element_t<kSps, PairTermList::Slots>, SpsStressTerm*>);
static_assert(std::is_same_v<std::tuple_element_t<kDiffusion, PairTermList::Slots>, DensityDiffusionTerm*>);

/// The recipes: the paper's water (dam breaks, tanks, columns), the paper's breach (with SPS), and
/// DualSPHysics' settings (artificial viscosity).
constexpr std::array<unsigned, 3> kRecipes = {
    bit(kPressure) | bit(kLaminar) | bit(kContinuity) | bit(kDiffusion),
    bit(kPressure) | bit(kLaminar) | bit(kSps) | bit(kContinuity) | bit(kDiffusion),
    bit(kPressure) | bit(kArtificial) | bit(kContinuity) | bit(kDiffusion)};

/// The terms of a recipe, in list order, bound to the present pointers.
template <unsigned Mask, std::size_t... K>
void sumRecipe(const ParticleSet& ps, const Neighbours& nb, const PairTerms& t, std::index_sequence<K...>) {
  auto chosen = std::tuple_cat([&] {
    if constexpr ((Mask & bit(K)) != 0)
      return std::forward_as_tuple(*std::get<K>(t.slots));
    else
      return std::tuple<>{};
  }()...);
  std::apply([&](const auto&... term) { sumPairs(ps, nb, term...); }, chosen);
}

template <std::size_t R = 0>
bool sumAsRecipe(const ParticleSet& ps, const Neighbours& nb, const PairTerms& t, unsigned mask) {
  if constexpr (R == kRecipes.size()) {
    return false;
  } else {
    if (mask != kRecipes[R]) return sumAsRecipe<R + 1>(ps, nb, t, mask);
    sumRecipe<kRecipes[R]>(ps, nb, t, std::make_index_sequence<PairTermList::size>{});
    return true;
  }
}

/// Any other set: every term of the list, each asked per pair whether it is present.
template <class Term>
struct Optional {
  static constexpr bool kMomentum = Term::kMomentum;
  const Term* term;
  struct Row {
    typename Term::Row row;
  };
  Row row(std::size_t i) const { return {term ? term->row(i) : typename Term::Row{}}; }
  void pair(Row& r, const Pair& q) const {
    if (term) term->pair(r.row, q);
  }
  void finish(std::size_t i, const Row& r) const {
    if (term) term->finish(i, r.row);
  }
};

void sumGeneric(const ParticleSet& ps, const Neighbours& nb, const PairTerms& t) {
  std::apply([&](auto*... term) { sumPairs(ps, nb, Optional<std::remove_pointer_t<decltype(term)>>{term}...); },
             t.slots);
}

}  // namespace

PairTerms PairTerms::only(std::size_t k) const {
  PairTerms out;
  [&]<std::size_t... K>(std::index_sequence<K...>) {
    ((K == k ? (std::get<K>(out.slots) = std::get<K>(slots), 0) : 0), ...);
  }(std::make_index_sequence<PairTermList::size>{});
  return out;
}

void sumPairTerms(const ParticleSet& ps, const Neighbours& nb, const PairTerms& terms) {
  const unsigned mask = terms.mask();
  if (mask == 0 || sumAsRecipe(ps, nb, terms, mask)) return;
  sumGeneric(ps, nb, terms);
}

}  // namespace sedsph
