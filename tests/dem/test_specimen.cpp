// Specimen builders: BCC lattice geometry, radius-expansion packs, bond installation.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dem_engine/measure.hpp"
#include "dem_engine/specimen.hpp"
#include "dem_fixtures.hpp"

using namespace chanfrac::dem;

namespace {

double min_image(double d, double period) { return period > 0.0 ? d - period * std::round(d / period) : d; }

/// Brute-force pairs with gap ≤ tol (minimum image on periodic axes).
std::size_t pairs_within(const SphereSet& s, double tol, double px = 0.0, double py = 0.0) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const Vec3 d{min_image(s.centres[j].x - s.centres[i].x, px),
                   min_image(s.centres[j].y - s.centres[i].y, py), s.centres[j].z - s.centres[i].z};
      if (norm(d) - s.radii[i] - s.radii[j] <= tol) ++n;
    }
  }
  return n;
}

Material proppant_like() {
  Material m = test::simple_material(0.9, 5e8);
  m.name = "proppant";
  m.contact_modulus = 85e6;
  m.bond_modulus = 85e6;
  return m;
}

}  // namespace

TEST_CASE("BCC lattice constant and periodic extent") {
  const double r = 0.5e-3;
  CHECK(bcc_lattice_constant(r) == doctest::Approx(4 * r / std::sqrt(3.0)));
  const double a = bcc_lattice_constant(r);
  CHECK(bcc_periodic_extent(10.3 * a, r) == doctest::Approx(10 * a));
  CHECK(bcc_periodic_extent(0.4 * a, r) == doctest::Approx(2 * a));
  CHECK_THROWS_AS(bcc_lattice_constant(0.0), std::invalid_argument);
}

TEST_CASE("BCC box: nearest neighbours touch, 8 of them inside, periodic continuity") {
  const double r = 0.5e-3;
  const double a = bcc_lattice_constant(r);
  BccBoxSpec spec;
  spec.radius = r;
  spec.box = {{0, 0, 0}, {4 * a, 4 * a, 5e-3}};
  spec.periodic_x = true;
  spec.periodic_y = true;
  const SphereSet s = bcc_box(spec);
  // 2 sites per cell in x, y; along z the two sublattices from R to 5 mm − R.
  std::size_t nz_c = 0, nz_b = 0;
  for (double z = r; z <= 5e-3 - r; z += a) ++nz_c;
  for (double z = r + a / 2; z <= 5e-3 - r; z += a) ++nz_b;
  CHECK(s.size() == 16 * (nz_c + nz_b));
  for (std::size_t i = 0; i < s.size(); ++i) {
    CHECK(s.centres[i].z - r >= -1e-15);
    CHECK(s.centres[i].z + r <= 5e-3 + 1e-15);
  }
  // Every particle has exactly 8 touching neighbours unless it is in a boundary layer in z, and no pair
  // is closer than 2R (minimum image across the periodic boundaries).
  const double L = 4 * a;
  std::vector<int> touching(s.size(), 0);
  double dmin = 1e9;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const Vec3 d{min_image(s.centres[j].x - s.centres[i].x, L),
                   min_image(s.centres[j].y - s.centres[i].y, L), s.centres[j].z - s.centres[i].z};
      const double dist = norm(d);
      dmin = std::min(dmin, dist);
      if (dist < 2 * r * (1 + 1e-9)) {
        ++touching[i];
        ++touching[j];
      }
    }
  }
  CHECK(dmin == doctest::Approx(2 * r).epsilon(1e-9));
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.centres[i].z > r + a && s.centres[i].z < 5e-3 - r - a) CHECK(touching[i] == 8);
  }
  spec.box.hi.x = 4.2 * a;
  CHECK_THROWS_AS(bcc_box(spec), std::invalid_argument);
}

