// The fused pass: every pair term the scene lists, summed in one loop over the pairs. The loop is
// compiled for each subset of the terms (2^5 instantiations), so a term the scene does not list costs
// nothing, not even a test per pair.
#include <tuple>

#include "effects/artificial_viscosity.hpp"
#include "effects/continuity.hpp"
#include "effects/density_diffusion.hpp"
#include "effects/laminar_viscosity.hpp"
#include "effects/pressure_gradient.hpp"

namespace sedsph {

namespace {

/// Walks the slots of PairTerms in order, collecting the present terms, then sums them.
template <std::size_t I, class Slots, class... Chosen>
void dispatch(const Slots& slots, const ParticleSet& ps, const Neighbours& nb, const Chosen&... chosen) {
  if constexpr (I == std::tuple_size_v<Slots>) {
    if constexpr (sizeof...(Chosen) > 0) sumPairs(ps, nb, chosen...);
  } else {
    if (const auto* term = std::get<I>(slots))
      dispatch<I + 1>(slots, ps, nb, chosen..., *term);
    else
      dispatch<I + 1>(slots, ps, nb, chosen...);
  }
}

}  // namespace

void sumPairTerms(const ParticleSet& ps, const Neighbours& nb, const PairTerms& t) {
  const auto slots = std::make_tuple(t.pressure, t.laminarViscosity, t.artificialViscosity, t.continuity,
                                     t.densityDiffusion);
  dispatch<0>(slots, ps, nb);
}

}  // namespace sedsph
