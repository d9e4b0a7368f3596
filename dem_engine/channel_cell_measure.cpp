// Channel cell measurements at a stage (scenario_channel_cell.hpp, "Measurements").
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "dem_engine/channel_cell_internal.hpp"
#include "dem_engine/measure.hpp"

namespace chanfrac::dem::channel_cell {
namespace {

/// Grid points per measurement-sphere diameter of the union porosity (measure_union_porosity).
constexpr int kVoidGrid = 16;

/// Linear-interpolated percentile q ∈ [0, 1] of a non-empty sample (sorted in place).
double percentile(std::vector<double>& v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  const double f = pos - static_cast<double>(lo);
  return v[lo] + f * (v[hi] - v[lo]);
}

/// Mean gap between the faces over surface particles selected by `pick(x, y)` (wrapped coordinates):
/// mean(z − R) over the top face minus mean(z + R) over the bottom face. NaN if a face has none.
template <class Pick>
double face_gap(const World& world, const Cell& c, Pick&& pick, std::size_t* count = nullptr) {
  const ParticleState& p = world.particles();
  double top = 0.0, bot = 0.0;
  std::size_t nt = 0, nb = 0;
  for (std::size_t i : c.top_surface) {
    if (!pick(c.wrap(p.x[i]), c.wrap(p.y[i]))) continue;
    top += p.z[i] - p.radius[i];
    ++nt;
  }
  for (std::size_t i : c.bottom_surface) {
    if (!pick(c.wrap(p.x[i]), c.wrap(p.y[i]))) continue;
    bot += p.z[i] + p.radius[i];
    ++nb;
  }
  if (count != nullptr) *count = nt + nb;
  if (nt == 0 || nb == 0) return std::numeric_limits<double>::quiet_NaN();
  return top / static_cast<double>(nt) - bot / static_cast<double>(nb);
}

/// Aperture profile along the centre lines x = 0 and y = 0 (bins of width a/2 by distance from the axis).
std::vector<ApertureSample> aperture_profile(const World& world, const Cell& c) {
  const ParticleState& p = world.particles();
  const double band = 0.51 * c.a;
  const double bin = 0.5 * c.a;
  const auto nbins = static_cast<std::size_t>(std::floor(0.5 * c.l / bin)) + 1;
  std::vector<double> top(nbins, 0.0), bot(nbins, 0.0);
  std::vector<std::size_t> nt(nbins, 0), nb(nbins, 0);
  const auto add = [&](std::size_t i, bool is_top) {
    const double x = std::abs(c.wrap(p.x[i])), y = std::abs(c.wrap(p.y[i]));
    double d = 0.0;
    if (y <= band) {
      d = x;
    } else if (x <= band) {
      d = y;
    } else {
      return;
    }
    const auto k = std::min(nbins - 1, static_cast<std::size_t>(std::lround(d / bin)));
    if (is_top) {
      top[k] += p.z[i] - p.radius[i];
      ++nt[k];
    } else {
      bot[k] += p.z[i] + p.radius[i];
      ++nb[k];
    }
  };
  for (std::size_t i : c.top_surface) add(i, true);
  for (std::size_t i : c.bottom_surface) add(i, false);
  std::vector<ApertureSample> out;
  for (std::size_t k = 0; k < nbins; ++k) {
    if (nt[k] == 0 || nb[k] == 0) continue;
    out.push_back({static_cast<double>(k) * bin,
                   top[k] / static_cast<double>(nt[k]) - bot[k] / static_cast<double>(nb[k]), nt[k] + nb[k]});
  }
  return out;
}

/// Half-space rock: apertures and the porosity slab from the face heights (measure_face_apertures).
void measure_faces(const Cell& c, ChannelCellStage& s, double& slab_lo, double& slab_hi) {
  const FaceApertures fa = measure_face_apertures(*c.faces, c.r);
  s.channel_aperture = fa.channel;
  s.pillar_aperture = fa.pillar;
  s.profile.clear();
  for (const FaceGapSample& g : fa.profile) s.profile.push_back({g.distance, g.gap, g.samples});
  slab_lo = fa.slab_bottom;
  slab_hi = fa.slab_top;
  s.face_residual = std::max(c.faces->bottom().residual(), c.faces->top().residual());
}

/// Bonded plates: apertures from the tracked plate faces, the porosity slab between the plate faces
/// over the pillar footprint.
void measure_plates(const World& world, const Cell& c, ChannelCellStage& s, double& slab_lo,
                    double& slab_hi) {
  const ParticleState& p = world.particles();
  const double half = 0.5 * c.l;
  s.channel_aperture = face_gap(world, c, [&](double x, double y) {
    return std::min(half - std::abs(x), half - std::abs(y)) <= 0.51 * c.a;
  });
  const double rc2 = (0.75 * c.a) * (0.75 * c.a);
  s.pillar_aperture = face_gap(world, c, [&](double x, double y) { return x * x + y * y <= rc2; });
  s.profile = aperture_profile(world, c);
  const double r2 = c.r * c.r;
  for (std::size_t i : c.bottom_surface) {
    const double x = c.wrap(p.x[i]), y = c.wrap(p.y[i]);
    if (x * x + y * y <= r2) slab_lo = std::max(slab_lo, p.z[i] + p.radius[i]);
  }
  for (std::size_t i : c.top_surface) {
    const double x = c.wrap(p.x[i]), y = c.wrap(p.y[i]);
    if (x * x + y * y <= r2) slab_hi = std::min(slab_hi, p.z[i] - p.radius[i]);
  }
}

/// ChannelCellStage::overlap_p99: P99 of overlap / (R_A + R_B) over touching proppant pairs.
double proppant_overlap_p99(const World& world, const Cell& c) {
  const ParticleState& p = world.particles();
  std::vector<double> ratio;
  world.for_each_contact([&](const ContactInfo& ci) {
    if (!ci.touching || !c.is_proppant(ci.a) || !c.is_proppant(ci.b)) return;
    ratio.push_back(ci.overlap / (p.radius[ci.a] + p.radius[ci.b]));
  });
  return ratio.empty() ? 0.0 : percentile(ratio, 0.99);
}

}  // namespace

void measure(const World& world, const Cell& c, ChannelCellStage& s) {
  const ParticleState& p = world.particles();
  double slab_lo = -std::numeric_limits<double>::infinity();
  double slab_hi = std::numeric_limits<double>::infinity();
  if (c.faces != nullptr) {
    measure_faces(c, s, slab_lo, slab_hi);
  } else {
    measure_plates(world, c, s, slab_lo, slab_hi);
  }

  // Pillar height (percentiles) and spreading radius.
  std::vector<double> tops, bots;
  tops.reserve(c.proppant_count);
  bots.reserve(c.proppant_count);
  for (std::size_t i = c.proppant_first; i < c.proppant_first + c.proppant_count; ++i) {
    tops.push_back(p.z[i] + p.radius[i]);
    bots.push_back(p.z[i] - p.radius[i]);
  }
  s.pillar_height = percentile(tops, 0.99) - percentile(bots, 0.01);
  const ParticleFilter prop = [&c](std::size_t i) { return c.is_proppant(i); };
  s.pillar_radius = measure_pillar_geometry(p, 0.0, 0.0, prop).mean_radius;

  // Porosity: measurement spheres in the slab between the faces over the pillar footprint.
  PillarSphereLayout layout;
  layout.pillar_radius = c.r;
  layout.z_bottom = slab_lo;
  layout.height = slab_hi - slab_lo;
  layout.requested_radius = c.requested_sphere_radius;
  if (!(layout.height > 0.0)) {
    throw PlatesTouch("channel cell: the plates touch over the pillar (slab height " +
                      std::to_string(layout.height) + " m); no porosity can be measured");
  }
  const auto spheres = pillar_measurement_spheres(layout);
  const PorosityMeasurement por = measure_porosity(world, spheres, prop);
  s.porosity_lens = por.mean;
  const PorosityMeasurement uni = measure_union_porosity(world, spheres, prop, kVoidGrid);
  s.porosity = uni.mean;
  s.porosity_stddev = uni.stddev;
  s.measurement_radius = pillar_measurement_radius(layout);

  // Cumulative bond failures by group.
  s.tensile_failures = s.shear_failures = s.rock_tensile_failures = s.rock_shear_failures = 0;
  for (const BondFailure& f : world.bond_failures()) {
    const bool rock = p.material[f.a] == kRock;
    const bool tension = f.mode == BondFailureMode::kTension;
    if (rock) {
      ++(tension ? s.rock_tensile_failures : s.rock_shear_failures);
    } else {
      ++(tension ? s.tensile_failures : s.shear_failures);
    }
  }
  s.overlap_p99 = proppant_overlap_p99(world, c);
  s.platen_stress = c.top_stress(world);
  s.bottom_platen_stress = c.bottom_stress(world);
}

}  // namespace chanfrac::dem::channel_cell