TEST_CASE("BCC cylinder: spheres inside, solid fraction approaches the BCC value with size") {
  const double r = 0.25e-3;
  BccCylinderSpec spec;
  spec.radius = r;
  spec.cylinder = {0, 0, 5e-3, 0, 10e-3};
  const SphereSet s = bcc_cylinder(spec);
  double v = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    CHECK(std::hypot(s.centres[i].x, s.centres[i].y) + s.radii[i] <= 5e-3 * (1 + 1e-12));
    v += 4.0 / 3.0 * std::numbers::pi * std::pow(s.radii[i], 3);
  }
  const double phi = v / (std::numbers::pi * 25e-6 * 10e-3);
  const double bcc = std::numbers::pi * std::sqrt(3.0) / 8.0;  // 0.680
  CHECK(phi < bcc);
  CHECK(phi > 0.85 * bcc);  // boundary layer loss of a 10-particle-radius-wide sample
  // jitter shrinks radii only, deterministically for a seed
  spec.radius_jitter = 0.1;
  spec.seed = 7;
  const SphereSet j1 = bcc_cylinder(spec), j2 = bcc_cylinder(spec);
  REQUIRE(j1.size() == s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    CHECK(j1.radii[i] == j2.radii[i]);
    CHECK(j1.radii[i] <= r);
    CHECK(j1.radii[i] >= 0.9 * r);
  }
}

TEST_CASE("install_bonds: count equals the brute-force number of pairs within the gap (periodic)") {
  const double r = 0.5e-3;
  const double a = bcc_lattice_constant(r);
  BccBoxSpec spec;
  spec.radius = r;
  spec.box = {{0, 0, 0}, {3 * a, 3 * a, 3e-3}};
  spec.periodic_x = true;
  spec.periodic_y = true;
  spec.radius_jitter = 0.08;  // gaps spread over [0, 0.16 R] for nearest, [0.31 R, ...] for second
  spec.seed = 3;
  const SphereSet s = bcc_box(spec);
  for (double tol : {0.0, 0.05 * r, 0.12 * r, 0.4 * r}) {
    CAPTURE(tol);
    WorldSettings ws;
    ws.box.lo = spec.box.lo;
    ws.box.hi = spec.box.hi;
    ws.box.periodic = {true, true, false};
    World w(ws, {test::simple_material()});
    const std::size_t first = add_spheres(w, s, 0);
    CHECK(first == 0);
    const BondReport rep = install_bonds(w, 0, s.size(), tol);
    const std::size_t expected = pairs_within(s, tol, 3 * a, 3 * a);
    CHECK(rep.bonds == expected);
    CHECK(w.bonds().size() == expected);
    CHECK(rep.particles == s.size());
    CHECK(rep.coordination == doctest::Approx(2.0 * double(expected) / double(s.size())));
    // idempotent: installing again adds nothing
    CHECK(install_bonds(w, 0, s.size(), tol).bonds == 0);
  }
}

TEST_CASE("install_bonds: only inside the group and between equal materials") {
  WorldSettings ws;
  World w(ws, {test::simple_material(), test::simple_material()});
  w.add_particle({0, 0, 0}, 1e-3, 0);
  w.add_particle({2e-3, 0, 0}, 1e-3, 0);
  w.add_particle({4e-3, 0, 0}, 1e-3, 1);
  w.add_particle({6e-3, 0, 0}, 1e-3, 1);
  const BondReport rep = install_bonds(w, 1, 3, 1e-6);
  CHECK(rep.bonds == 1);  // 2–3 only: 0 is outside, 1–2 differ in material
  CHECK(rep.bonded_particles == 2);
  CHECK_THROWS_AS(install_bonds(w, 2, 5, 0.0), std::invalid_argument);
}

namespace {

/// Largest pair overlap of a sphere set by brute force [m].
double worst_overlap(const SphereSet& s) {
  double worst = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      worst = std::max(worst, s.radii[i] + s.radii[j] - norm(s.centres[j] - s.centres[i]));
    }
  }
  return worst;
}

double volume_fraction(const PackResult& p) {
  double v = 0.0;
  for (double rr : p.spheres.radii) v += 4.0 / 3.0 * std::numbers::pi * rr * rr * rr;
  return v / p.container_volume;
}

}  // namespace

