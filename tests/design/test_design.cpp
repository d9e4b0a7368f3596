// τ-band design on synthetic tables whose optimum is known independently of the design code.
//
// Truths are computed here without NLopt or GSL root finding: a dense scan (Δτ = 1e-4) followed by
// golden-section refinement for τ*, and bisection for the band edges.
//   * "linear" tables hold fields that are (multi)linear in τ, σ and E; monotone cubic (Steffen)
//     interpolation reproduces such data exactly, so the truth is the analytical model fed with the
//     generating functions themselves (no surrogate involved).
//   * a "saturating" table holds a nonlinear aperture; its truth is the same scan + bisection applied to
//     design::evaluate_at (the surrogate's interpolant), which tests the optimiser and the root finder.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "design/design.hpp"
#include "design/recommend.hpp"
#include "model/conductivity.hpp"
#include "support/synthetic_table.hpp"
#include "wells/wells.hpp"

using namespace chanfrac;
using surrogate::Field;
using surrogate::Mesh;

namespace {

constexpr double d_30_50 = 0.45e-3;  // d_ave of 30/50 in testing::paper_meshes()

// --- linear response ------------------------------------------------------------------------------
double lin_porosity(double sigma) { return 0.36 - 0.001 * sigma / 1e6; }
double lin_aperture(double tau, double sigma, double E) {
  return (0.05e-3 + 1.0e-3 * tau) * (1.0 - sigma / 200e6) * (E / 32e9);
}
double lin_tensile(double tau, double sigma) { return (300.0 - 40.0 * tau) * (sigma / 50e6); }
double lin_shear(double tau, double sigma) { return (120.0 - 20.0 * tau) * (sigma / 50e6); }
double lin_bonds(double tau) { return 3000.0 + 400.0 * tau; }
double lin_height(double tau, double sigma) { return (5.0e-3 + 0.1e-3 * tau) * (1.0 - sigma / 400e6); }

double linear_response(Field f, const Mesh&, double, double E, double tau, double sigma) {
  switch (f) {
    case Field::porosity:
      return lin_porosity(sigma);
    case Field::channel_aperture:
      return lin_aperture(tau, sigma, E);
    case Field::pillar_aperture:
      return lin_aperture(tau, sigma, E) * 1.1;
    case Field::pillar_height:
      return lin_height(tau, sigma);
    case Field::pillar_radius:
      return 5e-3;
    case Field::tensile_failures:
      return lin_tensile(tau, sigma);
    case Field::shear_failures:
      return lin_shear(tau, sigma);
    case Field::initial_bonds:
      return lin_bonds(tau);
  }
  return 0.0;
}

/// Same axes as the production shape, with τ nodes over [t0, t1].
surrogate::Axes axes_with_tau(std::vector<double> tau) {
  auto a = testing::small_axes();
  a.tau = std::move(tau);
  return a;
}

// --- independent truth -----------------------------------------------------------------------------
struct Truth {
  double tau_star, K_star, lo, hi;
};

Truth truth_of(const std::function<double(double)>& K, double t0, double t1, double f) {
  const int n = static_cast<int>(std::round((t1 - t0) / 1e-4));
  auto tau_i = [&](int i) { return t0 + (t1 - t0) * i / n; };
  int best = 0;
  double Kbest = K(t0);
  for (int i = 1; i <= n; ++i) {
    const double k = K(tau_i(i));
    if (k > Kbest) {
      Kbest = k;
      best = i;
    }
  }
  // Golden-section on the neighbouring interval.
  double a = tau_i(std::max(best - 1, 0));
  double b = tau_i(std::min(best + 1, n));
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  while (b - a > 1e-11) {
    const double x1 = b - g * (b - a);
    const double x2 = a + g * (b - a);
    if (K(x1) < K(x2))
      a = x1;
    else
      b = x2;
  }
  Truth t{0.5 * (a + b), K(0.5 * (a + b)), t0, t1};
  const double target = f * t.K_star;
  auto bisect = [&](double in, double out) {  // K(in) ≥ target > K(out)
    for (int k = 0; k < 200 && std::abs(out - in) > 1e-12; ++k) {
      const double mid = 0.5 * (in + out);
      (K(mid) >= target ? in : out) = mid;
    }
    return 0.5 * (in + out);
  };
  for (int i = best; i <= n; ++i) {
    if (K(tau_i(i)) < target) {
      t.hi = bisect(tau_i(i - 1), tau_i(i));
      break;
    }
  }
  for (int i = best; i >= 0; --i) {
    if (K(tau_i(i)) < target) {
      t.lo = bisect(tau_i(i + 1), tau_i(i));
      break;
    }
  }
  return t;
}

double lin_K(double tau, const design::Conditions& c) {
  return model::evaluate(lin_porosity(c.stress_Pa), lin_aperture(tau, c.stress_Pa, c.modulus_Pa), d_30_50,
                         model::r_over_l_from_tau(tau))
      .K;
}

bool contains(const std::vector<std::string>& v, const std::string& piece) {
  for (const auto& s : v) {
    if (s.find(piece) != std::string::npos) return true;
  }
  return false;
}

const surrogate::Surrogate& linear_surrogate() {
  // the production τ nodes plus 3.5, so that the wider bands (f = 0.8) still end inside the table
  static const surrogate::Surrogate s = [] {
    auto a = testing::small_axes();
    a.tau.push_back(3.5);
    return surrogate::Surrogate(testing::make_synthetic_table(a, linear_response));
  }();
  return s;
}

}  // namespace

