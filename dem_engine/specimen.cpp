// Specimen builders: BCC rock lattices, radius-expansion packs, bond installation.
#include "dem_engine/specimen.hpp"
#include "dem_engine/require.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace chanfrac::dem {
namespace {

std::string num(double v) { return detail::format_number(v); }

[[noreturn]] void bad(const std::string& field, double value, const std::string& range) {
  detail::reject("", field, value, "in " + range);
}

/// Uniform double in [0, 1) from the top 53 bits (portable across standard libraries).
double uniform01(std::mt19937_64& g) { return static_cast<double>(g() >> 11U) * 0x1.0p-53; }

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

/// Site coordinates of one BCC axis: corner sublattice and body-centre sublattice.
struct AxisSites {
  std::vector<double> corner, centre;
};

AxisSites axis_sites(double lo, double hi, bool periodic, double a, double radius, const char* axis) {
  AxisSites s;
  const double length = hi - lo;
  if (periodic) {
    const double n = std::round(length / a);
    if (n < 2.0 || std::abs(length - n * a) > 1e-9 * length) {
      throw std::invalid_argument(std::string("BccBoxSpec.box: periodic extent along ") + axis + " = " +
                                  num(length) + " m must be a multiple n >= 2 of the lattice constant a = " +
                                  num(a) + " m (use bcc_periodic_extent)");
    }
    const auto cells = static_cast<std::size_t>(n);
    for (std::size_t k = 0; k < cells; ++k) {
      s.corner.push_back(lo + (0.25 + static_cast<double>(k)) * a);
      s.centre.push_back(lo + (0.75 + static_cast<double>(k)) * a);
    }
    return s;
  }
  const double top = hi - radius * (1.0 + 1e-12);
  for (double c = lo + radius; c <= top + 2e-12 * radius; c += a) s.corner.push_back(c);
  for (double c = lo + radius + 0.5 * a; c <= top + 2e-12 * radius; c += a) s.centre.push_back(c);
  return s;
}

void check_jitter(double j, const char* field) {
  if (!(j >= 0.0 && j < 0.5)) bad(field, j, "[0, 0.5)");
}

SphereSet lattice(double radius, const BoxRegion& box, bool px, bool py,
                  const std::function<bool(const Vec3&)>& keep) {
  const double a = bcc_lattice_constant(radius);
  const AxisSites sx = axis_sites(box.lo.x, box.hi.x, px, a, radius, "x");
  const AxisSites sy = axis_sites(box.lo.y, box.hi.y, py, a, radius, "y");
  const AxisSites sz = axis_sites(box.lo.z, box.hi.z, false, a, radius, "z");
  SphereSet out;
  const auto emit = [&](const std::vector<double>& xs, const std::vector<double>& ys,
                        const std::vector<double>& zs) {
    for (double z : zs) {
      for (double y : ys) {
        for (double x : xs) {
          const Vec3 c{x, y, z};
          if (keep && !keep(c)) continue;
          out.centres.push_back(c);
          out.radii.push_back(radius);
        }
      }
    }
  };
  emit(sx.corner, sy.corner, sz.corner);
  emit(sx.centre, sy.centre, sz.centre);
  // Sort by (z, y, x) so that the order is spatial (layer by layer) and reproducible.
  std::vector<std::size_t> idx(out.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](std::size_t p, std::size_t q) {
    const Vec3& u = out.centres[p];
    const Vec3& v = out.centres[q];
    if (u.z != v.z) return u.z < v.z;
    if (u.y != v.y) return u.y < v.y;
    return u.x < v.x;
  });
  SphereSet sorted;
  sorted.centres.reserve(idx.size());
  sorted.radii.reserve(idx.size());
  for (std::size_t i : idx) {
    sorted.centres.push_back(out.centres[i]);
    sorted.radii.push_back(out.radii[i]);
  }
  return sorted;
}

void jitter(SphereSet& set, double j, std::uint64_t seed) {
  if (j == 0.0) return;
  std::mt19937_64 g(seed);
  for (double& r : set.radii) r *= 1.0 - j * uniform01(g);
}

void check_region(const CylinderRegion& c, const char* field) {
  if (!(c.radius > 0.0) || !std::isfinite(c.radius))
    bad(std::string(field) + ".radius", c.radius, "(0, inf) m");
  if (!(c.z_hi > c.z_lo)) {
    bad(std::string(field) + ".z_hi", c.z_hi, "(z_lo = " + num(c.z_lo) + ", inf) m");
  }
}

