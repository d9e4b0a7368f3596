// Measurement spheres: exact lens volumes and lattice porosities (closed forms of the lattices).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dem_engine/measure.hpp"
#include "dem_engine/specimen.hpp"

using namespace chanfrac::dem;

namespace {

/// Intersection volume by integrating the area of the cross-section π ρ(z)² along the centre line
/// (midpoint rule); independent of the closed form.
double lens_by_quadrature(double big_r, double r, double d) {
  const int n = 200000;
  const double z0 = std::max(-big_r, d - r), z1 = std::min(big_r, d + r);
  if (z1 <= z0) return 0.0;
  const double h = (z1 - z0) / n;
  double v = 0.0;
  for (int k = 0; k < n; ++k) {
    const double z = z0 + (k + 0.5) * h;
    const double a = big_r * big_r - z * z, b = r * r - (z - d) * (z - d);
    v += std::max(0.0, std::min(a, b));
  }
  return std::numbers::pi * v * h;
}

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

/// Simple cubic lattice of touching spheres (spacing 2r), sites (i, j, k)·2r for |i|,|j|,|k| ≤ m.
ParticleState simple_cubic(double r, int m, const Vec3& origin = {}) {
  ParticleState p;
  for (int i = -m; i <= m; ++i) {
    for (int j = -m; j <= m; ++j) {
      for (int k = -m; k <= m; ++k) {
        p.push_back(origin + 2.0 * r * Vec3{double(i), double(j), double(k)}, r, 1.0, 1.0, 0);
      }
    }
  }
  return p;
}

/// FCC lattice with cubic constant a, touching spheres r = a/(2√2), cells |i|,|j|,|k| ≤ m.
ParticleState fcc(double a, int m) {
  ParticleState p;
  const double r = a / (2.0 * std::sqrt(2.0));
  const Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int i = -m; i <= m; ++i) {
    for (int j = -m; j <= m; ++j) {
      for (int k = -m; k <= m; ++k) {
        for (const Vec3& b : basis)
          p.push_back(a * (Vec3{double(i), double(j), double(k)} + b), r, 1.0, 1.0, 0);
      }
    }
  }
  return p;
}

}  // namespace

TEST_CASE("sphere_intersection_volume: closed form against quadrature and the limiting cases") {
  const double big = 1.3, small = 0.7;
  for (double d : {0.61, 0.8, 1.0, 1.4, 1.9}) {
    CAPTURE(d);
    CHECK(sphere_intersection_volume(big, small, d) ==
          doctest::Approx(lens_by_quadrature(big, small, d)).epsilon(1e-6));
    // symmetric in the two radii
    CHECK(sphere_intersection_volume(small, big, d) ==
          doctest::Approx(sphere_intersection_volume(big, small, d)));
  }
  // equal spheres: V = π (4R + d)(2R − d)² / 12
  const double r = 0.5, d = 0.3;
  CHECK(sphere_intersection_volume(r, r, d) ==
        doctest::Approx(std::numbers::pi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12.0));
  // separate, touching, contained, and continuity at the containment boundary d = R − r
  CHECK(sphere_intersection_volume(big, small, 2.5) == 0.0);
  CHECK(sphere_intersection_volume(big, small, big + small) == 0.0);
  CHECK(sphere_intersection_volume(big, small, 0.2) == doctest::Approx(sphere_volume(small)));
  CHECK(sphere_intersection_volume(big, small, 0.6 + 1e-9) ==
        doctest::Approx(sphere_volume(small)).epsilon(1e-6));
  CHECK_THROWS_AS(sphere_intersection_volume(-1.0, 1.0, 0.5), std::invalid_argument);
}

TEST_CASE("simple cubic lattice: measurement-sphere porosity 1 - pi/6 within 1 %") {
  const double r = 1e-3;
  const ParticleState p = simple_cubic(r, 12);
  const double expected = 1.0 - std::numbers::pi / 6.0;  // one sphere (4/3)πr³ per cell (2r)³
  for (const Vec3& c : {Vec3{0, 0, 0}, Vec3{0.37e-3, -0.21e-3, 0.5e-3}}) {
    const double phi = sphere_porosity(p, Box{}, MeasurementSphere{c, 14.0 * r});
    CAPTURE(phi);
    CHECK(phi == doctest::Approx(expected).epsilon(0.01));
  }
  // centre counting would give a different, radius-dependent answer; the exact volume converges
  const double small = sphere_porosity(p, Box{}, MeasurementSphere{{0, 0, 0}, 4.0 * r});
  const double large = sphere_porosity(p, Box{}, MeasurementSphere{{0, 0, 0}, 18.0 * r});
  CHECK(std::abs(large - expected) < std::abs(small - expected) + 1e-3);
}

