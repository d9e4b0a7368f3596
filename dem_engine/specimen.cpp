// Specimen builders: BCC rock lattices and bond installation (radius-expansion packs: specimen_pack.cpp).
#include "dem_engine/specimen.hpp"
#include "dem_engine/specimen_detail.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace chanfrac::dem {
namespace {

using namespace specimen_detail;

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
  static_cast<PackTuning&>(ps) = tuning;
  return ps;
}

PackSpec layer_pack_spec(double side, double height, double r_min, double r_max, double solid_fraction,
                         const Material& proppant, const PackTuning& tuning) {
  PackSpec ps = pillar_pack_spec(0.5 * side, height, r_min, r_max, solid_fraction, proppant, tuning);
  ps.container = PackContainer::kPeriodicSlab;
  ps.box = {{-0.5 * side, -0.5 * side, 0.0}, {0.5 * side, 0.5 * side, height}};
  return ps;
}

}  // namespace chanfrac::dem
