#pragma once
// Test-only PointRunner: deterministic smooth "DEM" fields computed from the spec alone (no physics; the
// numbers mean nothing), with knobs to make points slow (killable), failing, or unconverged.
//
//   tau_actual = τ (1 + 1e-3 sin 7τ)        depends on τ only, like a cell adjusted to a lattice
//   field(σ)  = smooth in (d_ave, c, E, τ, σ) plus a seed-dependent jitter of ±1 %
//   stages above resolution["fake_unconverged_above_MPa"] (if given) are reported as not converged
//   points with τ < 0.5 stop recording above resolution["fake_closed_above_MPa"] (if given), as a
//   channel cell does when its plate faces meet over a crushed pillar
//   seed 1 of points with τ < 0.5 records porosity 0 above resolution["fake_solid_above_MPa"] (if given),
//   as a crushed soft pillar does when its measurement spheres are solid
#include <string>

#include "campaign/point.hpp"

namespace chanfrac::testing {

struct FakeOptions {
  int sleep_ms = 0;      ///< per point, in small slices with progress reports
  std::string log_file;  ///< if set, append "<key> <rank>\n" when a point starts computing
  std::string fail_key;  ///< throw for this key
};

campaign::PointRunner fake_runner(FakeOptions options);

/// What the fake computes (also used by tests to check assembled values without the runner).
campaign::PointResult fake_result(const campaign::PointSpec& spec);

}  // namespace chanfrac::testing
