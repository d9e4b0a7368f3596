// Specimen builders: radius-expansion packs in a mould (specimen.hpp, PackSpec).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem_engine/specimen.hpp"
#include "dem_engine/specimen_detail.hpp"

namespace chanfrac::dem {
namespace {

using namespace specimen_detail;

double container_volume(const PackSpec& s) {
  if (s.container == PackContainer::kCylinder) {
    return std::numbers::pi * s.cylinder.radius * s.cylinder.radius * (s.cylinder.z_hi - s.cylinder.z_lo);
  }
  return (s.box.hi.x - s.box.lo.x) * (s.box.hi.y - s.box.lo.y) * (s.box.hi.z - s.box.lo.z);
}

/// Apothem of the N-gon with area π R_c²: R_w = R_c √(π / (N tan(π/N))).
double mould_apothem(const PackSpec& s) {
  const double n = static_cast<double>(s.mould_walls);
  return s.cylinder.radius * std::sqrt(std::numbers::pi / (n * std::tan(std::numbers::pi / n)));
}

void check_pack(const PackSpec& s) {
  if (!(s.r_min > 0.0) || !std::isfinite(s.r_min)) bad("PackSpec.r_min", s.r_min, "(0, inf) m");
  if (!(s.r_max >= s.r_min) || !std::isfinite(s.r_max)) bad("PackSpec.r_max", s.r_max, "[r_min, inf) m");
  if (s.container == PackContainer::kCylinder) {
    check_region(s.cylinder, "PackSpec.cylinder");
    if (s.mould_walls < 24) bad("PackSpec.mould_walls", s.mould_walls, "[24, inf)");
    if (!(s.cylinder.radius > 2.0 * s.r_max)) {
      bad("PackSpec.cylinder.radius", s.cylinder.radius, "(2 r_max = " + num(2.0 * s.r_max) + ", inf) m");
    }
    if (!(s.cylinder.z_hi - s.cylinder.z_lo > 2.0 * s.r_max)) {
      bad("PackSpec.cylinder height", s.cylinder.z_hi - s.cylinder.z_lo, "(2 r_max, inf) m");
    }
  } else {  // box or periodic slab: every side (and period) longer than the largest grain
    check_region(s.box, "PackSpec.box");
    const double m = std::min({s.box.hi.x - s.box.lo.x, s.box.hi.y - s.box.lo.y, s.box.hi.z - s.box.lo.z});
    if (!(m > 2.0 * s.r_max))
      bad("PackSpec.box smallest side", m, "(2 r_max = " + num(2.0 * s.r_max) + ", inf) m");
  }
  if (!(s.target_solid_fraction >= 0.05 && s.target_solid_fraction <= 0.66)) {
    bad("PackSpec.target_solid_fraction", s.target_solid_fraction, "[0.05, 0.66]");
  }
  if (!(s.initial_scale == 0.0 || (s.initial_scale > 0.0 && s.initial_scale <= 1.0))) {
    bad("PackSpec.initial_scale", s.initial_scale, "(0, 1] or 0 (automatic)");
  }
  if (s.growth_stages < 1) bad("PackSpec.growth_stages", s.growth_stages, "[1, inf)");
  if (!(s.relax_ratio > 0.0)) bad("PackSpec.relax_ratio", s.relax_ratio, "(0, inf)");
  if (!(s.overlap_tolerance > 0.0)) bad("PackSpec.overlap_tolerance", s.overlap_tolerance, "(0, inf)");
  validate(s.material);
}

/// Simple uniform grid for random sequential addition (no periodicity).
class InsertGrid {
 public:
  InsertGrid(const Vec3& lo, const Vec3& hi, double cell) : lo_(lo), cell_(cell) {
    nx_ = cells(hi.x - lo.x);
    ny_ = cells(hi.y - lo.y);
    nz_ = cells(hi.z - lo.z);
    bins_.resize(nx_ * ny_ * nz_);
  }
  bool free(const Vec3& c, double r, const std::vector<Vec3>& cs, const std::vector<double>& rs) const {
    const long ix = coord(c.x - lo_.x, nx_), iy = coord(c.y - lo_.y, ny_), iz = coord(c.z - lo_.z, nz_);
    for (long z = std::max(0L, iz - 1); z <= std::min(static_cast<long>(nz_) - 1, iz + 1); ++z) {
      for (long y = std::max(0L, iy - 1); y <= std::min(static_cast<long>(ny_) - 1, iy + 1); ++y) {
        for (long x = std::max(0L, ix - 1); x <= std::min(static_cast<long>(nx_) - 1, ix + 1); ++x) {
          for (std::size_t j : bins_[index(x, y, z)]) {
            const Vec3 d = cs[j] - c;
            const double s = rs[j] + r;
            if (dot(d, d) < s * s) return false;
          }
        }
      }
    }
    return true;
  }
  void insert(const Vec3& c, std::size_t j) {
    bins_[index(coord(c.x - lo_.x, nx_), coord(c.y - lo_.y, ny_), coord(c.z - lo_.z, nz_))].push_back(j);
  }

