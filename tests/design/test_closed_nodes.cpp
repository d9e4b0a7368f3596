// Schema-3 reading in design (docs/formats.md "Node states", "the conventional reference"): a closed node
// is K = 0 and K falls continuously to it; a closed node outside the query's cell only shortens the window;
// the conventional reference comes from the table's /conventional grid; the bootstrap resamples seeds.
// Hand-built tables on the synthetic response, checked against closed forms and the model's functions.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include "design/design.hpp"
#include "design/recommend.hpp"
#include "design/uncertainty.hpp"
#include "design/well_production.hpp"
#include "model/conductivity.hpp"
#include "model/mesh.hpp"
#include "support/synthetic_table.hpp"

using namespace chanfrac;
using surrogate::Field;
using surrogate::Query;

namespace {

/// tiny_axes (τ 0.3, 1, 2.5; σ 10, 25, 40, 60 MPa) with τ 0.3 closed from σ 40 MPa at every (mesh, c, E).
surrogate::Table closed_table() {
  surrogate::Table t = testing::make_synthetic_table(testing::tiny_axes(), testing::plausible_response);
  const auto s = t.axes.shape();
  for (std::size_t im = 0; im < s[0]; ++im)
    for (std::size_t ic = 0; ic < s[1]; ++ic)
      for (std::size_t ie = 0; ie < s[2]; ++ie)
        for (std::size_t is = 2; is < s[4]; ++is) {
          const std::size_t n = t.axes.index(im, ic, ie, 0, is);
          t.valid[n] = 0;
          t.closed[n] = 1;
          for (auto& f : t.values) f[n] = std::numeric_limits<double>::quiet_NaN();
          t.seeds[n] = 0;
        }
  return t;
}

Query at(double tau, double sigma_Pa) {
  return Query{.mesh = std::string("30/50"),
               .concentration_kg_m2 = 6.0,
               .modulus_Pa = 28e9,
               .lambda = std::nullopt,
               .tau = tau,
               .stress_Pa = sigma_Pa};
}

/// K at a node of `t` from its fields (the model at the sieve d_ave).
double node_K(const surrogate::Table& t, std::size_t it, std::size_t is) {
  const std::size_t n = t.axes.index(0, 0, 0, it, is);
  return model::evaluate(t.at(Field::porosity, n), t.at(Field::channel_aperture, n), model::d_ave_m("30/50"),
                         model::r_over_l_from_tau(t.axes.tau[it]))
      .K;
}

}  // namespace

TEST_CASE("a closed node reads K = 0, and K falls continuously to 0 inside the closed cell") {
  const surrogate::Table t = closed_table();
  const surrogate::Surrogate s(t);
  // At the closed node itself: exactly 0; at the open node of the same cell: the model's K there.
  CHECK(design::conductivity_m3(s, at(0.3, 40e6)) == 0.0);
  CHECK(design::conductivity_m3(s, at(0.3, 60e6)) == 0.0);
  const double K1 = node_K(t, 1, 2);
  CHECK(design::conductivity_m3(s, at(1.0, 40e6)) == doctest::Approx(K1).epsilon(1e-14));
  // Into the cell [0.3, 1] at σ 40: between 0 and K1 (Steffen does not overshoot), rising, and → 0 at 0.3.
  double last = 0.0;
  for (int i = 1; i < 50; ++i) {
    const double tau = 0.3 + 0.7 * i / 50.0;
    const double K = design::conductivity_m3(s, at(tau, 40e6));
    CAPTURE(tau);
    CHECK(K > last);
    CHECK(K < K1);
    last = K;
  }
  const double near = design::conductivity_m3(s, at(0.3 + 1e-7, 40e6));
  CHECK(near >= 0.0);
  CHECK(near < 1e-5 * K1);
  // Off-node in σ as well (a cell with two closed corners): still between 0 and the open corners' K.
  const double mid = design::conductivity_m3(s, at(0.5, 32.5e6));
  CHECK(mid > 0.0);
  CHECK(mid < std::max(node_K(t, 1, 1), node_K(t, 1, 2)));
  // The fields themselves are undefined there, and the surrogate says why.
  const surrogate::Value phi = s.evaluate(Field::porosity, at(0.5, 40e6));
  CHECK(phi.closed_cell);
  CHECK(std::isnan(phi.value));
}