TEST_CASE("FCC lattice: measurement-sphere porosity 1 - pi/(3 sqrt 2) within 1 %") {
  const double a = 1e-3;
  const ParticleState p = fcc(a, 9);
  const double expected = 1.0 - std::numbers::pi / (3.0 * std::sqrt(2.0));  // 4 spheres of r = a/(2√2) per a³
  const double phi = sphere_porosity(p, Box{}, MeasurementSphere{{0.1e-3, 0.2e-3, 0.05e-3}, 6.0 * a});
  CAPTURE(phi);
  CHECK(phi == doctest::Approx(expected).epsilon(0.01));
}

TEST_CASE("periodic box: images count, results are invariant under lattice translations") {
  const double r = 1e-3, s = 2.0 * r;
  const int cells = 10;
  ParticleState p;
  for (int i = 0; i < cells; ++i) {
    for (int j = 0; j < cells; ++j) {
      for (int k = 0; k < cells; ++k) {
        p.push_back(Vec3{(i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * s}, r, 1.0, 1.0, 0);
      }
    }
  }
  Box box;
  box.lo = {0, 0, 0};
  box.hi = {cells * s, cells * s, cells * s};
  box.periodic = {true, true, false};
  const double rm = 4.5 * r;
  // Interior reference (non-periodic z: keep the sphere well inside in z).
  const Vec3 inner{5.2 * s, 4.7 * s, 5.1 * s};
  const double ref = sphere_porosity(p, box, MeasurementSphere{inner, rm});
  // The same position shifted by lattice vectors so the sphere straddles the x and y boundaries.
  const double wrapped = sphere_porosity(p, box, MeasurementSphere{inner - Vec3{5.0 * s, 4.0 * s, 0.0}, rm});
  const double beyond = sphere_porosity(p, box, MeasurementSphere{inner + Vec3{5.0 * s, 6.0 * s, 0.0}, rm});
  CHECK(wrapped == doctest::Approx(ref).epsilon(1e-12));
  CHECK(beyond == doctest::Approx(ref).epsilon(1e-12));
  // Without periodicity the straddling sphere sees less solid.
  const double open = sphere_porosity(p, Box{}, MeasurementSphere{inner - Vec3{5.0 * s, 4.0 * s, 0.0}, rm});
  CHECK(open > ref + 0.05);
  // A sphere larger than half a period is refused.
  CHECK_THROWS_AS(sphere_porosity(p, box, MeasurementSphere{inner, 0.6 * cells * s}), std::invalid_argument);
}

TEST_CASE("measure_porosity: mean, pooled, stddev and the particle filter") {
  const double r = 1e-3;
  const ParticleState p = simple_cubic(r, 8);
  const std::vector<MeasurementSphere> spheres{
      {{0, 0, 0}, 5 * r}, {{1e-3, 0, 0}, 5 * r}, {{0, 2e-3, 1e-3}, 5 * r}};
  const PorosityMeasurement m = measure_porosity(p, Box{}, spheres);
  REQUIRE(m.per_sphere.size() == 3);
  double mean = 0.0;
  for (double v : m.per_sphere) mean += v / 3.0;
  CHECK(m.mean == doctest::Approx(mean));
  CHECK(m.pooled == doctest::Approx(mean));  // equal radii
  CHECK(m.stddev >= 0.0);
  const PorosityMeasurement none = measure_porosity(p, Box{}, spheres, [](std::size_t) { return false; });
  CHECK(none.mean == doctest::Approx(1.0));
}

TEST_CASE("pillar measurement spheres: 81 spheres inside the footprint and the fit height") {
  PillarSphereLayout l;
  l.centre_x = 1e-3;
  l.centre_y = -2e-3;
  l.pillar_radius = 5e-3;
  l.z_bottom = 1e-3;
  l.height = 6e-3;
  l.requested_radius = 7 * 0.63e-3;  // 7 × a 20/40 mean radius: larger than the layers allow
  l.fit_height = 4e-3;
  const auto s = pillar_measurement_spheres(l);
  REQUIRE(s.size() == 81);
  const double rs = pillar_measurement_radius(l);
  CHECK(rs == doctest::Approx(4e-3 / 6.0));
  for (const auto& m : s) {
    CHECK(m.radius == rs);
    const double rho = std::hypot(m.centre.x - l.centre_x, m.centre.y - l.centre_y);
    CHECK(rho + m.radius <= l.pillar_radius * (1 + 1e-12));
    CHECK(m.centre.z - m.radius >= l.z_bottom - 1e-15);
    CHECK(m.centre.z + m.radius <= l.z_bottom + l.height + 1e-15);
  }
  l.requested_radius = 0.3e-3;
  CHECK(pillar_measurement_radius(l) == doctest::Approx(0.3e-3));
  l.height = 0.0;
  CHECK_THROWS_AS(pillar_measurement_spheres(l), std::invalid_argument);
}

TEST_CASE("pillar geometry of a BCC cylinder: height and equivalent radius") {
  BccCylinderSpec spec;
  spec.radius = 0.1e-3;
  spec.cylinder = {0.5e-3, 0.0, 3e-3, 0.0, 2e-3};
  const SphereSet set = bcc_cylinder(spec);
  ParticleState p;
  for (std::size_t i = 0; i < set.size(); ++i) p.push_back(set.centres[i], set.radii[i], 1.0, 1.0, 0);
  const PillarGeometry g = measure_pillar_geometry(p, 0.5e-3, 0.0);
  CHECK(g.particles == set.size());
  CHECK(g.z_min == doctest::Approx(0.0).epsilon(1e-9));
  CHECK(g.height <= 2e-3 + 1e-12);
  CHECK(g.height > 2e-3 - bcc_lattice_constant(spec.radius));
  CHECK(g.max_radius <= 3e-3 * (1 + 1e-12));
  // centres fill a disc of radius ≈ 3 mm − r: √(2⟨ρ²⟩) close to it
  CHECK(g.mean_radius == doctest::Approx(3e-3 - spec.radius).epsilon(0.03));
  CHECK_THROWS_AS(measure_pillar_geometry(p, 0, 0, [](std::size_t) { return false; }), std::invalid_argument);
}

TEST_CASE("union porosity: overlapping simple cubic lattice counts each overlap once") {
  // Spheres of radius r = 0.575 a on a simple cubic lattice of spacing a: each overlaps its 6
  // neighbours by a lens, no three meet (r < a/√2). Per cell the union holds (4/3)πr³ − 3 V_lens(a),
  // the lens sum (4/3)πr³.
  const double a = 2e-3, r = 0.575 * a;
  Material m;
  m.name = "m";
  m.contact_modulus = 1e8;
  m.bond_modulus = 1e8;
  World w(WorldSettings{}, {m});
  const int n = 10;
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      for (int k = -n; k <= n; ++k) w.add_particle({i * a, j * a, k * a}, r, 0);
    }
  }
  const double sphere = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double union_expected = 1.0 - (sphere - 3.0 * sphere_intersection_volume(r, r, a)) / (a * a * a);
  const double lens_expected = 1.0 - sphere / (a * a * a);
  const std::vector<MeasurementSphere> spheres{{{0.3e-3, -0.2e-3, 0.1e-3}, 6.0 * a}};
  const PorosityMeasurement uni = measure_union_porosity(w, spheres, {}, 32);
  const PorosityMeasurement lens = measure_porosity(w, spheres);
  CAPTURE(uni.mean);
  CAPTURE(lens.mean);
  CHECK(uni.mean == doctest::Approx(union_expected).epsilon(0.02));
  CHECK(lens.mean == doctest::Approx(lens_expected).epsilon(0.02));
  CHECK(uni.mean > lens.mean);
  CHECK_THROWS_AS(measure_union_porosity(w, spheres, {}, 1), std::invalid_argument);
}

