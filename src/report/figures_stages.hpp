#pragma once
// Stage-response figures (issue 16 "Pictures", docs/model-identification.md §8.9): the quantities a DEM
// point records at each closure stress — pillar porosity, channel aperture, conductivity K, bond failures
// by mode, pillar radius — against σ, one curve per point, each the mean over the point's seeds with the
// seed spread (the range over the seeds, min to max) as error bars. Values in display units; the caller
// (`chanfrac dem stages-figure`) reads the campaign store and computes K by the analytical model.
#include <cstddef>
#include <string>
#include <vector>

#include "report/plot.hpp"

namespace chanfrac::report {

/// One recorded stage of one seed, in display units. A NaN quantity is "not defined" (e.g. K of a
/// closed fracture) and is left out of the statistics.
struct StageSample {
  double stress_MPa = 0;
  double porosity = 0;
  double aperture_mm = 0;
  double k_um2_cm = 0;
  double tensile_failures = 0;  ///< cumulative proppant bond failures in tension
  double shear_failures = 0;    ///< and in shear
  double pillar_radius_mm = 0;
};

/// One curve: the same point computed with several seeds (each seed's stages, any order).
struct StageCurve {
  std::string label;
  std::vector<std::vector<StageSample>> seeds;
};

/// A quantity of a curve over the seeds, at each stress that any seed recorded (in increasing order;
/// stresses within 1e-9 MPa are the same stage).
struct SeedStatistics {
  std::vector<double> stress_MPa;
  std::vector<double> mean;
  std::vector<double> sd;   ///< sample standard deviation (n − 1); 0 for one value
  std::vector<double> min;  ///< smallest and largest value over the seeds
  std::vector<double> max;
  std::vector<std::size_t> n;  ///< seeds with a finite value at that stress (≥ 1)
};

/// Mean, sample standard deviation and range of `quantity` over the seeds of `curve`. A stress at which no
/// seed has a finite value is left out.
SeedStatistics seed_statistics(const StageCurve& curve, double StageSample::*quantity);

/// Six panels (porosity, aperture, K, tensile failures, shear failures, pillar radius against σ), one
/// series per curve titled "<label> (<n> seeds)", the mean with the seeds' range (min to max) as error
/// bars: with 2–3 seeds the range says what was computed, where mean ± sd would reach below zero for a
/// count. The K axis is logarithmic when K spans a decade or more (spans_decades with factor 10). A curve
/// without a finite value of a quantity is left out of that panel; throws std::invalid_argument if no curve
/// has one (or `curves` is empty).
Plot stage_response_plot(const std::string& title, const std::vector<StageCurve>& curves);

}  // namespace chanfrac::report