TEST_CASE("a closed node outside the query's cell shortens the window: fields as on the table without it") {
  const surrogate::Table t = closed_table();
  const surrogate::Surrogate s(t);
  // The same grid without τ 0.3: the Steffen window on [1, 2.5] then has the end-secant rule at τ 1.
  surrogate::Axes ax = t.axes;
  ax.tau = {1.0, 2.5};
  const surrogate::Surrogate cut(testing::make_synthetic_table(ax, testing::plausible_response));
  for (const double tau : {1.2, 1.7, 2.3}) {
    for (const double sigma : {40e6, 50e6}) {
      const surrogate::Value v = s.evaluate(Field::channel_aperture, at(tau, sigma));
      CHECK_FALSE(v.closed_cell);
      CHECK(v.value ==
            doctest::Approx(cut.evaluate(Field::channel_aperture, at(tau, sigma)).value).epsilon(1e-14));
    }
  }
  // Where τ 0.3 is open (σ 10, 25) nothing changes: the full window is read, as in a table with no closed
  // node.
  const surrogate::Table full =
      testing::make_synthetic_table(testing::tiny_axes(), testing::plausible_response);
  const surrogate::Surrogate f(full);
  CHECK(s.evaluate(Field::channel_aperture, at(1.7, 10e6)).value ==
        f.evaluate(Field::channel_aperture, at(1.7, 10e6)).value);
}

TEST_CASE(
    "design on a table with closed nodes: the closed cell is unstable, the optimum lies in the open part") {
  const surrogate::Surrogate s(closed_table());
  const design::Conditions c{
      .mesh = "30/50", .concentration_kg_m2 = 6.0, .modulus_Pa = 28e9, .stress_Pa = 40e6};
  const design::Result r = design::design(s, c, {});
  CHECK(r.tau_star > 0.3);
  CHECK(r.curve.front().closed);
  CHECK(r.curve.front().k.K == 0.0);
  CHECK(design::stability_margin(r.curve.front(), model::d_ave_m("30/50"), {}) < 0.0);
  CHECK_FALSE(r.curve.back().closed);
}

namespace {

/// A conventional grid on the table's mesh, c, E, σ at τ {0.5, 1.5}: porosity 0.32 − 0.001 σ/MPa, thickness
/// (1 + τ) mm / (1 + σ/100 MPa); the 30/50, c 6, E 28 layer at τ 0.5 closed from σ 60 MPa.
surrogate::Table with_conventional(surrogate::Table t) {
  surrogate::ConventionalGrid g;
  g.axes = t.axes;
  g.axes.tau = {0.5, 1.5};
  const std::size_t m = g.axes.size();
  g.porosity.resize(m);
  g.thickness.resize(m);
  g.porosity_spread.assign(m, 0.0);
  g.thickness_spread.assign(m, 0.0);
  g.valid.assign(m, 1);
  g.closed.assign(m, 0);
  g.seeds.assign(m, 1);
  const auto s = g.axes.shape();
  for (std::size_t im = 0; im < s[0]; ++im)
    for (std::size_t ic = 0; ic < s[1]; ++ic)
      for (std::size_t ie = 0; ie < s[2]; ++ie)
        for (std::size_t it = 0; it < s[3]; ++it)
          for (std::size_t is = 0; is < s[4]; ++is) {
            const std::size_t n = g.axes.index(im, ic, ie, it, is);
            const double sigma = g.axes.stress_Pa[is];
            g.porosity[n] = 0.32 - 0.001 * sigma / 1e6;
            g.thickness[n] = (1.0 + g.axes.tau[it]) * 1e-3 / (1.0 + sigma / 100e6);
          }
  const std::size_t shut = g.axes.index(0, 0, 0, 0, 3);
  g.valid[shut] = 0;
  g.closed[shut] = 1;
  g.porosity[shut] = g.thickness[shut] = std::numeric_limits<double>::quiet_NaN();
  t.conventional = std::move(g);
  return t;
}

}  // namespace

