// Measurements: exact lens volumes, measurement-sphere porosity, pillar layout and geometry.
#include "dem_engine/measure.hpp"
#include "dem_engine/require.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace chanfrac::dem {
namespace {

std::string num(double v) { return detail::format_number(v); }

[[noreturn]] void bad(const std::string& field, double value, const std::string& range) {
  detail::reject("", field, value, "in " + range);
}

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

}  // namespace

double sphere_intersection_volume(double big_r, double small_r, double d) {
  if (!(big_r >= 0.0)) bad("sphere_intersection_volume: R", big_r, "[0, inf) m");
  if (!(small_r >= 0.0)) bad("sphere_intersection_volume: r", small_r, "[0, inf) m");
  if (!(d >= 0.0)) bad("sphere_intersection_volume: d", d, "[0, inf) m");
  const double rr = big_r, r = small_r;
  if (d >= rr + r) return 0.0;
  if (d <= std::abs(rr - r)) return sphere_volume(std::min(rr, r));
  const double h = rr + r - d;
  return std::numbers::pi * h * h *
         (d * d + 2.0 * d * r - 3.0 * r * r + 2.0 * d * rr + 6.0 * r * rr - 3.0 * rr * rr) / (12.0 * d);
}

double solid_volume_in_sphere(const ParticleState& particles, const Box& box, const MeasurementSphere& s,
                              const ParticleFilter& filter) {
  if (!(s.radius > 0.0)) bad("MeasurementSphere.radius", s.radius, "(0, inf) m");
  const double lo[3] = {box.lo.x, box.lo.y, box.lo.z};
  const double hi[3] = {box.hi.x, box.hi.y, box.hi.z};
  double period[3] = {0.0, 0.0, 0.0};
  for (std::size_t a = 0; a < 3; ++a) {
    if (!box.periodic[a]) continue;
    period[a] = hi[a] - lo[a];
    if (!(s.radius < 0.5 * period[a])) {
      bad("MeasurementSphere.radius", s.radius,
          "(0, half the periodic period = " + num(0.5 * period[a]) + ") m");
    }
  }
  const double c[3] = {s.centre.x, s.centre.y, s.centre.z};
  double solid = 0.0;
  const std::size_t n = particles.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (filter && !filter(i)) continue;
    const double r = particles.radius[i];
    const double reach = s.radius + r;
    double d0[3] = {particles.x[i] - c[0], particles.y[i] - c[1], particles.z[i] - c[2]};
    // Minimum image per periodic axis, then the neighbouring images that may still reach the sphere.
    int kmin[3] = {0, 0, 0}, kmax[3] = {0, 0, 0};
    bool out = false;
    for (std::size_t a = 0; a < 3; ++a) {
      if (period[a] > 0.0) {
        d0[a] -= period[a] * std::round(d0[a] / period[a]);
        kmin[a] = -1;
        kmax[a] = 1;
      } else if (std::abs(d0[a]) >= reach) {
        out = true;
      }
    }
    if (out) continue;
    for (int kx = kmin[0]; kx <= kmax[0]; ++kx) {
      const double dx = d0[0] + kx * period[0];
      if (std::abs(dx) >= reach) continue;
      for (int ky = kmin[1]; ky <= kmax[1]; ++ky) {
        const double dy = d0[1] + ky * period[1];
        if (std::abs(dy) >= reach) continue;
        for (int kz = kmin[2]; kz <= kmax[2]; ++kz) {
          const double dz = d0[2] + kz * period[2];
          if (std::abs(dz) >= reach) continue;
          const double d2 = dx * dx + dy * dy + dz * dz;
          if (d2 >= reach * reach) continue;
          solid += sphere_intersection_volume(s.radius, r, std::sqrt(d2));
        }
      }
    }
  }
  return solid;
}

double sphere_porosity(const ParticleState& particles, const Box& box, const MeasurementSphere& s,
                       const ParticleFilter& filter) {
  return 1.0 - solid_volume_in_sphere(particles, box, s, filter) / sphere_volume(s.radius);
}

PorosityMeasurement measure_porosity(const ParticleState& particles, const Box& box,
                                     const std::vector<MeasurementSphere>& spheres,
                                     const ParticleFilter& filter) {
  PorosityMeasurement m;
  if (spheres.empty()) throw std::invalid_argument("measure_porosity: no measurement sphere given");
  double solid = 0.0, total = 0.0;
  for (const auto& s : spheres) {
    const double v = solid_volume_in_sphere(particles, box, s, filter);
    const double vs = sphere_volume(s.radius);
    m.per_sphere.push_back(1.0 - v / vs);
    solid += v;
    total += vs;
  }
  const double k = static_cast<double>(spheres.size());
  for (double p : m.per_sphere) m.mean += p;
  m.mean /= k;
  m.pooled = 1.0 - solid / total;
  if (spheres.size() > 1) {
    double ss = 0.0;
    for (double p : m.per_sphere) ss += (p - m.mean) * (p - m.mean);
    m.stddev = std::sqrt(ss / (k - 1.0));
  }
  return m;
}