TEST_CASE("linear table: tau*, K* and band edges match the analytical model within 1e-3") {
  const auto& s = linear_surrogate();
  for (const design::Conditions& c :
       {design::Conditions{"30/50", 8.0, 32e9, 50e6}, design::Conditions{"30/50", 7.0, 34e9, 51.3e6}}) {
    CAPTURE(c.stress_Pa);
    for (double f : {0.9, 0.8}) {
      CAPTURE(f);
      design::Options o;
      o.band_fraction = f;
      const auto r = design::design(s, c, o);
      const auto t = truth_of([&](double tau) { return lin_K(tau, c); }, 0.2, 3.5, f);
      // the truth must be an interior optimum with both edges inside the table, or this test is empty
      REQUIRE(t.tau_star > 0.3);
      REQUIRE(t.lo > 0.3);
      REQUIRE(t.hi < 3.45);
      CHECK(std::abs(r.tau_star - t.tau_star) < 1e-3);
      CHECK(std::abs(r.band_lo - t.lo) < 1e-3);
      CHECK(std::abs(r.band_hi - t.hi) < 1e-3);
      CHECK(r.K_star_m3 == doctest::Approx(t.K_star).epsilon(1e-6));
      CHECK_FALSE(r.band_lo_at_table_edge);
      CHECK_FALSE(r.band_hi_at_table_edge);
      CHECK(r.band_lo < r.tau_star);
      CHECK(r.tau_star < r.band_hi);
      // K at the edges is f K* (the root finder's job), K* is the curve's maximum
      CHECK(r.at_lo.k.K == doctest::Approx(f * r.K_star_m3).epsilon(1e-6));
      CHECK(r.at_hi.k.K == doctest::Approx(f * r.K_star_m3).epsilon(1e-6));
      for (const auto& p : r.curve) CHECK(p.k.K <= r.K_star_m3 * (1.0 + 1e-12));
    }
  }
}

TEST_CASE("recommended tau: the documented rule on the linear table's bond failures (closed form)") {
  // b(τ) = (tensile + shear) / bonds = (420 − 60τ) / (3000 + 400τ) at σ = 50 MPa (linear fields above);
  // height retention and channel opening pass everywhere. b ≤ b_max from τ = (420 − 3000 b_max) /
  // (60 + 400 b_max) on.
  const design::Conditions c{"30/50", 8.0, 32e9, 50e6};
  design::Options o;
  o.stability.max_bond_failure_fraction = 0.0655;
  const auto r = design::design(linear_surrogate(), c, o);
  const double crossing = (420.0 - 3000.0 * 0.0655) / (60.0 + 400.0 * 0.0655);
  REQUIRE(r.tau_star < crossing);
  REQUIRE(crossing < r.band_hi);
  CHECK(r.tau_recommended == doctest::Approx(crossing).epsilon(1e-6));
  CHECK(r.at_recommended.k.K >= r.band_fraction * r.K_star_m3);
  CHECK(r.at_recommended.bond_failure_fraction <= 0.0655 + 1e-9);
  CHECK(r.recommendation_rule == design::recommendation_rule(o.stability));
  CHECK(r.recommendation_reason.find("bond failures") != std::string::npos);
  // Default 5 %: reached only at τ = 3.375, beyond the band: τ_rec stays at τ*, with a warning.
  const auto d = design::design(linear_surrogate(), c, {});
  CHECK(d.tau_recommended == d.tau_star);
  CHECK(contains(d.warnings, "no tau up to band_hi meets every threshold"));
  // Lenient 10 %: τ* is stable, τ_rec = τ* (never a lower K without a gain).
  o.stability.max_bond_failure_fraction = 0.10;
  const auto e = design::design(linear_surrogate(), c, o);
  CHECK(e.tau_recommended == e.tau_star);
  CHECK(e.warnings.size() == d.warnings.size() - 1);
}

