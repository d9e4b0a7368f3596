#pragma once
// Test helper (header-only): build a response Table from axes and a callable, without running any DEM.
//
//   #include "support/synthetic_table.hpp"
//   using namespace chanfrac::surrogate;
//   Table t = chanfrac::testing::make_synthetic_table(
//       chanfrac::testing::small_axes(),
//       [](Field f, const Mesh& m, double c, double E, double tau, double sigma) -> double { ... });
//
// The callable is invoked once per (field, node) as f(field, mesh, c [kg/m²], E [Pa], τ [-], σ [Pa]) and
// returns the field's value in SI (see Field's doc in surrogate/table.hpp). Every node is marked valid
// with one seed and zero spread, unless the optional `is_valid(mesh, c, E, tau, sigma)` says otherwise
// (invalid nodes hold NaN, like a table with unfinished points). Provenance says "synthetic".
// Link the test with `surrogate`; include path `tests/` is set by chanfrac_add_test.
//
// `small_axes()` is a 3×3×4×10×25 grid over the paper's ranges (40/70, 30/50, 20/40 mesh; 6–10 kg/m²;
// E 28–41 GPa; τ {0.2, 0.4, …, 1.2, 1.5, 2, 2.5, 3}; σ 2.5–62.5 MPa) and `tiny_axes()` a 2×2×2×3×4 grid for
// quick tests. `plausible_response` is an invented smooth response with the paper's qualitative trends
// (porosity and aperture fall with σ, aperture rises with E and c, the pillar spreads and bonds break as σ
// rises); its numbers are NOT DEM results and must not be presented as such.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "surrogate/table.hpp"

