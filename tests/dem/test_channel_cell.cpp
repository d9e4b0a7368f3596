// Channel-cell scenario (dem_engine/scenario_channel_cell.hpp): Eq. 5 geometry and lattice rounding,
// the periodic plates, the pillar's solid fraction, servo equilibrium, closure with stress, the initial
// aperture, determinism (seed, threads). The DEM runs use the coarse "ci" resolution.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem_engine/cell_geometry.hpp"
#include "dem_engine/material_file.hpp"
#include "dem_engine/scenario_channel_cell.hpp"
#include "dem_engine/specimen.hpp"
#include "dem_engine/world.hpp"

using namespace chanfrac::dem;

namespace {

/// The "ci" resolution (data/dem/cell-ci.toml): R_rock = 1 mm, 3-layer plates, loose unbalanced ratio.
ChannelCellSpec ci_spec() {
  const auto set = load_materials(std::string(CHANFRAC_SOURCE_DIR) + "/data/materials/paper.mat");
  ChannelCellSpec s;
  s.rock = find_material(set, "rock");
  s.proppant = find_material(set, "proppant");
  s.tau = 0.75;
  s.rock_radius = 1e-3;
  s.plate_layers = 3;
  s.unbalanced_threshold = 1e-2;
  s.max_steps_per_stage = 20000;
  s.stages = {2.5e6, 5e6};
  s.pack_growth_stages = 6;
  s.pack_relax_ratio = 1e-2;
  s.pack_max_steps_per_stage = 5000;
  s.pack_max_final_steps = 20000;
  s.threads = 1;
  s.seed = 1;
  return s;
}

/// Nearest-neighbour census of the rock lattice taken from the World before loading.
struct LatticeCensus {
  std::size_t rock = 0;
  std::size_t with4 = 0, with8 = 0, other = 0;
  double max_wall_gap = 0.0;
};

struct CiRun {
  ChannelCellResult result;
  LatticeCensus census;
};

/// One ci run shared by the tests that only read it (the DEM run is the expensive part).
const CiRun& ci_run() {
  static const CiRun run = [] {
    CiRun r;
    const ChannelCellSpec s = ci_spec();
    r.result = run_channel_cell(s, [&](const ChannelCellProgress& p) {
      if (!p.stage_done || p.done_stage->target_stress != 0.0) return;
      // Before loading: every rock particle's neighbours at exactly 2R (minimum image across the
      // periodic boundary): 8 inside a plate, 4 on a plate's face or back layer.
      const World& w = *p.world;
      const ParticleState& q = w.particles();
      for (std::size_t i = 0; i < q.size(); ++i) {
        if (q.material[i] != 0) continue;
        ++r.census.rock;
        std::size_t n = 0;
        for (std::size_t j = 0; j < q.size(); ++j) {
          if (j == i || q.material[j] != 0) continue;
          if (std::abs(norm(w.separation(i, j)) - 2.0 * s.rock_radius) < 1e-9 * s.rock_radius) ++n;
        }
        if (n == 4) {
          ++r.census.with4;
        } else if (n == 8) {
          ++r.census.with8;
        } else {
          ++r.census.other;
        }
      }
    });
    return r;
  }();
  return run;
}

}  // namespace

TEST_CASE("channel cell: Eq. 5 side and its inverse, lattice rounding, limits") {
  const double r = 5e-3;
  for (double tau : {0.03, 0.3, 0.75, 1.12, 2.0, 3.5}) {
    const double l = channel_cell_side_nominal(tau, r);
    CHECK(channel_cell_tau(l, r) == doctest::Approx(tau).epsilon(1e-12));
    for (double R : {0.2e-3, 0.5e-3, 1e-3}) {
      const double a = bcc_lattice_constant(R);
      const double lb = channel_cell_side(tau, r, R);
      const double n = lb / a;
      CHECK(std::abs(n - std::round(n)) < 1e-9);  // whole lattice constants: the plates tile
      CHECK(lb >= 2.0 * r * (1.0 - 1e-12));
      if (l - 2.0 * r > a) CHECK(std::abs(lb - l) <= 0.5 * a + 1e-12);  // nearest multiple
    }
  }
  // τ of the built cell stays close to the nominal one at the paper's rock size (a ≈ 0.46 mm).
  const double lb = channel_cell_side(0.75, r, 0.2e-3);
  CHECK(channel_cell_tau(lb, r) == doctest::Approx(0.75).epsilon(0.05));
  // The largest τ of Eq. 5 (r/l = 1/2) gives l = 2r.
  const double tau_max = std::numbers::pi / (4.0 - std::numbers::pi);
  CHECK(channel_cell_side_nominal(tau_max, r) == doctest::Approx(2.0 * r));
  CHECK(channel_cell_tau(2.0 * r, r) == doctest::Approx(tau_max));
  CHECK_THROWS_AS((void)channel_cell_side_nominal(0.0, r), std::invalid_argument);
  CHECK_THROWS_AS((void)channel_cell_side_nominal(3.7, r), std::invalid_argument);
  CHECK_THROWS_AS((void)channel_cell_tau(1.9 * r, r), std::invalid_argument);
}