TEST_CASE("stability indicators along the band equal the closed forms of the linear fields") {
  const design::Conditions c{"30/50", 8.0, 32e9, 50e6};
  const auto r = design::design(linear_surrogate(), c, {});
  for (const auto* p : {&r.at_star, &r.at_lo, &r.at_hi, &r.at_recommended}) {
    const double tau = p->tau;
    CAPTURE(tau);
    const double frac = (lin_tensile(tau, 50e6) + lin_shear(tau, 50e6)) / lin_bonds(tau);
    CHECK(p->bond_failure_fraction == doctest::Approx(frac).epsilon(1e-9));
    CHECK(p->height_retention == doctest::Approx(lin_height(tau, 50e6) / 6e-3).epsilon(1e-9));
    CHECK(p->porosity == doctest::Approx(lin_porosity(50e6)).epsilon(1e-12));
    CHECK(p->aperture_m == doctest::Approx(lin_aperture(tau, 50e6, 32e9)).epsilon(1e-9));
    CHECK_FALSE(p->extrapolated);
  }
  // with these fields a larger tau breaks fewer bonds: the band's upper edge is the more stable side
  CHECK(r.at_hi.bond_failure_fraction < r.at_star.bond_failure_fraction);
}

TEST_CASE("nonlinear (saturating) table: optimiser and root finder agree with scan + bisection") {
  const surrogate::Surrogate s(
      testing::make_synthetic_table(testing::small_axes(), testing::saturating_response));
  for (const design::Conditions& c :
       {design::Conditions{"20/40", 8.0, 32e9, 40e6}, design::Conditions{"30/50", 9.0, 34e9, 52e6},
        design::Conditions{"40/70", 6.5, 29e9, 12.5e6}}) {
    CAPTURE(c.mesh);
    design::Options o;
    const auto r = design::design(s, c, o);
    const auto t = truth_of([&](double tau) { return design::evaluate_at(s, c, tau, o).k.K; }, 0.2, 3.0,
                            o.band_fraction);
    REQUIRE(t.tau_star > 0.25);
    REQUIRE(t.tau_star < 2.9);
    CHECK(std::abs(r.tau_star - t.tau_star) < 1e-3);
    CHECK(r.K_star_m3 == doctest::Approx(t.K_star).epsilon(1e-6));
    CHECK(std::abs(r.band_lo - t.lo) < 1e-3);
    CHECK(std::abs(r.band_hi - t.hi) < 1e-3);
    CHECK(r.band_lo_at_table_edge == (t.lo == 0.2));
    CHECK(r.band_hi_at_table_edge == (t.hi == 3.0));
  }
}

TEST_CASE("band clipped at the table's tau edges is flagged and warned about") {
  // The linear optimum lies near tau = 2.5 with K ≥ 0.9 K* over about [2.1, 2.9]; a table spanning only
  // [2.3, 2.7] must clip both edges.
  const surrogate::Surrogate s(
      testing::make_synthetic_table(axes_with_tau({2.3, 2.4, 2.5, 2.6, 2.7}), linear_response));
  const design::Conditions c{"30/50", 8.0, 32e9, 50e6};
  const auto r = design::design(s, c, {});
  const auto t = truth_of([&](double tau) { return lin_K(tau, c); }, 2.3, 2.7, 0.9);
  CHECK(std::abs(r.tau_star - t.tau_star) < 1e-3);
  CHECK(r.band_lo_at_table_edge);
  CHECK(r.band_hi_at_table_edge);
  CHECK(r.band_lo == 2.3);
  CHECK(r.band_hi == 2.7);
  CHECK(r.tau_recommended == r.tau_star);  // bond failures > 5 % up to 2.7 (b(2.7) = 6.3 %)
  CHECK(contains(r.warnings, "band clipped"));
}