PorosityMeasurement measure_porosity(const World& world, const std::vector<MeasurementSphere>& spheres,
                                     const ParticleFilter& filter) {
  return measure_porosity(world.particles(), world.settings().box, spheres, filter);
}

namespace {

/// A particle image that reaches a measurement sphere: centre and radius.
struct NearImage {
  double x, y, z, r;
};

/// Every image of the selected particles (nearest image to the sphere centre along each periodic axis,
/// and its neighbours −1, +1 periods) whose sphere reaches the measurement sphere.
void images_near(const ParticleState& p, const Box& box, const MeasurementSphere& ms,
                 const ParticleFilter& filter, std::vector<NearImage>& out) {
  out.clear();
  const double c[3] = {ms.centre.x, ms.centre.y, ms.centre.z};
  const double len[3] = {box.hi.x - box.lo.x, box.hi.y - box.lo.y, box.hi.z - box.lo.z};
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (filter && !filter(i)) continue;
    double x0[3] = {p.x[i], p.y[i], p.z[i]};
    int kmin[3] = {0, 0, 0}, kmax[3] = {0, 0, 0};
    for (std::size_t a = 0; a < 3; ++a) {
      if (!box.periodic[a]) continue;
      x0[a] -= len[a] * std::round((x0[a] - c[a]) / len[a]);
      kmin[a] = -1;
      kmax[a] = 1;
    }
    const double reach = ms.radius + p.radius[i];
    for (int kx = kmin[0]; kx <= kmax[0]; ++kx) {
      for (int ky = kmin[1]; ky <= kmax[1]; ++ky) {
        for (int kz = kmin[2]; kz <= kmax[2]; ++kz) {
          const double x = kx == 0 ? x0[0] : x0[0] + kx * len[0];
          const double y = ky == 0 ? x0[1] : x0[1] + ky * len[1];
          const double z = kz == 0 ? x0[2] : x0[2] + kz * len[2];
          const double dx = x - c[0], dy = y - c[1], dz = z - c[2];
          if (dx * dx + dy * dy + dz * dz < reach * reach) out.push_back({x, y, z, p.radius[i]});
        }
      }
    }
  }
}

/// Share of the grid points inside the sphere that no image covers.
double sphere_void_fraction(const MeasurementSphere& ms, const std::vector<NearImage>& near, int points) {
  const double step = 2.0 * ms.radius / points;
  std::size_t inside = 0, covered = 0;
  for (int ix = 0; ix < points; ++ix) {
    const double dx = (ix + 0.5) * step - ms.radius;
    for (int iy = 0; iy < points; ++iy) {
      const double dy = (iy + 0.5) * step - ms.radius;
      for (int iz = 0; iz < points; ++iz) {
        const double dz = (iz + 0.5) * step - ms.radius;
        if (dx * dx + dy * dy + dz * dz > ms.radius * ms.radius) continue;
        ++inside;
        const double x = ms.centre.x + dx, y = ms.centre.y + dy, z = ms.centre.z + dz;
        for (const NearImage& q : near) {
          const double ex = q.x - x, ey = q.y - y, ez = q.z - z;
          if (ex * ex + ey * ey + ez * ez < q.r * q.r) {
            ++covered;
            break;
          }
        }
      }
    }
  }
  return inside > 0 ? 1.0 - static_cast<double>(covered) / static_cast<double>(inside) : 0.0;
}

}  // namespace