void check_region(const BoxRegion& b, const char* field) {
  const double lo[3] = {b.lo.x, b.lo.y, b.lo.z};
  const double hi[3] = {b.hi.x, b.hi.y, b.hi.z};
  const char* names[3] = {".hi.x", ".hi.y", ".hi.z"};
  for (std::size_t k = 0; k < 3; ++k) {
    if (!(hi[k] > lo[k])) bad(std::string(field) + names[k], hi[k], "(lo = " + num(lo[k]) + ", inf) m");
  }
}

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
  } else {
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

double bcc_lattice_constant(double radius) {
  if (!(radius > 0.0) || !std::isfinite(radius)) bad("radius", radius, "(0, inf) m");
  return 4.0 * radius / std::sqrt(3.0);
}

double bcc_periodic_extent(double length, double radius) {
  const double a = bcc_lattice_constant(radius);
  if (!(length > 0.0) || !std::isfinite(length)) bad("length", length, "(0, inf) m");
  return std::max(2.0, std::round(length / a)) * a;
}

SphereSet bcc_box(const BccBoxSpec& spec) {
  if (!(spec.radius > 0.0) || !std::isfinite(spec.radius))
    bad("BccBoxSpec.radius", spec.radius, "(0, inf) m");
  check_region(spec.box, "BccBoxSpec.box");
  check_jitter(spec.radius_jitter, "BccBoxSpec.radius_jitter");
  SphereSet s = lattice(spec.radius, spec.box, spec.periodic_x, spec.periodic_y, {});
  jitter(s, spec.radius_jitter, spec.seed);
  return s;
}

SphereSet bcc_cylinder(const BccCylinderSpec& spec) {
  if (!(spec.radius > 0.0) || !std::isfinite(spec.radius)) {
    bad("BccCylinderSpec.radius", spec.radius, "(0, inf) m");
  }
  check_region(spec.cylinder, "BccCylinderSpec.cylinder");
  check_jitter(spec.radius_jitter, "BccCylinderSpec.radius_jitter");
  const CylinderRegion& c = spec.cylinder;
  const BoxRegion box{{c.centre_x - c.radius, c.centre_y - c.radius, c.z_lo},
                      {c.centre_x + c.radius, c.centre_y + c.radius, c.z_hi}};
  const double limit = c.radius - spec.radius;
  SphereSet s = lattice(spec.radius, box, false, false, [&](const Vec3& p) {
    const double dx = p.x - c.centre_x, dy = p.y - c.centre_y;
    return std::sqrt(dx * dx + dy * dy) <= limit * (1.0 + 1e-12);
  });
  jitter(s, spec.radius_jitter, spec.seed);
  return s;
}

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

std::size_t add_spheres(World& world, const SphereSet& set, std::uint16_t material, std::uint8_t flags) {
  if (set.centres.size() != set.radii.size()) {
    throw std::invalid_argument("add_spheres: SphereSet has " + std::to_string(set.centres.size()) +
                                " centres but " + std::to_string(set.radii.size()) + " radii");
  }
  const std::size_t first = world.particles().size();
  for (std::size_t i = 0; i < set.size(); ++i)
    world.add_particle(set.centres[i], set.radii[i], material, flags);
  return first;
}

BondReport install_bonds(World& world, std::size_t first, std::size_t count, double gap_tolerance) {
  const std::size_t n = world.particles().size();
  if (first > n || count > n - first) {
    throw std::invalid_argument("install_bonds: group [" + std::to_string(first) + ", " +
                                std::to_string(first + count) + ") must lie in [0, " + std::to_string(n) +
                                ")");
  }
  if (!(gap_tolerance >= 0.0) || !std::isfinite(gap_tolerance))
    bad("gap_tolerance", gap_tolerance, "[0, inf) m");
  const auto in = [&](std::size_t i) { return i >= first && i < first + count; };
  const auto& mat = world.particles().material;
  BondReport rep;
  rep.bonds = world.bond_neighbours(
      gap_tolerance, [&](std::size_t a, std::size_t b) { return in(a) && in(b) && mat[a] == mat[b]; });
  rep.particles = count;
  const BondArrays& b = world.bonds();
  std::vector<std::uint8_t> has(count, 0);
  double ends = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.state[k] != BondFailureMode::kIntact) continue;
    const bool ia = in(b.a[k]), ib = in(b.b[k]);
    if (ia) has[b.a[k] - first] = 1;
    if (ib) has[b.b[k] - first] = 1;
    ends += (ia ? 1.0 : 0.0) + (ib ? 1.0 : 0.0);
  }
  rep.bonded_particles = static_cast<std::size_t>(std::count(has.begin(), has.end(), std::uint8_t{1}));
  rep.coordination = count > 0 ? ends / static_cast<double>(count) : 0.0;
  return rep;
}

double contact_coordination(const World& world, std::size_t first, std::size_t count) {
  if (count == 0) return 0.0;
  const auto in = [&](std::size_t i) { return i >= first && i < first + count; };
  double ends = 0.0;
  world.for_each_contact([&](const ContactInfo& c) {
    if (c.overlap < 0.0) return;
    ends += (in(c.a) ? 1.0 : 0.0) + (in(c.b) ? 1.0 : 0.0);
  });
  return ends / static_cast<double>(count);
}

PackSpec pillar_pack_spec(double radius, double height, double r_min, double r_max, double solid_fraction,
                          const Material& proppant, const PackTuning& tuning) {
  PackSpec ps;
  ps.container = PackContainer::kCylinder;
  ps.cylinder = {0.0, 0.0, radius, 0.0, height};
  ps.r_min = r_min;
  ps.r_max = r_max;
  ps.target_solid_fraction = solid_fraction;
  ps.material = proppant;
  ps.growth_stages = tuning.growth_stages;
  ps.relax_ratio = tuning.relax_ratio;
  ps.max_steps_per_stage = tuning.max_steps_per_stage;
  ps.max_final_steps = tuning.max_final_steps;
  ps.threads = tuning.threads;
  ps.seed = tuning.seed;
  return ps;
}

}  // namespace chanfrac::dem