TEST_CASE("radius expansion: cylinder pack hits the target solid fraction with overlaps <= 1 % r_mean") {
  PackSpec spec;
  spec.threads = 1;  // one thread: the machine is shared, OpenMP teams on busy cores crawl
  spec.container = PackContainer::kCylinder;
  spec.cylinder = {0, 0, 2.5e-3, 0, 3e-3};
  spec.r_min = 0.3e-3;
  spec.r_max = 0.6e-3;
  spec.material = proppant_like();
  spec.seed = 11;
  for (double target : {0.377, 0.503}) {
    CAPTURE(target);
    spec.target_solid_fraction = target;
    const PackResult p = pack_by_radius_expansion(spec);
    CHECK(p.container_volume == doctest::Approx(std::numbers::pi * 6.25e-6 * 3e-3));
    CHECK(volume_fraction(p) == doctest::Approx(p.solid_fraction));
    CHECK(std::abs(p.solid_fraction - target) <= 0.005 * target);
    CHECK(p.converged);
    CHECK(worst_overlap(p.spheres) <= 0.01 * p.mean_radius);
    const double rw = 2.5e-3 * std::sqrt(std::numbers::pi / (32 * std::tan(std::numbers::pi / 32)));
    for (std::size_t i = 0; i < p.spheres.size(); ++i) {
      const Vec3& c = p.spheres.centres[i];
      // inside the 32-gon mould (circumradius rw / cos(π/32)) up to the overlap tolerance
      CHECK(std::hypot(c.x, c.y) + p.spheres.radii[i] <=
            rw / std::cos(std::numbers::pi / 32) + 0.01 * p.mean_radius);
      CHECK(c.z - p.spheres.radii[i] >= -0.01 * p.mean_radius);
      CHECK(c.z + p.spheres.radii[i] <= 3e-3 + 0.01 * p.mean_radius);
    }
  }
  // same seed ⇒ same pack; another seed ⇒ another pack
  spec.target_solid_fraction = 0.45;
  const PackResult a = pack_by_radius_expansion(spec), b = pack_by_radius_expansion(spec);
  REQUIRE(a.spheres.size() == b.spheres.size());
  for (std::size_t i = 0; i < a.spheres.size(); ++i) CHECK(a.spheres.centres[i] == b.spheres.centres[i]);
  spec.seed = 12;
  const PackResult c = pack_by_radius_expansion(spec);
  CHECK(!(c.spheres.centres[0] == a.spheres.centres[0]));
}

TEST_CASE("radius expansion: dense box pack (40/70 radii, 0.55) converges; bonds match brute force") {
  PackSpec spec;
  spec.threads = 1;
  spec.container = PackContainer::kBox;
  spec.box = {{0, 0, 0}, {4e-3, 4e-3, 3e-3}};
  spec.r_min = 0.21e-3;
  spec.r_max = 0.42e-3;
  spec.target_solid_fraction = 0.55;
  spec.material = proppant_like();
  spec.seed = 1;
  const PackResult p = pack_by_radius_expansion(spec);
  CHECK(std::abs(p.solid_fraction - 0.55) <= 0.005 * 0.55);
  CAPTURE(p.max_overlap / p.mean_radius);
  CAPTURE(p.unbalanced_ratio);
  CHECK(p.converged);
  CHECK(worst_overlap(p.spheres) <= 0.01 * p.mean_radius);
  // The pack in a World with the real material (friction restored): bonds between close pairs.
  World w(WorldSettings{}, {spec.material});
  add_spheres(w, p.spheres, 0);
  const double tol = 0.05 * p.mean_radius;
  const BondReport rep = install_bonds(w, 0, p.spheres.size(), tol);
  CHECK(rep.bonds == pairs_within(p.spheres, tol));
  CHECK(rep.coordination > 3.0);
  CHECK(w.materials()[0].friction == doctest::Approx(0.9));
}

