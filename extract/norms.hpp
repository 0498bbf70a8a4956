#pragma once
// Error norms between a computed envelope and a reference curve (a measurement or a reference run), and
// the observed order of convergence (docs/extract.md defines every quantity).
#include <cstddef>
#include <vector>

#include "curve.hpp"
#include "envelope.hpp"

namespace sedsph::extract {

struct Norms {
  double l1 = 0.0, l2 = 0.0, linf = 0.0;   // m: mean |dz|, sqrt(mean dz^2), max |dz| over the compared points
  double dr = 0.0;                          // m, of the computed run (for the norms in units of dr)
  double referenceHeight = 0.0;             // m, H_ref of the percentage
  double percent = 0.0;                     // 100 L1 / H_ref: the "approximate average error (%)"
  std::size_t points = 0;                   // grid points compared
  double x0 = 0.0, x1 = 0.0;                // compared x range, m
  bool referenceOverturns = false;          // the reference line is multi-valued: its envelope was used
};

/// dz = computed envelope - envelope of `reference` at the computed grid points x_j that lie in the x range
/// of both and where both are defined. Throws naming `what` when they share no x.
Norms compareCurves(const Envelope& computed, const std::vector<Polyline>& reference, double dr,
                    double referenceHeight, const std::string& what);

/// p = log(e_coarse / e_fine) / log(dr_coarse / dr_fine); NaN when an error is not positive.
double observedOrder(double errorCoarse, double errorFine, double drCoarse, double drFine);

}  // namespace sedsph::extract