TEST_CASE("union porosity in a periodic box: a sphere across the x and y boundaries sees every image") {
  // Simple cubic lattice (r = 0.575 a) filling a box periodic in x and y; the union porosity of a sphere
  // straddling the periodic boundaries equals that of the same sphere moved by whole periods inside.
  const double a = 2e-3, r = 0.575 * a;
  const int n = 8;
  Material m;
  m.name = "m";
  m.contact_modulus = 1e8;
  m.bond_modulus = 1e8;
  WorldSettings s;
  s.box.lo = {0.0, 0.0, -10.0 * a};
  s.box.hi = {n * a, n * a, 10.0 * a};
  s.box.periodic = {true, true, false};
  World w(s, {m});
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = -n; k <= n; ++k) w.add_particle({(i + 0.5) * a, (j + 0.5) * a, k * a}, r, 0);
    }
  }
  const double rm = 2.5 * a;
  const Vec3 inner{4.3 * a, 3.6 * a, 0.2 * a};
  const auto at = [&](const Vec3& c) { return measure_union_porosity(w, {{c, rm}}, {}, 24).mean; };
  const double ref = at(inner);
  CHECK(at(inner - Vec3{4.0 * a, 4.0 * a, 0.0}) == doctest::Approx(ref).epsilon(1e-12));  // across lo
  CHECK(at(inner + Vec3{4.0 * a, 5.0 * a, 0.0}) == doctest::Approx(ref).epsilon(1e-12));  // across hi
  const double sphere = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  CHECK(ref == doctest::Approx(1.0 - (sphere - 3.0 * sphere_intersection_volume(r, r, a)) / (a * a * a))
                   .epsilon(0.03));
  CHECK_THROWS_AS(measure_union_porosity(w, {{inner, 0.6 * n * a}}, {}, 16), std::invalid_argument);
}
