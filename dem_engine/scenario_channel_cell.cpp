// Channel cell scenario, in stages: inputs → geometry → materials → rock plates and platens → pillar
// pack and bonds → time step → measure before loading → stress stages (servo, equilibrium, measure).
#include "dem_engine/scenario_channel_cell.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "dem_engine/contact_law.hpp"
#include "dem_engine/measure.hpp"
#include "dem_engine/require.hpp"
#include "dem_engine/specimen.hpp"
#include "dem_engine/world.hpp"

namespace chanfrac::dem {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

[[noreturn]] void bad(const std::string& field, double value, const std::string& range) {
  detail::reject("channel cell", field, value, range);
}

constexpr std::uint16_t kRock = 0;
constexpr std::uint16_t kProppant = 1;

/// Linear-interpolated percentile q ∈ [0, 1] of a non-empty sample (sorted in place).
double percentile(std::vector<double>& v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  const double f = pos - static_cast<double>(lo);
  return v[lo] + f * (v[hi] - v[lo]);
}

/// Everything the stages need to measure the cell.
struct Cell {
  double l = 0.0;  ///< cell side
  double a = 0.0;  ///< lattice constant
  double r = 0.0;  ///< pillar radius (mould)
  std::size_t top_wall = 0, bottom_wall = 0;
  std::size_t proppant_first = 0, proppant_count = 0;
  std::vector<std::size_t> top_surface, bottom_surface;  ///< tracked plate faces
  std::size_t top_plate_first = 0, top_plate_count = 0;
  double requested_sphere_radius = 0.0;
  const FractureFaces* faces = nullptr;  ///< half-space rock (then no plates, walls or surfaces)

  /// Top / bottom platen stress over l² (half-space: the faces' normal force), compression positive.
  [[nodiscard]] double top_stress(const World& w) const {
    return faces != nullptr ? faces->top().totals().force / (l * l) : w.wall_state(top_wall).stress;
  }
  [[nodiscard]] double bottom_stress(const World& w) const {
    return faces != nullptr ? faces->bottom().totals().force / (l * l) : w.wall_state(bottom_wall).stress;
  }