 private:
  std::size_t cells(double len) const {
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(len / cell_)));
  }
  long coord(double d, std::size_t n) const {
    return std::clamp(static_cast<long>(std::floor(d / cell_)), 0L, static_cast<long>(n) - 1);
  }
  std::size_t index(long x, long y, long z) const {
    return (static_cast<std::size_t>(z) * ny_ + static_cast<std::size_t>(y)) * nx_ +
           static_cast<std::size_t>(x);
  }
  Vec3 lo_;
  double cell_;
  std::size_t nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<std::vector<std::size_t>> bins_;
};

/// An unjammed pack: overlaps below this fraction of the overlap tolerance (see relax below).
constexpr double kFloatingOverlap = 0.01;

struct Overlaps {
  double pair = 0.0;
  double wall = 0.0;
};

Overlaps largest_overlaps(const World& w) {
  Overlaps o;
  w.for_each_contact([&](const ContactInfo& c) { o.pair = std::max(o.pair, c.overlap); });
  w.for_each_wall_contact([&](const WallContactInfo& c) { o.wall = std::max(o.wall, c.overlap); });
  return o;
}

}  // namespace

std::vector<Wall> mould_walls(const PackSpec& spec, double friction) {
  std::vector<Wall> walls;
  const auto make = [&](const Vec3& p, const Vec3& n) {
    Wall w;
    w.point = p;
    w.normal = n;
    w.friction = friction;
    walls.push_back(w);
  };
  if (spec.container == PackContainer::kCylinder) {
    const CylinderRegion& c = spec.cylinder;
    const double rw = mould_apothem(spec);
    for (int k = 0; k < spec.mould_walls; ++k) {
      const double th =
          2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(spec.mould_walls);
      const Vec3 u{std::cos(th), std::sin(th), 0.0};
      make(Vec3{c.centre_x, c.centre_y, 0.5 * (c.z_lo + c.z_hi)} + rw * u, -u);
    }
    make({c.centre_x, c.centre_y, c.z_lo}, {0.0, 0.0, 1.0});
    make({c.centre_x, c.centre_y, c.z_hi}, {0.0, 0.0, -1.0});
  } else if (spec.container == PackContainer::kPeriodicSlab) {
    make(spec.box.lo, {0.0, 0.0, 1.0});
    make(spec.box.hi, {0.0, 0.0, -1.0});
  } else {
    const BoxRegion& b = spec.box;
    make(b.lo, {1.0, 0.0, 0.0});
    make(b.hi, {-1.0, 0.0, 0.0});
    make(b.lo, {0.0, 1.0, 0.0});
    make(b.hi, {0.0, -1.0, 0.0});
    make(b.lo, {0.0, 0.0, 1.0});
    make(b.hi, {0.0, 0.0, -1.0});
  }
  return walls;
}