TEST_CASE("optimum on the table's tau edge is warned about") {
  // On [0.2, 1.5] the linear K still rises: tau* sits on the upper edge.
  const surrogate::Surrogate s(
      testing::make_synthetic_table(axes_with_tau({0.2, 0.5, 0.8, 1.1, 1.5}), linear_response));
  const auto r = design::design(s, {"30/50", 8.0, 32e9, 50e6}, {});
  CHECK(r.tau_star == doctest::Approx(1.5).epsilon(1e-9));
  CHECK(r.band_hi_at_table_edge);
  CHECK_FALSE(r.band_lo_at_table_edge);
  CHECK(contains(r.warnings, "sits on the table's tau edge"));
}

TEST_CASE("lambda screen: lambda < 275 is a warning, never a refusal") {
  surrogate::Axes a = testing::tiny_axes();
  a.modulus_Pa = {10e9, 20e9};
  const surrogate::Surrogate s(testing::make_synthetic_table(a, testing::saturating_response));
  const auto low = design::design(s, {"30/50", 8.0, 10e9, 40e6}, {});  // λ = 250
  CHECK(low.lambda == doctest::Approx(250.0));
  CHECK(contains(low.warnings, "< 275"));
  CHECK(low.K_star_m3 > 0.0);
  const auto high = design::design(s, {"30/50", 8.0, 20e9, 40e6}, {});  // λ = 500
  CHECK_FALSE(contains(high.warnings, "275"));
}

TEST_CASE("outside the table: refused unless extrapolating, then clamped and flagged") {
  const auto& s = linear_surrogate();
  const design::Conditions out{"30/50", 8.0, 32e9, 70e6};  // σ axis ends at 62.5 MPa
  CHECK_THROWS_AS(design::design(s, out, {}), surrogate::OutOfTable);
  design::Options o;
  o.allow_extrapolation = true;
  const auto r = design::design(s, out, o);
  CHECK(r.extrapolated);
  CHECK(contains(r.warnings, "extrapolated"));
  CHECK(r.at_star.extrapolated);
  // clamped to the σ edge: the same design as at 62.5 MPa (λ still from the real σ)
  const auto edge = design::design(s, {"30/50", 8.0, 32e9, 62.5e6}, {});
  CHECK(r.tau_star == doctest::Approx(edge.tau_star).epsilon(1e-9));
  CHECK(r.lambda == doctest::Approx(32e9 / 70e6));
  CHECK_FALSE(edge.extrapolated);
}

TEST_CASE("invalid options and conditions throw std::invalid_argument") {
  const auto& s = linear_surrogate();
  const design::Conditions c{"30/50", 8.0, 32e9, 50e6};
  for (double f : {0.0, 1.0, -0.5, 1.5}) {
    design::Options o;
    o.band_fraction = f;
    CHECK_THROWS_AS(design::design(s, c, o), std::invalid_argument);
  }
  CHECK_THROWS_AS(design::design(s, {"30/50", 8.0, 32e9, 0.0}, {}), std::invalid_argument);
  CHECK_THROWS_AS(design::design(s, {"30/50", 8.0, -1.0, 50e6}, {}), std::invalid_argument);
}

TEST_CASE("a table hole (invalid nodes) met during the search surfaces as OutOfTable") {
  const surrogate::Surrogate s(testing::make_synthetic_table(
      testing::small_axes(), linear_response,
      [](const Mesh&, double, double, double tau, double) { return tau < 2.9; }));
  CHECK_THROWS_AS(design::design(s, {"30/50", 8.0, 32e9, 50e6}, {}), surrogate::OutOfTable);
}

