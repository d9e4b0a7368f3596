#pragma once
// Intervals on τ*, the band edges and K* from the table's seed spread (issue 18).
//
// Method: a bootstrap with a fixed seed, over the packing seeds. Each replicate redraws, at every valid
// node, the two fields K depends on (pillar porosity φ and channel aperture w_f), and finds τ*, K* and the
// band on the replicate table with design::tau_band (same grid, optimiser and root finder as the design).
// The interval of each quantity is the central `coverage` quantile range of its replicates (linear
// interpolation between order statistics). Which redraw:
//   - seed resampling, when the table stores per-seed values (schema 3, Table::per_seed): at each valid
//     node with n ≥ 2 open seeds, n of them drawn with replacement and φ and w_f set to the means of the
//     drawn seeds (the same draws for both fields, so their correlation is kept); closed and hole nodes
//     and the node states themselves are not resampled;
//   - otherwise (schemas 1 and 2: mean and spread only) a parametric bootstrap: φ and w_f drawn
//     independently from N(mean, s/√n), s the stored spread (φ kept in [1e-6, 1 − 1e-6], w_f ≥ 1e-9 m).
// Nodes with one seed do not move, so a one-seed table gives zero-width intervals, and the output says so.
// Uncertainty::method names the one used.
// Not included: the interpolation error between the table's nodes (the Steffen surrogate is exact at
// nodes only) and any error the DEM shares across seeds (model form, resolution).
#include <cstdint>
#include <string>

#include "design/design.hpp"

namespace chanfrac::design {

// UncertaintyOptions, Interval and Uncertainty are declared in design.hpp (Result carries them).

/// The methods in words (Uncertainty::method, printed with every result).
inline constexpr const char* uncertainty_method_text =
    "parametric bootstrap over the table's seed spread: porosity and channel aperture redrawn at every node "
    "from N(mean, spread/sqrt(seeds)), tau*, K* and the band re-found on each replicate; interpolation "
    "error between nodes not included";
inline constexpr const char* uncertainty_seed_method_text =
    "bootstrap over the table's packing seeds: at every node the open seeds resampled with replacement "
    "(porosity and channel aperture of the same draws averaged), tau*, K* and the band re-found on each "
    "replicate; interpolation error between nodes not included";

/// Intervals at the conditions (method in the header). Throws std::invalid_argument for replicates < 10
/// or coverage outside (0, 1); surrogate::OutOfTable as design() does.
Uncertainty seed_uncertainty(const surrogate::Surrogate& s, const Conditions& c, const Options& o,
                             const UncertaintyOptions& u = {});

/// Decimal places for a value whose interval has the given width: the digit of the width's first
/// significant figure, so no printed digit is finer than the interval (negative: round to tens, hundreds,
/// ...; width ≤ 0 ⇒ `fallback`). 0.5 → 1, 0.05 → 2, 768 → −2.
int decimals_for_width(double width, int fallback = 3);

}  // namespace chanfrac::design