PackResult pack_by_radius_expansion(const PackSpec& spec) {
  check_pack(spec);
  std::mt19937_64 g(spec.seed);
  PackResult res;
  res.container_volume = container_volume(spec);
  const double target = spec.target_solid_fraction * res.container_volume;

  // (1) Radii: draw until the volume first reaches the target, keep N or N − 1, scale exactly.
  std::vector<double> radii;
  double vsum = 0.0;
  while (vsum < target) {
    const double r = spec.r_min + (spec.r_max - spec.r_min) * uniform01(g);
    radii.push_back(r);
    vsum += sphere_volume(r);
  }
  if (radii.size() > 1) {
    const double without = vsum - sphere_volume(radii.back());
    if (target - without < vsum - target) {
      radii.pop_back();
      vsum = without;
    }
  }
  const double s_exact = std::cbrt(target / vsum);
  for (double& r : radii) r *= s_exact;
  // Largest first: easier random sequential addition, and a fixed order for the seed.
  std::sort(radii.begin(), radii.end(), std::greater<>());
  const std::size_t n = radii.size();
  double rsum = 0.0;
  for (double r : radii) rsum += r;
  res.mean_radius = rsum / static_cast<double>(n);

  // (2) Random sequential addition at s₀ r_i inside the container.
  const double s0 = spec.initial_scale > 0.0 ? spec.initial_scale
                                             : std::min(0.6, std::cbrt(0.12 / spec.target_solid_fraction));
  Vec3 lo, hi;
  double apothem = 0.0;
  if (spec.container == PackContainer::kCylinder) {
    const CylinderRegion& c = spec.cylinder;
    apothem = mould_apothem(spec);
    lo = {c.centre_x - apothem, c.centre_y - apothem, c.z_lo};
    hi = {c.centre_x + apothem, c.centre_y + apothem, c.z_hi};
  } else {
    lo = spec.box.lo;
    hi = spec.box.hi;
  }
  std::vector<Vec3> centres;
  std::vector<double> small;
  centres.reserve(n);
  small.reserve(n);
  InsertGrid grid(lo, hi, 2.0 * s0 * radii.front());
  for (std::size_t i = 0; i < n; ++i) {
    const double r = s0 * radii[i];
    bool placed = false;
    for (int attempt = 0; attempt < 100000 && !placed; ++attempt) {
      Vec3 c{lo.x + r + (hi.x - lo.x - 2.0 * r) * uniform01(g),
             lo.y + r + (hi.y - lo.y - 2.0 * r) * uniform01(g),
             lo.z + r + (hi.z - lo.z - 2.0 * r) * uniform01(g)};
      if (spec.container == PackContainer::kCylinder) {
        const double dx = c.x - spec.cylinder.centre_x, dy = c.y - spec.cylinder.centre_y;
        // Inside the inscribed circle of the N-gon (radius = apothem), a sufficient condition.
        if (std::sqrt(dx * dx + dy * dy) > apothem - r) continue;
      }
      if (!grid.free(c, r, centres, small)) continue;
      grid.insert(c, centres.size());
      centres.push_back(c);
      small.push_back(r);
      placed = true;
    }
    if (!placed) {
      throw std::invalid_argument("PackSpec.initial_scale = " + num(s0) +
                                  ": random insertion failed (use a smaller initial_scale in (0, 1])");
    }
  }

  // (3) Private World with a frictionless copy of the material.
  Material frictionless = spec.material;
  frictionless.friction = 0.0;
  frictionless.name = spec.material.name + "-frictionless";
  WorldSettings ws;
  ws.local_damping = 0.7;
  ws.threads = spec.threads;
  if (spec.container == PackContainer::kPeriodicSlab) {
    // Inserted inside [lo + r, hi − r] per axis, no two spheres overlap across the period either.
    ws.box.lo = spec.box.lo;
    ws.box.hi = spec.box.hi;
    ws.box.periodic = {true, true, false};
  }
  World w(ws, {frictionless});
  for (std::size_t i = 0; i < n; ++i) w.add_particle(centres[i], small[i], 0);
  for (const Wall& wall : mould_walls(spec, 0.0)) w.add_wall(wall);
  // Time step: every particle gets the m/k ratio of the largest one (density scaling: the pack is
  // quasi-static and its inertia irrelevant), Δt = 0.2 √(m/(K)) with K = 6 k_particle (≈ 12 contacts
  // of series stiffness k/2). The scaling is re-applied after every radius change.
  const auto scale_density = [&](double s) {
    auto& p = w.particles();
    const double rmax = s * radii.front();
    for (std::size_t i = 0; i < n; ++i) {
      const double q = rmax / p.radius[i];
      p.density_scale[i] = q * q;
    }
  };
  {
    const double rmax = radii.front();
    const double m = sphere_mass(frictionless.density, rmax);
    const double k = 6.0 * particle_normal_stiffness(frictionless, rmax);
    w.set_timestep(0.2 * std::sqrt(m / k));
  }
  // Relaxation: until the unbalanced-force ratio is below `ratio` (checked every 100 steps). The
  // final relaxation asks for a ten times smaller ratio: a pack above the jamming fraction of its
  // mould cannot lose its overlaps, and once it is in equilibrium more steps would not change it.
  // Below the jamming fraction the pack has no lasting force network: local damping only acts on
  // particles that carry a force, so free spheres keep their speed and collide now and then, and the
  // ratio of the few colliding pairs stays O(1) however long the run (observed: 0.32 after 138 000
  // steps at φ = 0.503 in a 2.5 mm × 3 mm mould, with no overlap above 1e-4 r_mean). Such a pack is
  // relaxed when its overlaps, hence its contact forces, are negligible: the largest pair or wall
  // overlap below kFloatingOverlap × overlap_tolerance × r_mean (at the current size) ends the stage
  // as well as the ratio does.
  const auto relax = [&](std::size_t budget, double ratio, double scale) {
    const double floating = kFloatingOverlap * spec.overlap_tolerance * scale * res.mean_radius;
    std::size_t done = 0;
    while (done < budget) {
      w.step(100);
      done += 100;
      if (w.unbalanced_force_ratio() < ratio) break;
      const Overlaps o = largest_overlaps(w);
      if (o.pair <= floating && o.wall <= floating) break;
    }
    return done;
  };
  std::size_t steps = 0;
  for (int k = 1; k <= spec.growth_stages; ++k) {
    const double s = s0 + (1.0 - s0) * static_cast<double>(k) / static_cast<double>(spec.growth_stages);
    for (std::size_t i = 0; i < n; ++i) w.set_radius(i, s * radii[i]);
    scale_density(s);
    // Freshly grown particles: the step stays stable because m/k is constant under the scaling and
    // the time step was set for the final size (m/k ∝ r² for fixed density; scaled to r_max²).
    const double m = sphere_mass(frictionless.density, s * radii.front());
    w.set_timestep(0.2 * std::sqrt(m / (6.0 * particle_normal_stiffness(frictionless, s * radii.front()))));
    steps += relax(spec.max_steps_per_stage, spec.relax_ratio, s);
  }
  steps += relax(spec.max_final_steps, 0.1 * spec.relax_ratio, 1.0);

  const Overlaps o = largest_overlaps(w);
  res.max_overlap = std::max(0.0, o.pair);
  res.max_wall_overlap = std::max(0.0, o.wall);
  res.unbalanced_ratio = w.unbalanced_force_ratio();
  res.steps = steps;
  const double floating = kFloatingOverlap * spec.overlap_tolerance * res.mean_radius;
  const bool at_rest = res.unbalanced_ratio < spec.relax_ratio ||
                       (res.max_overlap <= floating && res.max_wall_overlap <= floating);
  res.converged = at_rest && res.max_overlap <= spec.overlap_tolerance * res.mean_radius &&
                  res.max_wall_overlap <= spec.overlap_tolerance * res.mean_radius;
  const auto& p = w.particles();
  double vol = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    res.spheres.centres.push_back(p.position(i));
    res.spheres.radii.push_back(p.radius[i]);
    vol += sphere_volume(p.radius[i]);
  }
  res.solid_fraction = vol / res.container_volume;
  return res;
}

}  // namespace chanfrac::dem