TEST_CASE("channel cell: fixed-side geometry, r = l sqrt(tau / (pi (1 + tau))) (inverse of Eq. 5)") {
  const double pi = std::numbers::pi;
  const double l = 13.54e-3;
  // Closed forms: τ = 1 ⇒ r = l / √(2π); τ = 0.75 ⇒ r = l √(3 / (7π)); τ_max ⇒ r = l/2.
  CHECK(pillar_radius_from_side(1.0, l) == doctest::Approx(l / std::sqrt(2.0 * pi)).epsilon(1e-15));
  CHECK(pillar_radius_from_side(0.75, l) == doctest::Approx(l * std::sqrt(3.0 / (7.0 * pi))).epsilon(1e-15));
  CHECK(pillar_radius_from_side(pi / (4.0 - pi), l) == doctest::Approx(0.5 * l).epsilon(1e-12));
  // The paper's reading (§4.3): l = 13.54 mm gives r = 5 mm at τ 0.75 (to the 0.01 mm of its l).
  CHECK(std::abs(pillar_radius_from_side(0.75, l) - 5e-3) < 0.01e-3);
  for (double tau : {0.1, 0.3, 0.75, 1.12, 2.5}) {
    CAPTURE(tau);
    const double r = pillar_radius_from_side(tau, l);
    CHECK(channel_cell_tau(l, r) == doctest::Approx(tau).epsilon(1e-13));           // Eq. 5 back
    CHECK(channel_cell_side_nominal(tau, r) == doctest::Approx(l).epsilon(1e-15));  // the other inverse
  }
  CHECK_THROWS_AS((void)pillar_radius_from_side(0.75, 0.0), std::invalid_argument);
  CHECK_THROWS_AS((void)pillar_radius_from_side(3.7, l), std::invalid_argument);
  // The spec's nominal cell under both geometries.
  ChannelCellSpec s = ci_spec();
  s.tau = 0.3;
  const NominalCell radius = channel_cell_nominal(s);
  CHECK(radius.pillar_radius == s.pillar_radius);
  CHECK(radius.side == channel_cell_side_nominal(0.3, s.pillar_radius));
  s.geometry = CellGeometry::kFixedSide;
  s.cell_side = l;
  s.pillar_radius = 1.0;  // not used by the fixed-side geometry
  const NominalCell side = channel_cell_nominal(s);
  CHECK(side.side == l);
  CHECK(side.pillar_radius == pillar_radius_from_side(0.3, l));
  CHECK_NOTHROW(validate(s));
  s.cell_side = 0.0;
  CHECK_THROWS_WITH_AS(validate(s), doctest::Contains("cell_side"), std::invalid_argument);
}

TEST_CASE("channel cell: rock radius fitted to the exact cell side of tau (fit_rock_to_cell)") {
  const double r = 5e-3;
  for (double tau : {0.03, 0.3, 0.75, 1.0, 1.25, 1.5, 2.0}) {
    const double l = channel_cell_side_nominal(tau, r);
    for (double R : {0.5e-3, 1e-3}) {
      const double Rf = channel_cell_fitted_rock_radius(tau, r, R);
      const double n = l / bcc_lattice_constant(Rf);
      CAPTURE(tau);
      CAPTURE(R);
      CHECK(std::abs(n - std::round(n)) < 1e-9);  // the plates tile the exact side
      CHECK(std::round(n) == std::max(2.0, std::round(l / bcc_lattice_constant(R))));
      // Within half a lattice constant of the nominal radius, relative a/(2l).
      CHECK(std::abs(Rf - R) / R <= 0.5 * bcc_lattice_constant(R) / l + 1e-12);
    }
  }
  // At R 1 mm the rounded cells of tau 1.0 and 2.0 coincide (tau built 1.433); fitted, they differ.
  CHECK(channel_cell_side(1.0, r, 1e-3) == channel_cell_side(2.0, r, 1e-3));
  CHECK(channel_cell_fitted_rock_radius(1.0, r, 1e-3) != channel_cell_fitted_rock_radius(2.0, r, 1e-3));
}