TEST_CASE("radius expansion in a periodic slab (uniform layer): target met, no overlap across the period") {
  const double side = 6e-3, height = 2e-3;
  const PackSpec spec = layer_pack_spec(side, height, 0.21e-3, 0.42e-3, 0.5, proppant_like(),
                                        {.growth_stages = 6, .relax_ratio = 1e-2, .threads = 1, .seed = 3});
  CHECK(spec.container == PackContainer::kPeriodicSlab);
  CHECK(mould_walls(spec, 0.0).size() == 2);  // floor and lid only
  const PackResult p = pack_by_radius_expansion(spec);
  CHECK(p.container_volume == doctest::Approx(side * side * height).epsilon(1e-14));
  CHECK(std::abs(p.solid_fraction - 0.5) <= 0.005 * 0.5);
  CHECK(volume_fraction(p) == doctest::Approx(p.solid_fraction).epsilon(1e-12));
  CHECK(p.converged);
  // Overlaps by the minimum image in x and y: the pack is periodic, not a box with side walls.
  double worst = 0.0, z_lo = 1.0, z_hi = -1.0;
  bool crossed = false;  // some grain reaches across x or y = ±side/2
  const SphereSet& sp = p.spheres;
  for (std::size_t i = 0; i < sp.size(); ++i) {
    z_lo = std::min(z_lo, sp.centres[i].z - sp.radii[i]);
    z_hi = std::max(z_hi, sp.centres[i].z + sp.radii[i]);
    const double ex = 0.5 * side - std::abs(sp.centres[i].x), ey = 0.5 * side - std::abs(sp.centres[i].y);
    crossed = crossed || std::min(ex, ey) < 0.5 * sp.radii[i];
    for (std::size_t j = i + 1; j < sp.size(); ++j) {
      Vec3 d = sp.centres[j] - sp.centres[i];
      d.x -= side * std::round(d.x / side);
      d.y -= side * std::round(d.y / side);
      worst = std::max(worst, sp.radii[i] + sp.radii[j] - norm(d));
    }
  }
  CHECK(worst <= 0.01 * p.mean_radius);
  CHECK(crossed);
  CHECK(z_lo >= -0.01 * p.mean_radius);  // between the floor and the lid
  CHECK(z_hi <= height + 0.01 * p.mean_radius);
}

TEST_CASE("radius expansion above the mould's jamming fraction: target met, overlap reported honestly") {
  PackSpec spec;
  spec.threads = 1;
  spec.container = PackContainer::kCylinder;
  spec.cylinder = {0, 0, 2.5e-3, 0, 3e-3};
  spec.r_min = 0.3e-3;
  spec.r_max = 0.6e-3;
  spec.target_solid_fraction = 0.629;
  spec.material = proppant_like();
  spec.seed = 2;
  const PackResult p = pack_by_radius_expansion(spec);
  CHECK(std::abs(p.solid_fraction - 0.629) <= 0.005 * 0.629);
  CHECK(p.max_overlap == doctest::Approx(worst_overlap(p.spheres)).epsilon(1e-9));
  CHECK(p.converged == (p.max_overlap <= 0.01 * p.mean_radius && p.max_wall_overlap <= 0.01 * p.mean_radius &&
                        p.unbalanced_ratio < spec.relax_ratio));
}

TEST_CASE("radius expansion: bad specs name the field") {
  PackSpec spec;
  spec.cylinder = {0, 0, 2.5e-3, 0, 3e-3};
  spec.r_min = 0.3e-3;
  spec.r_max = 0.2e-3;
  spec.material = proppant_like();
  CHECK_THROWS_WITH_AS(pack_by_radius_expansion(spec), doctest::Contains("r_max"), std::invalid_argument);
  spec.r_max = 0.6e-3;
  spec.target_solid_fraction = 0.7;
  CHECK_THROWS_WITH_AS(pack_by_radius_expansion(spec), doctest::Contains("target_solid_fraction"),
                       std::invalid_argument);
  spec.target_solid_fraction = 0.5;
  spec.mould_walls = 12;
  CHECK_THROWS_WITH_AS(pack_by_radius_expansion(spec), doctest::Contains("mould_walls"),
                       std::invalid_argument);
}