namespace chanfrac::testing {

/// f(Field, const Mesh&, c_kg_m2, E_Pa, tau, sigma_Pa) -> value [SI].
template <class F>
surrogate::Table make_synthetic_table(surrogate::Axes axes, F&& f) {
  using namespace chanfrac::surrogate;
  Table t = Table::allocate(std::move(axes));
  const Axes& a = t.axes;
  for (std::size_t im = 0; im < a.mesh.size(); ++im)
    for (std::size_t ic = 0; ic < a.concentration_kg_m2.size(); ++ic)
      for (std::size_t ie = 0; ie < a.modulus_Pa.size(); ++ie)
        for (std::size_t it = 0; it < a.tau.size(); ++it)
          for (std::size_t is = 0; is < a.stress_Pa.size(); ++is) {
            const std::size_t k = a.index(im, ic, ie, it, is);
            for (std::size_t fi = 0; fi < field_count; ++fi) {
              const auto field = static_cast<Field>(fi);
              t.values[fi][k] = f(field, a.mesh[im], a.concentration_kg_m2[ic], a.modulus_Pa[ie], a.tau[it],
                                  a.stress_Pa[is]);
              t.spread[fi][k] = 0.0;
            }
            t.valid[k] = 1;
            t.seeds[k] = 1;
          }
  t.provenance = Provenance{.generator_version = "synthetic",
                            .git_commit = "synthetic",
                            .created_utc = "1970-01-01T00:00:00Z",
                            .plan_text = "synthetic test table",
                            .rock_model = "synthetic",
                            .geometry = "synthetic"};
  return t;
}

/// As above; nodes where is_valid(mesh, c, E, tau, sigma) is false are left invalid (NaN, 0 seeds).
template <class F, class V>
surrogate::Table make_synthetic_table(surrogate::Axes axes, F&& f, V&& is_valid) {
  using namespace chanfrac::surrogate;
  Table t = make_synthetic_table(std::move(axes), std::forward<F>(f));
  const Axes& a = t.axes;
  for (std::size_t im = 0; im < a.mesh.size(); ++im)
    for (std::size_t ic = 0; ic < a.concentration_kg_m2.size(); ++ic)
      for (std::size_t ie = 0; ie < a.modulus_Pa.size(); ++ie)
        for (std::size_t it = 0; it < a.tau.size(); ++it)
          for (std::size_t is = 0; is < a.stress_Pa.size(); ++is) {
            if (is_valid(a.mesh[im], a.concentration_kg_m2[ic], a.modulus_Pa[ie], a.tau[it], a.stress_Pa[is]))
              continue;
            const std::size_t k = a.index(im, ic, ie, it, is);
            for (std::size_t fi = 0; fi < field_count; ++fi) {
              t.values[fi][k] = std::numeric_limits<double>::quiet_NaN();
            }
            t.valid[k] = 0;
            t.seeds[k] = 0;
          }
  return t;
}

/// The three proppant classes of the paper (diameters in m, d_ave = (d_min + d_max)/2).
inline std::vector<surrogate::Mesh> paper_meshes() {
  return {{"40/70", 0.21e-3, 0.42e-3, 0.315e-3},
          {"30/50", 0.30e-3, 0.60e-3, 0.45e-3},
          {"20/40", 0.42e-3, 0.84e-3, 0.63e-3}};
}

/// 3 meshes × c {6, 8, 10} kg/m² × E {28, 32, 36, 41} GPa × 10 τ in [0.2, 3.0] × 25 σ in [2.5, 62.5] MPa.
inline surrogate::Axes small_axes() {
  surrogate::Axes a;
  a.mesh = paper_meshes();
  a.concentration_kg_m2 = {6.0, 8.0, 10.0};
  a.modulus_Pa = {28e9, 32e9, 36e9, 41e9};
  a.tau = {0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.5, 2.0, 2.5, 3.0};
  for (int i = 0; i < 25; ++i) a.stress_Pa.push_back(2.5e6 * (i + 1));
  return a;
}

/// 2 meshes (30/50, 20/40) × c {6, 10} × E {28, 41} GPa × τ {0.3, 1.0, 2.5} × σ {10, 25, 40, 60} MPa.
inline surrogate::Axes tiny_axes() {
  surrogate::Axes a;
  const auto m = paper_meshes();
  a.mesh = {m[1], m[2]};
  a.concentration_kg_m2 = {6.0, 10.0};
  a.modulus_Pa = {28e9, 41e9};
  a.tau = {0.3, 1.0, 2.5};
  a.stress_Pa = {10e6, 25e6, 40e6, 60e6};
  return a;
}

/// Invented smooth response with the paper's qualitative trends (see the file comment). SI units.
inline double plausible_response(surrogate::Field f, const surrogate::Mesh& m, double c, double E, double tau,
                                 double sigma) {
  using surrogate::Field;
  const double h0 = 6e-3;                   // initial pillar height [m]
  const double s = sigma / 50e6;            // stress relative to 50 MPa
  const double solid0 = c / (2650.0 * h0);  // initial solid fraction over the footprint
  const double stiff = E / 32e9;            // rock stiffness relative to 32 GPa
  const double crush = 0.15 * s / (1.0 + 0.3 * c / 8.0);
  const double height = h0 * std::clamp(solid0 / 0.503, 0.5, 1.5) * (1.0 - crush) * (0.9 + 0.1 * stiff);
  const double embed = 0.3 * m.d_ave_m * s / stiff;                   // embedment into each face [m]
  const double pillar_ap = std::max(height - 2.0 * embed, 0.1 * h0);  // aperture at the pillar [m]
  // Channel sags between pillars more when the cell is wide (small τ) and the rock is soft.
  const double sag = 0.12 * s / (stiff * (0.5 + tau));
  switch (f) {
    case Field::porosity:
      return std::clamp(0.42 - 0.08 * s - 0.02 * (m.d_ave_m / 0.63e-3) + 0.01 * (c - 8.0) / 2.0, 0.05, 0.6);
    case Field::channel_aperture:
      return pillar_ap * (1.0 - std::min(sag, 0.9));
    case Field::pillar_aperture:
      return pillar_ap;
    case Field::pillar_height:
      return height;
    case Field::pillar_radius:
      return 5e-3 * (1.0 + 0.2 * crush);
    case Field::tensile_failures:
      return 400.0 * s * s * (c / 8.0);
    case Field::shear_failures:
      return 150.0 * s * s * (c / 8.0);
    case Field::initial_bonds:
      return 4000.0 * (c / 8.0);
  }
  return 0.0;
}

/// `plausible_response` with a channel aperture that saturates in τ, 2 mm · τ/(τ + 0.35) · (1 − σ/150 MPa)
/// · √(E/32 GPa): K(τ) then has an interior maximum, so τ* and its band are away from the τ axis ends.
inline double saturating_response(surrogate::Field f, const surrogate::Mesh& m, double c, double E,
                                  double tau, double sigma) {
  if (f == surrogate::Field::channel_aperture) {
    return 2.0e-3 * tau / (tau + 0.35) * (1.0 - sigma / 150e6) * std::sqrt(E / 32e9);
  }
  return plausible_response(f, m, c, E, tau, sigma);
}

}  // namespace chanfrac::testing