PorosityMeasurement measure_union_porosity(const World& world, const std::vector<MeasurementSphere>& spheres,
                                           const ParticleFilter& filter, int points_per_diameter) {
  const Box& box = world.settings().box;
  if (points_per_diameter < 2) bad("points_per_diameter", points_per_diameter, "[2, inf)");
  const double len[3] = {box.hi.x - box.lo.x, box.hi.y - box.lo.y, box.hi.z - box.lo.z};
  PorosityMeasurement out;
  double void_sum = 0.0, point_sum = 0.0;
  std::vector<NearImage> near;
  for (const MeasurementSphere& ms : spheres) {
    if (!(ms.radius > 0.0)) bad("MeasurementSphere.radius", ms.radius, "(0, inf) m");
    for (std::size_t a = 0; a < 3; ++a) {
      if (box.periodic[a] && !(ms.radius < 0.5 * len[a])) {
        bad("MeasurementSphere.radius", ms.radius,
            "(0, half the periodic period = " + num(0.5 * len[a]) + ") m");
      }
    }
    images_near(world.particles(), box, ms, filter, near);
    const double phi = sphere_void_fraction(ms, near, points_per_diameter);
    out.per_sphere.push_back(phi);
    const double vol = sphere_volume(ms.radius);
    void_sum += phi * vol;
    point_sum += vol;
  }
  if (out.per_sphere.empty()) return out;
  for (double v : out.per_sphere) out.mean += v;
  out.mean /= static_cast<double>(out.per_sphere.size());
  out.pooled = point_sum > 0.0 ? void_sum / point_sum : 0.0;
  if (out.per_sphere.size() > 1) {
    double ss = 0.0;
    for (double v : out.per_sphere) ss += (v - out.mean) * (v - out.mean);
    out.stddev = std::sqrt(ss / static_cast<double>(out.per_sphere.size() - 1));
  }
  return out;
}

double pillar_measurement_radius(const PillarSphereLayout& l) {
  if (!(l.pillar_radius > 0.0)) bad("PillarSphereLayout.pillar_radius", l.pillar_radius, "(0, inf) m");
  if (!(l.height > 0.0)) bad("PillarSphereLayout.height", l.height, "(0, inf) m");
  if (!(l.requested_radius > 0.0))
    bad("PillarSphereLayout.requested_radius", l.requested_radius, "(0, inf) m");
  if (!(l.fit_height >= 0.0)) bad("PillarSphereLayout.fit_height", l.fit_height, "[0, inf) m (0 = height)");
  const double fit = l.fit_height > 0.0 ? l.fit_height : l.height;
  return std::min({l.requested_radius, l.pillar_radius / 3.0, fit / 6.0});
}

std::vector<MeasurementSphere> pillar_measurement_spheres(const PillarSphereLayout& l) {
  const double rs = pillar_measurement_radius(l);
  const double rho2 = l.pillar_radius - rs;
  const double rho1 = 0.5 * rho2;
  std::vector<MeasurementSphere> out;
  out.reserve(81);
  for (int layer = 0; layer < 3; ++layer) {
    const double z = l.z_bottom + (static_cast<double>(layer) + 0.5) * l.height / 3.0;
    out.push_back({{l.centre_x, l.centre_y, z}, rs});
    for (int k = 0; k < 8; ++k) {
      const double th = 2.0 * std::numbers::pi * static_cast<double>(k) / 8.0;
      out.push_back({{l.centre_x + rho1 * std::cos(th), l.centre_y + rho1 * std::sin(th), z}, rs});
    }
    for (int k = 0; k < 18; ++k) {
      const double th = 2.0 * std::numbers::pi * static_cast<double>(k) / 18.0 + std::numbers::pi / 18.0;
      out.push_back({{l.centre_x + rho2 * std::cos(th), l.centre_y + rho2 * std::sin(th), z}, rs});
    }
  }
  return out;
}

PillarGeometry measure_pillar_geometry(const ParticleState& p, double centre_x, double centre_y,
                                       const ParticleFilter& filter) {
  PillarGeometry g;
  double wsum = 0.0, rho2 = 0.0;
  g.z_min = 1e300;
  g.z_max = -1e300;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (filter && !filter(i)) continue;
    const double r = p.radius[i];
    g.z_min = std::min(g.z_min, p.z[i] - r);
    g.z_max = std::max(g.z_max, p.z[i] + r);
    const double dx = p.x[i] - centre_x, dy = p.y[i] - centre_y;
    const double q2 = dx * dx + dy * dy;
    const double v = r * r * r;
    wsum += v;
    rho2 += v * q2;
    g.max_radius = std::max(g.max_radius, std::sqrt(q2) + r);
    ++g.particles;
  }
  if (g.particles == 0)
    throw std::invalid_argument("measure_pillar_geometry: the filter selects no particle");
  g.height = g.z_max - g.z_min;
  g.mean_radius = std::sqrt(2.0 * rho2 / wsum);
  return g;
}

double wall_normal_stress(const World& world, std::size_t wall, double area) {
  if (!(area > 0.0)) bad("wall_normal_stress: area", area, "(0, inf) m^2");
  if (wall >= world.wall_count()) {
    throw std::invalid_argument("wall_normal_stress: wall = " + std::to_string(wall) + " must be in [0, " +
                                std::to_string(world.wall_count()) + ")");
  }
  return -dot(world.wall_state(wall).force, world.wall(wall).normal) / area;
}

}  // namespace chanfrac::dem