TEST_CASE("Shengli wells: default concentration, pumped tau vs band, Eq. 4 split, no schedule") {
  const auto file =
      wells::read_wells(std::filesystem::path(CHANFRAC_SOURCE_DIR) / "data/wells/shengli-a11.csv");
  REQUIRE(file.wells.size() == 7);
  const surrogate::Surrogate s(
      testing::make_synthetic_table(testing::small_axes(), testing::saturating_response));
  for (const auto& w : file.wells) {
    CAPTURE(w.id);
    const auto r = design::design_well(s, w, {});
    CHECK(r.default_concentration);
    CHECK(r.conditions.concentration_kg_m2 == design::default_concentration_kg_m2);
    CHECK(contains(r.warnings, "8 kg/m^2"));
    CHECK_FALSE(contains(r.warnings, "reported lambda"));  // Table 3's λ agree with E/σ
    CHECK(contains(r.notes, "no pulse schedule"));
    CHECK_FALSE(r.schedule.has_value());
    CHECK(r.conventional == w.conventional());
    if (w.conventional()) {
      CHECK_FALSE(r.tau_pumped.has_value());
      CHECK_FALSE(r.pumped_in_band.has_value());
      continue;
    }
    REQUIRE(r.tau_pumped.has_value());
    CHECK(*r.tau_pumped == doctest::Approx(*w.t_p_s / *w.t_f_s));
    CHECK(*r.pumped_in_band == (*r.tau_pumped >= r.band_lo && *r.tau_pumped <= r.band_hi));
    REQUIRE(r.at_pumped.has_value());
    CHECK(r.at_pumped->k.K <= r.K_star_m3 * (1.0 + 1e-12));
    REQUIRE(r.at_pumped_period.has_value());
    CHECK(r.at_pumped_period->t_tot_s == doctest::Approx(*w.t_p_s + *w.t_f_s));
    CHECK(r.at_pumped_period->t_p_s + r.at_pumped_period->t_f_s ==
          doctest::Approx(r.at_pumped_period->t_tot_s));
    CHECK(r.at_pumped_period->t_p_s / r.at_pumped_period->t_f_s == doctest::Approx(r.tau_recommended));
  }
}

TEST_CASE("well with the pump set-up gets the Eqs. 2-4 schedule at the recommended tau") {
  const auto f = wells::parse_wells(
      "id,type,min_horizontal_stress_MPa,modulus_GPa,mesh,concentration_kg_m2,pump_rate_m3_min,perforations,"
      "perforation_efficiency,initial_aperture_mm,pillar_radius_mm,lambda_reported\n"
      "P,channel,50,34,30/50,8,6,20,0.8,6,5,700\n",
      "w.csv");
  REQUIRE(f.wells.size() == 1);
  const auto r = design::design_well(linear_surrogate(), f.wells[0], {});
  CHECK_FALSE(r.default_concentration);
  REQUIRE(r.schedule.has_value());
  CHECK(r.schedule->tau == doctest::Approx(r.tau_recommended));
  CHECK(r.schedule->pillar_radius_m == doctest::Approx(5e-3));
  // Eq. 2: π r² w0 = t_p Q / (N η)
  const double Q = 6.0 / 60.0;
  CHECK(std::numbers::pi * 25e-6 * 6e-3 == doctest::Approx(r.schedule->t_p_s * Q / (20 * 0.8)));
  CHECK(r.schedule->t_p_s / r.schedule->t_f_s == doctest::Approx(r.tau_recommended));
  // λ_reported 700 vs E/σ = 680: 2.9 % off ⇒ warning
  CHECK(contains(r.warnings, "reported lambda"));
}

TEST_CASE("conventional well with pulse times: still designed, pumped tau not applicable") {
  const auto f = wells::parse_wells(
      "id,type,min_horizontal_stress_MPa,modulus_GPa,mesh,t_p_min,t_f_min,lambda_reported\n"
      "C,conventional,50,34,30/50,2,1.8,690\n",
      "w.csv");
  REQUIRE(f.wells.size() == 1);
  const auto r = design::design_well(linear_surrogate(), f.wells[0], {});
  CHECK(r.conventional);
  CHECK_FALSE(r.tau_pumped.has_value());
  CHECK_FALSE(r.at_pumped_period.has_value());
  CHECK_FALSE(contains(r.warnings, "reported lambda"));  // 1.5 % off: within tolerance
  CHECK(r.tau_star > 0.0);
}

TEST_CASE("height retention is relative to the table's recorded initial pillar height") {
  auto t = testing::make_synthetic_table(testing::small_axes(), linear_response);
  t.provenance.initial_pillar_height_m = 5.2e-3;  // a plan that set resolution.pillar_height_mm = 5.2
  const surrogate::Surrogate s(std::move(t));
  const design::Conditions c{"30/50", 8.0, 32e9, 50e6};
  const auto p = design::evaluate_at(s, c, 0.9, {});
  CHECK(p.height_retention == doctest::Approx(lin_height(0.9, 50e6) / 5.2e-3).epsilon(1e-9));
}