  [[nodiscard]] double wrap(double v) const { return v - l * std::round(v / l); }
  [[nodiscard]] bool is_proppant(std::size_t i) const {
    return i >= proppant_first && i < proppant_first + proppant_count;
  }
};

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

/// The faces of the two plates meet over the pillar footprint (measure()).
class PlatesTouch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Void fraction of the proppant union in each measurement sphere, sampled on a regular grid of
/// kVoidGrid points per sphere diameter (the points of the grid that fall inside the sphere).
constexpr int kVoidGrid = 16;

struct VoidFraction {
  double mean = 0.0;
  double stddev = 0.0;
};

VoidFraction void_fraction(const World& world, const Cell& c, const std::vector<MeasurementSphere>& spheres) {
  const ParticleState& p = world.particles();
  // Hash grid of the proppant (wrapped x, y) with cells of the largest diameter.
  double rmax = 0.0;
  for (std::size_t i = c.proppant_first; i < c.proppant_first + c.proppant_count; ++i)
    rmax = std::max(rmax, p.radius[i]);
  const double h = 2.0 * rmax;
  struct Key {
    long x, y, z;
    bool operator==(const Key&) const = default;
  };
  const auto key_of = [h](double x, double y, double z) {
    return Key{static_cast<long>(std::floor(x / h)), static_cast<long>(std::floor(y / h)),
               static_cast<long>(std::floor(z / h))};
  };
  const auto hash = [](const Key& k) {
    return static_cast<std::size_t>((k.x * 73856093L) ^ (k.y * 19349663L) ^ (k.z * 83492791L));
  };
  std::vector<std::vector<std::size_t>> buckets(std::max<std::size_t>(64, 2 * c.proppant_count));
  std::vector<std::array<double, 3>> pos(p.size());
  for (std::size_t i = c.proppant_first; i < c.proppant_first + c.proppant_count; ++i) {
    pos[i] = {c.wrap(p.x[i]), c.wrap(p.y[i]), p.z[i]};
    buckets[hash(key_of(pos[i][0], pos[i][1], pos[i][2])) % buckets.size()].push_back(i);
  }
  std::vector<double> per;
  per.reserve(spheres.size());
  for (const MeasurementSphere& ms : spheres) {
    const double step = 2.0 * ms.radius / kVoidGrid;
    std::size_t inside = 0, covered = 0;
    for (int ix = 0; ix < kVoidGrid; ++ix) {
      for (int iy = 0; iy < kVoidGrid; ++iy) {
        for (int iz = 0; iz < kVoidGrid; ++iz) {
          const double dx = (ix + 0.5) * step - ms.radius, dy = (iy + 0.5) * step - ms.radius,
                       dz = (iz + 0.5) * step - ms.radius;
          if (dx * dx + dy * dy + dz * dz > ms.radius * ms.radius) continue;
          ++inside;
          const double x = ms.centre.x + dx, y = ms.centre.y + dy, z = ms.centre.z + dz;
          const Key k0 = key_of(x, y, z);
          bool hit = false;
          for (long ox = -1; ox <= 1 && !hit; ++ox) {
            for (long oy = -1; oy <= 1 && !hit; ++oy) {
              for (long oz = -1; oz <= 1 && !hit; ++oz) {
                const Key k{k0.x + ox, k0.y + oy, k0.z + oz};
                for (std::size_t i : buckets[hash(k) % buckets.size()]) {
                  const double ex = pos[i][0] - x, ey = pos[i][1] - y, ez = pos[i][2] - z;
                  if (ex * ex + ey * ey + ez * ez < p.radius[i] * p.radius[i]) {
                    hit = true;
                    break;
                  }
                }
              }
            }
          }
          covered += hit ? 1 : 0;
        }
      }
    }
    per.push_back(inside > 0 ? 1.0 - static_cast<double>(covered) / static_cast<double>(inside) : 0.0);
  }
  VoidFraction out;
  if (per.empty()) return out;
  for (double v : per) out.mean += v;
  out.mean /= static_cast<double>(per.size());
  if (per.size() > 1) {
    double ss = 0.0;
    for (double v : per) ss += (v - out.mean) * (v - out.mean);
    out.stddev = std::sqrt(ss / static_cast<double>(per.size() - 1));
  }
  return out;
}

/// All per-stage measurements except the loading bookkeeping (stress, steps, convergence).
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

void measure(const World& world, const Cell& c, ChannelCellStage& s) {
  const ParticleState& p = world.particles();
  double slab_lo = -std::numeric_limits<double>::infinity();
  double slab_hi = std::numeric_limits<double>::infinity();
  if (c.faces != nullptr) {
    measure_faces(c, s, slab_lo, slab_hi);
  } else {
    const double half = 0.5 * c.l;
    s.channel_aperture = face_gap(world, c, [&](double x, double y) {
      return std::min(half - std::abs(x), half - std::abs(y)) <= 0.51 * c.a;
    });
    const double rc2 = (0.75 * c.a) * (0.75 * c.a);
    s.pillar_aperture = face_gap(world, c, [&](double x, double y) { return x * x + y * y <= rc2; });
    s.profile = aperture_profile(world, c);
    // Porosity slab: between the plate faces over the pillar footprint.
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
  const VoidFraction vf = void_fraction(world, c, spheres);
  s.porosity = vf.mean;
  s.porosity_stddev = vf.stddev;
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
  s.platen_stress = c.top_stress(world);
  s.bottom_platen_stress = c.bottom_stress(world);
}

/// Servo signal conditioning: the face force is averaged exponentially over this many steps and the
/// platen velocity changes by at most max_speed / kServoRampSteps per step, so the servo does not
/// excite (and then feed on) the rock plate's own vibration, whose period is a few steps.
constexpr double kServoSmoothingSteps = 20.0;
constexpr double kServoRampSteps = 100.0;
/// The face force is sampled every this many steps (a sample costs about a quarter of a step).
constexpr std::size_t kServoSampleSteps = 5;

/// What the pillar does to the top plate: the upward force of the proppant contacts on the top plate
/// and the Σ k_n of those touching contacts.
struct FaceLoad {
  double force = 0.0;      ///< [N], compression positive
  double stiffness = 0.0;  ///< [N/m]
};

FaceLoad face_load(const World& world, const std::vector<char>& top_plate, const Material& rock,
                   const Material& proppant) {
  const ParticleState& p = world.particles();
  FaceLoad f;
  world.for_each_contact([&](const ContactInfo& ci) {
    if (!ci.touching) return;
    const bool at = top_plate[ci.a] != 0, bt = top_plate[ci.b] != 0;
    if (at == bt) return;
    const std::size_t ir = at ? ci.a : ci.b, ip = at ? ci.b : ci.a;
    if (p.material[ip] != kProppant) return;
    f.force += at ? -ci.force.z : ci.force.z;  // ci.force acts on b
    f.stiffness += make_contact_params(rock, p.radius[ir], proppant, p.radius[ip]).kn;
  });
  return f;
}

/// Adds one plate (a bonded BCC slab of L layers) with its back layer glued to `wall` and its face
/// (the layer towards the pillar) tracked. `face_up`: the face is the top layer (bottom plate).
void add_plate(World& world, const ChannelCellSpec& spec, Cell& c, double z_lo, double z_hi, bool face_up,
               std::size_t wall) {
  const double R = spec.rock_radius;
  BccBoxSpec bs;
  bs.radius = R;
  const double shift = -0.25 * c.a;  // corner rows on x, y = ±l/2 and on the centre lines
  bs.box.lo = {-0.5 * c.l + shift, -0.5 * c.l + shift, z_lo};
  bs.box.hi = {0.5 * c.l + shift, 0.5 * c.l + shift, z_hi};
  bs.periodic_x = true;
  bs.periodic_y = true;
  bs.seed = spec.seed;
  const SphereSet set = bcc_box(bs);
  const std::size_t first = add_spheres(world, set, kRock, kFlagNone);
  ParticleState& p = world.particles();
  const double z_first = z_lo + R;
  const int last = spec.plate_layers - 1;
  for (std::size_t k = 0; k < set.size(); ++k) {
    const std::size_t i = first + k;
    const auto layer = static_cast<int>(std::lround((p.z[i] - z_first) / (0.5 * c.a)));
    const int back = face_up ? 0 : last;
    const int face = face_up ? last : 0;
    if (layer == back) {
      p.flags[i] = static_cast<std::uint8_t>(p.flags[i] | kFlagDriven);
      p.driver[i] = static_cast<std::int32_t>(wall);
    } else if (layer == face) {
      p.flags[i] = static_cast<std::uint8_t>(p.flags[i] | kFlagTracked);
      (face_up ? c.bottom_surface : c.top_surface).push_back(i);
    }
  }
  world.invalidate_neighbours();
}

}  // namespace

double channel_cell_side_nominal(double tau, double pillar_radius) {
  const double tau_max = std::numbers::pi / (4.0 - std::numbers::pi);
  if (!(tau > 0.0) || tau > tau_max * (1.0 + 1e-12)) bad("tau", tau, "in (0, pi/(4 - pi) = 3.66]");
  if (!(pillar_radius > 0.0)) bad("pillar_radius", pillar_radius, "> 0 m");
  const double ratio = std::sqrt(tau / (std::numbers::pi * (1.0 + tau)));
  return pillar_radius / std::min(ratio, 0.5);
}

double channel_cell_tau(double cell_side, double pillar_radius) {
  if (!(pillar_radius > 0.0)) bad("pillar_radius", pillar_radius, "> 0 m");
  if (!(cell_side >= 2.0 * pillar_radius * (1.0 - 1e-12)))
    bad("cell_side", cell_side, ">= 2 x pillar radius");
  const double q = std::numbers::pi * (pillar_radius / cell_side) * (pillar_radius / cell_side);
  return q / (1.0 - q);
}

double channel_cell_side(double tau, double pillar_radius, double rock_radius) {
  const double nominal = channel_cell_side_nominal(tau, pillar_radius);
  const double a = bcc_lattice_constant(rock_radius);
  double l = bcc_periodic_extent(nominal, rock_radius);
  while (l < 2.0 * pillar_radius * (1.0 - 1e-12)) l += a;
  return l;
}

void validate(const ChannelCellSpec& s) {
  channel_cell_side_nominal(s.tau, s.pillar_radius);
  if (!(s.pillar_height > 0.0)) bad("pillar_height", s.pillar_height, "> 0 m");
  if (!(s.proppant_r_min > 0.0)) bad("proppant_r_min", s.proppant_r_min, "> 0 m");
  if (!(s.proppant_r_max >= s.proppant_r_min)) bad("proppant_r_max", s.proppant_r_max, ">= proppant_r_min");
  if (!(s.proppant_r_max < 0.5 * s.pillar_height))
    bad("proppant_r_max", s.proppant_r_max, "< pillar_height / 2");
  if (!(s.concentration > 0.0)) bad("concentration", s.concentration, "> 0 kg/m2");
  if (!(s.bond_gap_ratio >= 0.0) || s.bond_gap_ratio > 1.0)
    bad("bond_gap_ratio", s.bond_gap_ratio, "in [0, 1]");
  if (!(s.rock_contact_modulus >= 0.0) || !std::isfinite(s.rock_contact_modulus)) {
    bad("rock_contact_modulus", s.rock_contact_modulus, ">= 0 Pa (0 = the material's value)");
  }
  if (!(s.rock_radius > 0.0)) bad("rock_radius", s.rock_radius, "> 0 m");
  if (s.plate_layers < 2 || s.plate_layers > 100) bad("plate_layers", s.plate_layers, "in [2, 100]");
  if (s.stages.empty()) bad("stages (count)", 0.0, "at least one stage");
  for (std::size_t k = 0; k < s.stages.size(); ++k) {
    if (!(s.stages[k] > 0.0) || !std::isfinite(s.stages[k]))
      bad("stages[" + std::to_string(k) + "]", s.stages[k], "> 0 Pa");
    if (k > 0 && !(s.stages[k] > s.stages[k - 1])) {
      bad("stages[" + std::to_string(k) + "]", s.stages[k], "> the previous stage (strictly increasing)");
    }
  }
  if (!(s.servo_tolerance > 0.0) || s.servo_tolerance >= 1.0)
    bad("servo_tolerance", s.servo_tolerance, "in (0, 1)");
  if (!(s.unbalanced_threshold > 0.0)) bad("unbalanced_threshold", s.unbalanced_threshold, "> 0");
  if (s.max_steps_per_stage < 1) bad("max_steps_per_stage", 0.0, ">= 1");
  if (s.check_interval < 1) bad("check_interval", 0.0, ">= 1");
  if (!(s.servo_relaxation > 0.0) || s.servo_relaxation > 1.0)
    bad("servo_relaxation", s.servo_relaxation, "in (0, 1]");
  if (!(s.platen_max_speed > 0.0)) bad("platen_max_speed", s.platen_max_speed, "> 0 m/s");
  if (!(s.damping >= 0.0) || s.damping >= 1.0) bad("damping", s.damping, "in [0, 1)");
  if (!(s.timestep_safety > 0.0) || s.timestep_safety > 1.0)
    bad("timestep_safety", s.timestep_safety, "in (0, 1]");
  if (s.threads < 0) bad("threads", s.threads, ">= 0");
  if (s.proppant.name.empty() && s.proppant.contact_modulus == 0.0)
    bad("proppant.contact_modulus", 0.0, "set (material not given)");
  if (s.rock.name.empty() && s.rock.contact_modulus == 0.0)
    bad("rock.contact_modulus", 0.0, "set (material not given)");
  validate(s.proppant);
  validate(s.rock);
  if (s.rock_model == RockModel::kHalfSpace) validate(s.half_space);
  const double phi = s.concentration / (s.proppant.density * s.pillar_height);
  if (phi < 0.05 || phi > 0.66) {
    bad("concentration / (proppant density x pillar height)", phi, "in [0.05, 0.66] (pack solid fraction)");
  }
}

double channel_cell_fitted_rock_radius(double tau, double pillar_radius, double rock_radius) {
  const double l = channel_cell_side_nominal(tau, pillar_radius);
  const double a = bcc_lattice_constant(rock_radius);
  const double n = std::max(2.0, std::round(l / a));
  return l * std::sqrt(3.0) / (4.0 * n);
}

ChannelCellResult run_channel_cell(const ChannelCellSpec& spec_in, const ChannelCellCallback& progress) {
  const auto t_start = Clock::now();
  validate(spec_in);
  ChannelCellSpec spec = spec_in;
  const bool half_space = spec.rock_model == RockModel::kHalfSpace;
  if (spec.fit_rock_to_cell && !half_space) {
    spec.rock_radius = channel_cell_fitted_rock_radius(spec.tau, spec.pillar_radius, spec.rock_radius);
  }
  ChannelCellResult res;

  // ---- geometry ----------------------------------------------------------------------------------
  Cell c;
  c.r = spec.pillar_radius;
  c.a = bcc_lattice_constant(spec.rock_radius);
  if (half_space) {  // no lattice: the nominal side, the face grid spacing in place of a
    c.l = channel_cell_side_nominal(spec.tau, spec.pillar_radius);
    c.a = c.l / static_cast<double>(spec.half_space.grid);
    spec.rock_radius = 0.0;
    spec.plate_layers = 1;
  } else if (spec.fit_rock_to_cell) {
    c.l = channel_cell_side_nominal(spec.tau, spec.pillar_radius);
    c.a = c.l / std::round(c.l / c.a);  // the same number, free of round-off in l / a
  } else {
    c.l = channel_cell_side(spec.tau, spec.pillar_radius, spec.rock_radius);
  }
  res.rock_radius = spec.rock_radius;
  const double h0 = spec.pillar_height;
  const double R = spec.rock_radius;
  const double T = half_space ? 0.0 : 2.0 * R + 0.5 * c.a * static_cast<double>(spec.plate_layers - 1);
  res.cell_side = c.l;
  res.tau_actual = channel_cell_tau(c.l, c.r);
  res.lattice_constant = half_space ? 0.0 : c.a;
  res.plate_thickness = T;
  res.target_solid_fraction = spec.concentration / (spec.proppant.density * h0);

  // ---- materials ---------------------------------------------------------------------------------
  const Material rock = with_contact_modulus(spec.rock, spec.rock_contact_modulus);
  res.rock_contact_modulus = rock.contact_modulus;
  res.rock_bond_modulus = rock.bond_modulus;

  WorldSettings ws;
  ws.timestep = 1e-9;  // replaced below once the critical step is known
  ws.local_damping = spec.damping;
  ws.box.lo = {-0.5 * c.l, -0.5 * c.l, -T - c.l};
  ws.box.hi = {0.5 * c.l, 0.5 * c.l, h0 + T + c.l};
  ws.box.periodic = {true, true, false};
  ws.threads = spec.threads;
  World world(ws, {rock, spec.proppant});

  // ---- rock plates and platens (bottom fixed, top servo-driven by hand below) ----------------------
  if (!half_space) {
    Wall bottom;
    bottom.point = {0.0, 0.0, -T};
    bottom.normal = {0.0, 0.0, 1.0};
    bottom.servo.area = c.l * c.l;
    Wall top = bottom;
    top.point = {0.0, 0.0, h0 + T};
    top.normal = {0.0, 0.0, -1.0};
    c.bottom_wall = world.add_wall(bottom);
    c.top_wall = world.add_wall(top);
    const double eps = 1e-6 * c.a;  // keeps the last layer inside the box against round-off
    add_plate(world, spec, c, -T, eps, true, c.bottom_wall);
    c.top_plate_first = world.particles().size();
    add_plate(world, spec, c, h0, h0 + T + eps, false, c.top_wall);
    c.top_plate_count = world.particles().size() - c.top_plate_first;
    res.rock_particles = world.particles().size();
    res.rock_bonds = install_bonds(world, 0, res.rock_particles, 1e-3 * R).bonds;
  }

  // ---- pillar: radius expansion in the mould, then bonds --------------------------------------------
  const PackResult pack = pack_by_radius_expansion(pillar_pack_spec(
      c.r, h0, spec.proppant_r_min, spec.proppant_r_max, res.target_solid_fraction, spec.proppant,
      {spec.pack_growth_stages, spec.pack_relax_ratio, spec.pack_max_steps_per_stage,
       spec.pack_max_final_steps, spec.threads, spec.seed}));
  res.pack_converged = pack.converged;
  res.pack_steps = pack.steps;
  double solid = 0.0, rsum = 0.0;
  for (double ri : pack.spheres.radii) {
    solid += 4.0 / 3.0 * std::numbers::pi * ri * ri * ri;
    rsum += ri;
  }
  res.pack_solid_fraction = solid / (std::numbers::pi * c.r * c.r * h0);
  const double r_mean = rsum / static_cast<double>(pack.spheres.size());
  c.requested_sphere_radius = 7.0 * r_mean;
  c.proppant_first = add_spheres(world, pack.spheres, kProppant, kFlagNone);
  c.proppant_count = pack.spheres.size();
  res.proppant_particles = c.proppant_count;
  const BondReport br =
      install_bonds(world, c.proppant_first, c.proppant_count, spec.bond_gap_ratio * r_mean);
  res.initial_bonds = br.bonds;
  res.bond_coordination = br.coordination;

  // ---- half-space rock: the two faces (bottom mean at 0, top mean at h0), coupled to the proppant ----
  std::optional<FractureFaces> faces;
  if (half_space) {
    RockFaceSpec fs{.side = c.l,
                    .origin_x = -0.5 * c.l,
                    .origin_y = -0.5 * c.l,
                    .mean_height = 0.0,
                    .facing_up = true,
                    .rock = spec.half_space,
                    .material = spec.rock};
    RockFaceSpec ts = fs;
    ts.mean_height = h0;
    ts.facing_up = false;
    std::vector<std::size_t> grains(c.proppant_count);
    for (std::size_t k = 0; k < c.proppant_count; ++k) grains[k] = c.proppant_first + k;
    faces.emplace(fs, ts, std::move(grains));
    c.faces = &*faces;
  }
  const auto scale_inertia = [&](double target_dt, bool keep_larger) {
    return faces ? faces->apply_density_scaling(world, target_dt, keep_larger)
                 : world.apply_density_scaling(target_dt, keep_larger);
  };
  const auto critical_step = [&] {
    return faces ? faces->critical_timestep(world) : world.critical_timestep();
  };

  // ---- time step and density scaling ---------------------------------------------------------------
  ParticleState& p = world.particles();
  if (spec.density_scaling) {
    for (std::size_t i = 0; i < c.proppant_first; ++i) p.density_scale[i] = 1e12;  // rock out of the min
    const double dt_p = world.critical_timestep();
    for (std::size_t i = 0; i < c.proppant_first; ++i) p.density_scale[i] = 1.0;
    res.timestep = spec.timestep_safety * dt_p;
    world.set_timestep(res.timestep);
    res.max_density_scale = scale_inertia(dt_p, false);
  } else {
    res.timestep = spec.timestep_safety * critical_step();
    world.set_timestep(res.timestep);
  }
  if (!(res.timestep > 0.0) || !std::isfinite(res.timestep)) {
    throw std::runtime_error("channel cell: no finite critical time step (no particle has a neighbour)");
  }

  // ---- before loading -------------------------------------------------------------------------------
  measure(world, c, res.initial);
  res.setup_seconds = seconds_since(t_start);
  const auto report = [&](std::size_t k, double target, double ratio, std::size_t steps,
                          const ChannelCellStage* done) {
    if (!progress) return;
    ChannelCellProgress pr;
    pr.stage = k;
    pr.stage_count = spec.stages.size();
    pr.target_stress = target;
    pr.platen_stress = c.top_stress(world);
    pr.unbalanced_ratio = ratio;
    pr.stage_steps = steps;
    pr.particles = world.particles().size();
    pr.stage_done = done != nullptr;
    pr.done_stage = done;
    pr.world = &world;
    pr.faces = c.faces;
    progress(pr);
  };
  report(0, 0.0, 0.0, 0, &res.initial);

  // ---- stress stages ----------------------------------------------------------------------------------
  const double area = c.l * c.l;
  std::vector<char> top_plate(world.particles().size(), 0);
  for (std::size_t i = c.top_plate_first; i < c.top_plate_first + c.top_plate_count; ++i) top_plate[i] = 1;
  for (std::size_t k = 0; k < spec.stages.size(); ++k) {
    const auto t_stage = Clock::now();
    const double target = spec.stages[k];
    if (spec.density_scaling && k > 0) {
      res.max_density_scale =
          std::max(res.max_density_scale, scale_inertia(res.timestep / spec.timestep_safety, true));
    } else if (!spec.density_scaling && k > 0) {
      const double dt = std::min(res.timestep, spec.timestep_safety * critical_step());
      res.timestep = dt;
      world.set_timestep(dt);
    }
    ChannelCellStage st;
    st.target_stress = target;
    double ratio = std::numeric_limits<double>::infinity();
    std::size_t steps = 0;
    const auto load_now = [&] {
      if (faces) return FaceLoad{faces->top().totals().force, faces->top().totals().stiffness};
      return face_load(world, top_plate, rock, spec.proppant);
    };
    FaceLoad fl = load_now();
    double force_avg = fl.force;
    double vn = 0.0;  // the platen is at rest between stages
    while (steps < spec.max_steps_per_stage) {
      if (steps % kServoSampleSteps == 0) {
        fl = load_now();
        force_avg += (fl.force - force_avg) * (static_cast<double>(kServoSampleSteps) / kServoSmoothingSteps);
      }
      const double dt = world.settings().timestep;
      const double err = target * area - force_avg;
      double v_want = fl.stiffness > 0.0 ? spec.servo_relaxation * err / (fl.stiffness * dt)
                                         : (err > 0.0 ? spec.platen_max_speed : -spec.platen_max_speed);
      v_want = std::clamp(v_want, -spec.platen_max_speed, spec.platen_max_speed);
      const double dv_max = spec.platen_max_speed / kServoRampSteps;
      vn += std::clamp(v_want - vn, -dv_max, dv_max);
      if (faces) {
        faces->top().set_velocity(-vn);  // positive vn closes
        faces->apply(world);
        world.step();
        faces->advance(dt);
      } else {
        world.wall(c.top_wall).velocity = {0.0, 0.0, -vn};  // normal is −z: positive vn closes
        world.step();
      }
      ++steps;
      if (steps % spec.check_interval != 0) continue;
      const double sigma = c.top_stress(world);
      ratio = world.unbalanced_force_ratio();
      const bool stress_ok = std::abs(sigma - target) < spec.servo_tolerance * target;
      report(k, target, ratio, steps, nullptr);
      if (stress_ok && ratio < spec.unbalanced_threshold) {
        st.converged = true;
        break;
      }
    }
    if (faces) {
      faces->top().set_velocity(0.0);
    } else {
      world.wall(c.top_wall).velocity = {};
    }
    st.steps = steps;
    st.unbalanced_ratio = world.unbalanced_force_ratio();
    try {
      measure(world, c, st);
    } catch (const PlatesTouch&) {
      // The pillar is crushed flat (very small τ carries σ (1 + τ)/τ): no porosity can be measured at
      // this or any higher stage. The stages so far are the result; the rest are not recorded.
      res.closed_at_stress = target;
      res.total_steps += steps;
      break;
    }
    st.wall_seconds = seconds_since(t_stage);
    res.total_steps += steps;
    res.stages.push_back(st);
    report(k, target, st.unbalanced_ratio, steps, &res.stages.back());
  }
  res.wall_seconds = seconds_since(t_start);
  return res;
}

}  // namespace chanfrac::dem
