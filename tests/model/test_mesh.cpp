// The proppant mesh catalogue (model/mesh.hpp): sieve diameters of DESIGN.md §3, label lookup, the two
// DEM grain-size readings of the paper's Table 2.
#include <doctest/doctest.h>

#include <string>

#include "expect_invalid.hpp"
#include "model/mesh.hpp"

namespace m = chanfrac::model;
using chanfrac::test::check_invalid;

TEST_CASE("catalogue: API RP 19C / ISO 13503-2 sieve diameters, d_ave = (d_min + d_max)/2") {
  REQUIRE(m::proppant_meshes().size() == 3);
  struct Want {
    const char* label;
    double d_min_mm, d_max_mm;
  };
  for (const Want w : {Want{"20/40", 0.42, 0.84}, Want{"30/50", 0.30, 0.60}, Want{"40/70", 0.212, 0.42}}) {
    CAPTURE(w.label);
    const m::ProppantMesh& pm = m::proppant_mesh(w.label);
    CHECK(pm.label == w.label);
    CHECK(pm.d_min_m() == doctest::Approx(w.d_min_mm * 1e-3).epsilon(1e-12));
    CHECK(pm.d_max_m() == doctest::Approx(w.d_max_mm * 1e-3).epsilon(1e-12));
    CHECK(m::d_ave_m(w.label) == doctest::Approx(0.5 * (w.d_min_mm + w.d_max_mm) * 1e-3).epsilon(1e-12));
  }
  CHECK(m::d_ave_m("20/40") == doctest::Approx(0.63e-3).epsilon(1e-12));
  CHECK(m::d_ave_m("30/50") == doctest::Approx(0.45e-3).epsilon(1e-12));
  double prev = 0.0;
  for (const m::ProppantMesh& pm : m::proppant_meshes()) {  // finest first
    CHECK(pm.d_ave_m() > prev);
    prev = pm.d_ave_m();
  }
  CHECK(m::proppant_mesh_labels() == "40/70, 30/50, 20/40");
}

TEST_CASE("catalogue: lookup by label; an unknown label names it and the allowed labels") {
  CHECK(m::is_proppant_mesh("30/50"));
  CHECK_FALSE(m::is_proppant_mesh("16/30"));
  CHECK_FALSE(m::is_proppant_mesh("20-40"));
  check_invalid([] { m::proppant_mesh("16/30"); }, {"\"16/30\"", "40/70, 30/50, 20/40"});
  check_invalid([] { m::d_ave_m(""); }, {"\"\"", "40/70, 30/50, 20/40"});
}

TEST_CASE("grain-size readings: paper-radius grains are twice Table 2's numbers, sieve-diameter the sieve") {
  CHECK(m::grain_size_from_name("paper-radius") == m::GrainSize::paper_radius);
  CHECK(m::grain_size_from_name("sieve-diameter") == m::GrainSize::sieve_diameter);
  for (const auto g : {m::GrainSize::paper_radius, m::GrainSize::sieve_diameter}) {
    CHECK(m::grain_size_from_name(m::grain_size_name(g)) == g);
  }
  check_invalid([] { m::grain_size_from_name("radius"); }, {"\"radius\"", "paper-radius, sieve-diameter"});

  // Table 2: "Particle radius (D/2)" 0.21-0.42, 0.3-0.6, 0.42-0.84 mm.
  const auto r4070 = m::dem_grain_diameters(m::proppant_mesh("40/70"), m::GrainSize::paper_radius);
  CHECK(r4070.d_min_m == 0.42e-3);  // bit-exact: the committed store's spec hashes depend on it
  CHECK(r4070.d_max_m == 0.84e-3);
  const auto r2040 = m::dem_grain_diameters(m::proppant_mesh("20/40"), m::GrainSize::paper_radius);
  CHECK(r2040.d_min_m == doctest::Approx(0.84e-3).epsilon(1e-15));
  CHECK(r2040.d_max_m == doctest::Approx(1.68e-3).epsilon(1e-15));
  for (const m::ProppantMesh& pm : m::proppant_meshes()) {
    const auto s = m::dem_grain_diameters(pm, m::GrainSize::sieve_diameter);
    CHECK(s.d_min_m == doctest::Approx(pm.d_min_m()).epsilon(1e-15));
    CHECK(s.d_max_m == doctest::Approx(pm.d_max_m()).epsilon(1e-15));
    // paper-radius: about twice the sieve size (exactly twice but for 40/70's 0.21 vs 0.212 mm).
    const auto p = m::dem_grain_diameters(pm, m::GrainSize::paper_radius);
    CHECK(0.5 * (p.d_min_m + p.d_max_m) == doctest::Approx(2.0 * pm.d_ave_m()).epsilon(0.005));
  }
}