TEST_CASE("analytic d_ave: the catalogue's sieve d_ave, whatever grain size the table's DEM used") {
  // A paper-radius table: its mesh coordinate is the DEM grains' d_ave, twice the sieve size (40/70 keeps
  // Table 2's 0.21 mm, so its coordinate is 0.63 mm, not twice 0.316).
  auto a = testing::small_axes();
  a.mesh = {{"40/70", 0.42e-3, 0.84e-3, 0.63e-3},
            {"30/50", 0.60e-3, 1.20e-3, 0.90e-3},
            {"20/40", 0.84e-3, 1.68e-3, 1.26e-3}};
  auto t = testing::make_synthetic_table(a, linear_response);
  t.provenance.grain_size = "paper-radius";
  const surrogate::Surrogate s(std::move(t));
  CHECK(design::analytic_d_ave_m(s, std::string("30/50")) == doctest::Approx(0.45e-3).epsilon(1e-12));
  CHECK(design::analytic_d_ave_m(s, std::string("40/70")) == doctest::Approx(0.316e-3).epsilon(1e-12));
  // At a node the coordinate gives the label's value; between nodes linear in the coordinate.
  CHECK(design::analytic_d_ave_m(s, 0.90e-3) == doctest::Approx(0.45e-3).epsilon(1e-12));
  CHECK(design::analytic_d_ave_m(s, 1.08e-3) == doctest::Approx(0.45e-3 + 0.5 * 0.18e-3).epsilon(1e-12));
  // K: Eq. 6 with the sieve d_ave (k_p ∝ d_ave², a quarter of the DEM-size value), the rest unchanged.
  const design::Conditions c{"30/50", 8.0, 32e9, 50e6};
  const auto p = design::evaluate_at(s, c, 0.9, {});
  const model::Conductivity want = model::evaluate(lin_porosity(50e6), lin_aperture(0.9, 50e6, 32e9), 0.45e-3,
                                                   model::r_over_l_from_tau(0.9));
  CHECK(p.k.k_p == doctest::Approx(want.k_p).epsilon(1e-9));
  CHECK(p.k.K == doctest::Approx(want.K).epsilon(1e-9));
  surrogate::Query q{std::string("30/50"), 8.0, 32e9, std::nullopt, 0.9, 50e6};
  CHECK(design::conductivity_m3(s, q) == doctest::Approx(want.K).epsilon(1e-9));
  q.mesh = 0.90e-3;  // the same node by its coordinate
  CHECK(design::conductivity_m3(s, q) == doctest::Approx(want.K).epsilon(1e-9));

  // A table mesh the catalogue does not know cannot be given a sieve d_ave.
  auto odd = testing::small_axes();
  odd.mesh = {{"16/30", 0.6e-3, 1.2e-3, 0.9e-3}};
  const surrogate::Surrogate so(testing::make_synthetic_table(odd, linear_response));
  CHECK_THROWS_AS(design::analytic_d_ave_m(so, 0.9e-3), std::invalid_argument);
}

TEST_CASE("design::optimum is design::design's tau* and K*, also when the mesh is given as a coordinate") {
  const surrogate::Surrogate s(
      testing::make_synthetic_table(testing::small_axes(), testing::saturating_response));
  for (const double sigma : {12.5e6, 40e6, 55e6}) {
    const auto d = design::design(s, design::Conditions{"30/50", 8.0, 32e9, sigma}, {});
    surrogate::Query q{std::string("30/50"), 8.0, 32e9, std::nullopt, 1.0, sigma};
    const auto o = design::optimum(s, q);
    CHECK(o.tau_star == d.tau_star);
    CHECK(o.K_star_m3 == d.K_star_m3);
    q.mesh = 0.45e-3;  // 30/50's node in testing::paper_meshes()
    const auto oc = design::optimum(s, q);
    CHECK(oc.tau_star == doctest::Approx(d.tau_star).epsilon(1e-9));
    CHECK(oc.K_star_m3 == doctest::Approx(d.K_star_m3).epsilon(1e-12));
  }
}