TEST_CASE("channel cell: spec validation names the field") {
  ChannelCellSpec s = ci_spec();
  s.stages = {5e6, 2.5e6};
  CHECK_THROWS_WITH_AS(validate(s), doctest::Contains("stages[1]"), std::invalid_argument);
  s = ci_spec();
  s.plate_layers = 1;
  CHECK_THROWS_WITH_AS(validate(s), doctest::Contains("plate_layers"), std::invalid_argument);
  s = ci_spec();
  s.concentration = 20.0;  // φ0 = 20 / (2650 × 0.006) = 1.26: impossible
  CHECK_THROWS_WITH_AS(validate(s), doctest::Contains("concentration"), std::invalid_argument);
  s = ci_spec();
  s.servo_tolerance = 0.0;
  CHECK_THROWS_WITH_AS(validate(s), doctest::Contains("servo_tolerance"), std::invalid_argument);
}

TEST_CASE("channel cell: the built cell (periodic plates, pillar solid fraction, initial gap)") {
  const ChannelCellSpec s = ci_spec();
  const CiRun& run = ci_run();
  const ChannelCellResult& r = run.result;
  const double a = bcc_lattice_constant(s.rock_radius);
  const auto n = static_cast<std::size_t>(std::lround(r.cell_side / a));
  CHECK(r.cell_side == doctest::Approx(channel_cell_side(s.tau, s.pillar_radius, s.rock_radius)));
  CHECK(r.tau_actual == doctest::Approx(channel_cell_tau(r.cell_side, s.pillar_radius)));
  // n² sites per layer, L layers per plate, two plates.
  CHECK(r.rock_particles == 2 * static_cast<std::size_t>(s.plate_layers) * n * n);
  // The lattice is continuous across the periodic boundary: every rock sphere touches 8 neighbours
  // (4 on the outer layers), counted with the minimum image; none has any other count.
  CHECK(run.census.rock == r.rock_particles);
  CHECK(run.census.other == 0);
  CHECK(run.census.with4 == 2 * 2 * n * n);
  CHECK(run.census.with8 == 2 * static_cast<std::size_t>(s.plate_layers - 2) * n * n);
  // Bonds between touching nearest neighbours: 4 per pair of adjacent layers and site.
  CHECK(r.rock_bonds == 2 * static_cast<std::size_t>(s.plate_layers - 1) * 4 * n * n);

  // Pillar: solid fraction c/(ρ_s h0) (DESIGN.md concentration reading) and bonds.
  const double phi0 = s.concentration / (s.proppant.density * s.pillar_height);
  CHECK(r.target_solid_fraction == doctest::Approx(phi0).epsilon(1e-12));
  CHECK(r.pack_solid_fraction == doctest::Approx(phi0).epsilon(0.01));
  CHECK(r.proppant_particles > 50);
  CHECK(r.initial_bonds > r.proppant_particles);  // a connected bonded pack (coordination > 2)
  // Measured porosity before loading (exact lens volumes, 81 spheres in the pillar's interior) agrees
  // with the pack's solid fraction to within the sampling spread of small spheres in a small pillar.
  CHECK(r.initial.porosity == doctest::Approx(1.0 - phi0).epsilon(0.2));
  CHECK(r.initial.porosity > 0.3);
  CHECK(r.initial.porosity < 0.6);

  // Before loading the gap is the mould height h0 = w0 everywhere.
  CHECK(std::abs(r.initial.channel_aperture - s.pillar_height) < s.proppant_r_min);
  CHECK(std::abs(r.initial.pillar_aperture - s.pillar_height) < s.proppant_r_min);
  CHECK(std::abs(r.initial.pillar_height - s.pillar_height) < s.proppant_r_min);
  CHECK(r.initial.pillar_radius < s.pillar_radius);
  CHECK(r.initial.pillar_radius > 0.8 * s.pillar_radius);
  REQUIRE(!r.initial.profile.empty());
  for (const auto& p : r.initial.profile) CHECK(std::abs(p.gap - s.pillar_height) < s.proppant_r_min);
  CHECK(r.initial.profile.front().distance == 0.0);
  CHECK(r.initial.profile.back().distance <= 0.5 * r.cell_side + 1e-12);
}

TEST_CASE("channel cell: servo equilibrium at a low stage, closure with stress") {
  const ChannelCellSpec s = ci_spec();
  const ChannelCellResult& r = ci_run().result;
  REQUIRE(r.stages.size() == s.stages.size());
  for (std::size_t k = 0; k < r.stages.size(); ++k) {
    const ChannelCellStage& st = r.stages[k];
    CAPTURE(k);
    CHECK(st.converged);
    CHECK(st.steps < s.max_steps_per_stage);
    CHECK(std::abs(st.platen_stress - s.stages[k]) < s.servo_tolerance * s.stages[k]);
    CHECK(st.unbalanced_ratio < 2.0 * s.unbalanced_threshold);
    // Force balance: the fixed bottom platen carries the same load in equilibrium.
    CHECK(st.bottom_platen_stress == doctest::Approx(s.stages[k]).epsilon(0.03));
  }
  // The fracture closes as the stress grows: w_f(h0) > w_f(2.5 MPa) > w_f(5 MPa), same at the pillar.
  CHECK(r.stages[0].channel_aperture < r.initial.channel_aperture);
  CHECK(r.stages[1].channel_aperture < r.stages[0].channel_aperture);
  CHECK(r.stages[1].pillar_aperture < r.stages[0].pillar_aperture);
  CHECK(r.stages[1].pillar_height < r.stages[0].pillar_height);
  // Cumulative counters never decrease.
  CHECK(r.stages[1].tensile_failures >= r.stages[0].tensile_failures);
  CHECK(r.stages[1].shear_failures >= r.stages[0].shear_failures);
  CHECK(r.total_steps == r.stages[0].steps + r.stages[1].steps);
  CHECK(r.timestep > 0.0);
  CHECK(r.max_density_scale >= 1.0);
}