TEST_CASE("the conventional reference comes from the table: K_conv = model::conventional_conductivity") {
  const surrogate::Surrogate s(
      with_conventional(testing::make_synthetic_table(testing::tiny_axes(), testing::plausible_response)));
  const design::Conditions c{
      .mesh = "30/50", .concentration_kg_m2 = 6.0, .modulus_Pa = 28e9, .stress_Pa = 25e6};
  std::string why;
  const auto p = design::conventional_pack_from_table(s, c, 1.5, false, why);
  REQUIRE(p.has_value());
  CHECK(p->from_table);
  CHECK(p->areal_mass_kg_m2 == doctest::Approx(6.0 * 1.5 / 2.5));
  CHECK(p->porosity == doctest::Approx(0.32 - 0.025).epsilon(1e-14));
  CHECK(p->thickness_m == doctest::Approx(2.5e-3 / 1.25).epsilon(1e-14));
  CHECK(
      p->K_m3 ==
      doctest::Approx(model::conventional_conductivity(0.295, 2e-3, model::d_ave_m("30/50"))).epsilon(1e-13));
  // Between the conventional τ nodes: the thickness is linear in τ there (two nodes).
  const auto q = design::conventional_pack_from_table(s, c, 1.0, false, why);
  REQUIRE(q.has_value());
  CHECK(q->thickness_m == doctest::Approx(2e-3 / 1.25).epsilon(1e-13));
  // A crushed layer node: K_conv = 0 there.
  const design::Conditions deep{
      .mesh = "30/50", .concentration_kg_m2 = 6.0, .modulus_Pa = 28e9, .stress_Pa = 60e6};
  const auto z = design::conventional_pack_from_table(s, deep, 0.5, false, why);
  REQUIRE(z.has_value());
  CHECK(z->K_m3 == 0.0);
  // Outside its τ axis: no table value, and the reason.
  CHECK_FALSE(design::conventional_pack_from_table(s, c, 2.0, false, why).has_value());
  CHECK(why.find("does not hold") != std::string::npos);
  // A table without the grid: the reason is that.
  const surrogate::Surrogate plain(
      testing::make_synthetic_table(testing::tiny_axes(), testing::plausible_response));
  CHECK_FALSE(design::conventional_pack_from_table(plain, c, 1.5, false, why).has_value());
  CHECK(why == "the table has no conventional reference");
}

namespace {

/// tiny_axes with two seeds per node stored: seed values mean ± d (d = 5 % of the mean for φ and w_f).
surrogate::Table with_seeds(double d) {
  surrogate::Table t = testing::make_synthetic_table(testing::tiny_axes(), testing::plausible_response);
  const std::size_t n = t.axes.size();
  t.per_seed.seeds = {1, 2};
  for (auto& v : t.per_seed.values) v.assign(2 * n, 0.0);
  t.per_seed.state.assign(2 * n, static_cast<unsigned char>(surrogate::SeedCode::open));
  for (std::size_t f = 0; f < surrogate::field_count; ++f) {
    for (std::size_t i = 0; i < n; ++i) {
      const double m = t.values[f][i];
      const bool moves =
          f == static_cast<int>(Field::porosity) || f == static_cast<int>(Field::channel_aperture);
      t.per_seed.values[f][2 * i] = m * (1.0 - (moves ? d : 0.0));
      t.per_seed.values[f][2 * i + 1] = m * (1.0 + (moves ? d : 0.0));
      t.spread[f][i] = moves ? 0.05 * m * std::sqrt(2.0) : 0.0;  // a spread the seeds do not have when d = 0
      t.seeds[i] = 2;
    }
  }
  return t;
}

}  // namespace

