// Stage-response figures: per-stage seed statistics of DEM points and their six-panel plot
// (figures_stages.hpp).
#include "report/figures_stages.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace chanfrac::report {

SeedStatistics seed_statistics(const StageCurve& curve, double StageSample::*quantity) {
  // Every stress recorded by any seed, sorted and merged within the tolerance.
  std::vector<double> stresses;
  for (const auto& seed : curve.seeds) {
    for (const StageSample& s : seed) stresses.push_back(s.stress_MPa);
  }
  std::sort(stresses.begin(), stresses.end());
  constexpr double tol = 1e-9;
  stresses.erase(std::unique(stresses.begin(), stresses.end(),
                             [](double a, double b) { return std::abs(a - b) <= tol; }),
                 stresses.end());
  SeedStatistics out;
  for (const double sigma : stresses) {
    std::vector<double> values;
    for (const auto& seed : curve.seeds) {
      for (const StageSample& s : seed) {
        if (std::abs(s.stress_MPa - sigma) <= tol && std::isfinite(s.*quantity)) {
          values.push_back(s.*quantity);
          break;
        }
      }
    }
    if (values.empty()) continue;
    double mean = 0.0;
    for (const double v : values) mean += v;
    mean /= static_cast<double>(values.size());
    double ss = 0.0;
    for (const double v : values) ss += (v - mean) * (v - mean);
    out.stress_MPa.push_back(sigma);
    out.mean.push_back(mean);
    out.sd.push_back(values.size() > 1 ? std::sqrt(ss / static_cast<double>(values.size() - 1)) : 0.0);
    out.n.push_back(values.size());
    out.min.push_back(*std::min_element(values.begin(), values.end()));
    out.max.push_back(*std::max_element(values.begin(), values.end()));
  }
  return out;
}

namespace {

struct Quantity {
  const char* title;
  const char* y_label;
  double StageSample::*member;
  bool log_when_decade = false;  ///< logarithmic y axis when the values span a decade or more
};

constexpr Quantity quantities[] = {
    {"Pillar porosity", "porosity φ [-]", &StageSample::porosity},
    {"Channel aperture", "channel aperture w_f [mm]", &StageSample::aperture_mm},
    {"Conductivity (Eqs. 6-12, sieve d_ave)", "K [µm²·cm]", &StageSample::k_um2_cm, true},
    {"Proppant bond failures in tension", "tensile failures (cumulative) [bonds]",
     &StageSample::tensile_failures},
    {"Proppant bond failures in shear", "shear failures (cumulative) [bonds]", &StageSample::shear_failures},
    {"Pillar radius sqrt(2<ρ²>) of the grain centres", "pillar radius [mm]", &StageSample::pillar_radius_mm},
};

}  // namespace

Plot stage_response_plot(const std::string& title, const std::vector<StageCurve>& curves) {
  if (curves.empty()) throw std::invalid_argument(fmt::format("stage figure '{}': no curves", title));
  Plot plot;
  plot.title = title;
  plot.columns = 3;
  plot.panel_width_px = 600;
  plot.panel_height_px = 470;
  for (const Quantity& q : quantities) {
    Panel p;
    p.title = q.title;
    p.x_label = "closure stress σ [MPa]";
    p.y_label = q.y_label;
    for (const StageCurve& c : curves) {
      const SeedStatistics st = seed_statistics(c, q.member);
      if (st.mean.empty()) continue;
      Series s;
      s.title = fmt::format("{} ({} seed{})", c.label, c.seeds.size(), c.seeds.size() == 1 ? "" : "s");
      s.x = st.stress_MPa;
      s.y = st.mean;
      s.y_lo = st.min;
      s.y_hi = st.max;
      p.series.push_back(std::move(s));
    }
    if (p.series.empty()) {
      throw std::invalid_argument(fmt::format("stage figure '{}': no curve has a finite {}", title, q.title));
    }
    p.log_y = q.log_when_decade && spans_decades(p, 10.0);
    plot.panels.push_back(std::move(p));
  }
  return plot;
}

}  // namespace chanfrac::report