TEST_CASE("channel cell: same seed gives identical results, also with 2 threads; another seed differs") {
  ChannelCellSpec s = ci_spec();
  s.stages = {2.5e6};
  s.max_steps_per_stage = 1500;  // a capped stage is enough to compare trajectories
  const ChannelCellResult a = run_channel_cell(s);
  const ChannelCellResult b = run_channel_cell(s);
  s.threads = 2;
  const ChannelCellResult c = run_channel_cell(s);
  s.threads = 1;
  s.seed = 2;
  const ChannelCellResult d = run_channel_cell(s);
  for (const ChannelCellResult* x : {&b, &c}) {
    CHECK(x->proppant_particles == a.proppant_particles);
    CHECK(x->initial_bonds == a.initial_bonds);
    CHECK(x->timestep == a.timestep);
    REQUIRE(x->stages.size() == 1);
    const ChannelCellStage& p = a.stages[0];
    const ChannelCellStage& q = x->stages[0];
    CHECK(q.steps == p.steps);
    CHECK(q.platen_stress == p.platen_stress);
    CHECK(q.channel_aperture == p.channel_aperture);
    CHECK(q.pillar_aperture == p.pillar_aperture);
    CHECK(q.porosity == p.porosity);
    CHECK(q.pillar_height == p.pillar_height);
    CHECK(q.pillar_radius == p.pillar_radius);
    CHECK(q.unbalanced_ratio == p.unbalanced_ratio);
  }
  CHECK(d.stages[0].platen_stress != a.stages[0].platen_stress);
  CHECK(d.initial.porosity != a.initial.porosity);
}

TEST_CASE(
    "channel cell: pressure backing loads the top back layer uniformly and the bottom platen carries it") {
  ChannelCellSpec s = ci_spec();
  s.backing = PlateBacking::kPressure;
  // Per stage: the applied forces on the rock particles (the top plate's back layer only).
  std::vector<std::vector<double>> applied;
  const ChannelCellResult r = run_channel_cell(s, [&](const ChannelCellProgress& p) {
    if (!p.stage_done || p.done_stage->target_stress == 0.0) return;
    const ParticleState& q = p.world->particles();
    std::vector<double> f;
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (q.ext_fx[i] != 0.0 || q.ext_fy[i] != 0.0) f.push_back(std::nan(""));  // only normal loads
      if (q.ext_fz[i] != 0.0) f.push_back(q.ext_fz[i]);
      if (q.ext_fz[i] != 0.0) CHECK(q.material[i] == 0);
    }
    applied.push_back(f);
  });
  REQUIRE(r.stages.size() == s.stages.size());
  REQUIRE(applied.size() == s.stages.size());
  const double area = r.cell_side * r.cell_side;
  // The back layer is one of 2 L layers of n² sites: n² particles, each σ l² / n² towards the cell.
  const std::size_t back = r.rock_particles / (2 * static_cast<std::size_t>(s.plate_layers));
  for (std::size_t k = 0; k < r.stages.size(); ++k) {
    const ChannelCellStage& st = r.stages[k];
    CAPTURE(k);
    REQUIRE(applied[k].size() == back);
    double sum = 0.0;
    for (double f : applied[k]) {
      CHECK(f == doctest::Approx(-s.stages[k] * area / static_cast<double>(back)).epsilon(1e-12));
      sum += f;
    }
    CHECK(-sum / area == doctest::Approx(s.stages[k]).epsilon(1e-12));
    CHECK(st.platen_stress == doctest::Approx(s.stages[k]).epsilon(1e-12));  // the applied stress
    CHECK(st.converged);
    // Force balance: the fixed bottom platen carries the applied load in equilibrium.
    CHECK(std::abs(st.bottom_platen_stress - s.stages[k]) < s.servo_tolerance * s.stages[k]);
  }
  CHECK(r.stages[1].channel_aperture < r.stages[0].channel_aperture);
  // The half-space faces have no plate to back.
  s.rock_model = RockModel::kHalfSpace;
  CHECK_THROWS_AS(run_channel_cell(s), std::invalid_argument);
}