TEST_CASE("intervals resample the stored seeds when the table has them (not the mean and spread)") {
  const design::Conditions c{
      .mesh = "30/50", .concentration_kg_m2 = 6.0, .modulus_Pa = 28e9, .stress_Pa = 25e6};
  design::Options o;
  o.samples = 16;
  const design::UncertaintyOptions u{.replicates = 20, .seed = 7, .coverage = 0.9};
  const surrogate::Surrogate s(with_seeds(0.05));
  const design::Uncertainty a = design::seed_uncertainty(s, c, o, u);
  CHECK(a.method == std::string(design::uncertainty_seed_method_text));
  CHECK(a.K_star_m3.width() > 0.0);
  // Identical seeds: the resampled means never move, though the stored spread is large.
  const design::Uncertainty z = design::seed_uncertainty(surrogate::Surrogate(with_seeds(0.0)), c, o, u);
  CHECK(z.K_star_m3.width() == 0.0);
  // Without per-seed values the parametric bootstrap on the spread runs, and moves.
  surrogate::Table no_seeds = with_seeds(0.0);
  no_seeds.per_seed = {};
  const design::Uncertainty p = design::seed_uncertainty(surrogate::Surrogate(no_seeds), c, o, u);
  CHECK(p.method == std::string(design::uncertainty_method_text));
  CHECK(p.K_star_m3.width() > 0.0);
}

TEST_CASE(
    "intervals on a schema-3 table with per-seed values in both grids (as `campaign assemble` writes)") {
  // The replicates keep the node values only; the conventional grid's per-seed values must go with the
  // main grid's (the v2 partial table failed every well with "conventional per-seed porosity has ...
  // entries, axes need 0"). The conventional reference does not enter τ*, the band or K*: the intervals
  // equal those of the same table without it.
  const design::Conditions c{
      .mesh = "30/50", .concentration_kg_m2 = 6.0, .modulus_Pa = 28e9, .stress_Pa = 25e6};
  design::Options o;
  o.samples = 16;
  const design::UncertaintyOptions u{.replicates = 20, .seed = 7, .coverage = 0.9};
  surrogate::Table t = with_conventional(with_seeds(0.05));
  surrogate::ConventionalGrid& g = *t.conventional;
  const std::size_t m = g.axes.size();
  g.seed_porosity.resize(2 * m);
  g.seed_thickness.resize(2 * m);
  g.seed_state.resize(2 * m);
  for (std::size_t k = 0; k < m; ++k)
    for (std::size_t s = 0; s < 2; ++s) {
      g.seed_porosity[2 * k + s] = g.porosity[k];
      g.seed_thickness[2 * k + s] = g.thickness[k];
      g.seed_state[2 * k + s] =
          static_cast<unsigned char>(g.valid[k] ? surrogate::SeedCode::open : surrogate::SeedCode::closed);
    }
  const surrogate::Surrogate with(t);
  REQUIRE(with.has_conventional());
  const design::Uncertainty a = design::seed_uncertainty(with, c, o, u);
  const design::Uncertainty b = design::seed_uncertainty(surrogate::Surrogate(with_seeds(0.05)), c, o, u);
  CHECK(a.method == std::string(design::uncertainty_seed_method_text));
  CHECK(a.K_star_m3.lo == b.K_star_m3.lo);
  CHECK(a.K_star_m3.hi == b.K_star_m3.hi);
  CHECK(a.tau_star.lo == b.tau_star.lo);
  CHECK(a.tau_star.hi == b.tau_star.hi);
  // A table whose seeds give no spread (one open seed per node) takes the parametric bootstrap: the same
  // copy rule.
  surrogate::Table one = t;
  auto& phi = one.per_seed.values[static_cast<int>(Field::porosity)];
  for (std::size_t i = 0; i < phi.size(); i += 2) phi[i] = std::numeric_limits<double>::quiet_NaN();
  const design::Uncertainty p = design::seed_uncertainty(surrogate::Surrogate(one), c, o, u);
  CHECK(p.method == std::string(design::uncertainty_method_text));
  CHECK(p.K_star_m3.width() > 0.0);
}
