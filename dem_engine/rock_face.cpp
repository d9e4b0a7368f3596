// Fracture faces on an elastic half-space: heights, grain contacts (contact_law.hpp), face updates,
// density scaling with the face contacts, face-based apertures.
#include "dem_engine/rock_face.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <utility>

#include "dem_engine/contact_law.hpp"
#include "dem_engine/require.hpp"
#include "dem_engine/world.hpp"

namespace chanfrac::dem {
namespace {

[[noreturn]] void bad(const std::string& field, double value, const std::string& range) {
  detail::reject("half-space rock", field, value, range);
}

/// Largest inverse squared critical step a face contact adds to grain i: max(k_n/m̃, k_s R²/Ĩ) [1/s²].
double face_rate(const ParticleState& p, const Material& m, std::size_t i) {
  const double r = p.radius[i];
  const double kn = particle_normal_stiffness(m, r), ks = particle_shear_stiffness(m, r);
  return std::max(kn / (p.mass[i] * p.density_scale[i]), ks * r * r / (p.inertia[i] * p.density_scale[i]));
}

}  // namespace

void validate(const HalfSpaceRock& r) {
  plane_strain_modulus(r.modulus, r.poisson);  // throws for E ≤ 0 or ν outside [0, 0.5)
  if (r.grid < 4 || r.grid > 4096 || r.grid % 2 != 0) {
    bad("grid", static_cast<double>(r.grid), "an even number in [4, 4096]");
  }
  if (r.update_interval < 1) bad("update_interval", 0.0, ">= 1 step");
  if (!(r.relaxation > 0.0) || r.relaxation > 1.0) bad("relaxation", r.relaxation, "in (0, 1]");
}

RockFace::RockFace(const RockFaceSpec& spec)
    : spec_(spec),
      half_space_({.side = spec.side,
                   .grid = spec.rock.grid,
                   .modulus = spec.rock.modulus,
                   .poisson = spec.rock.poisson,
                   .kernel = spec.rock.kernel}),
      n_(spec.rock.grid),
      h_(spec.side / static_cast<double>(spec.rock.grid)),
      mean_(spec.mean_height) {
  validate(spec.rock);
  u_.assign(n_ * n_, 0.0);
  p_.assign(n_ * n_, 0.0);
  force_sum_.assign(n_ * n_, 0.0);
}

RockFace::Stencil RockFace::stencil(double x, double y) const {
  const auto n = static_cast<double>(n_);
  double sx = (x - spec_.origin_x) / h_, sy = (y - spec_.origin_y) / h_;
  sx -= n * std::floor(sx / n);
  sy -= n * std::floor(sy / n);
  const double fx0 = std::floor(sx), fy0 = std::floor(sy);
  Stencil s{};
  s.i0 = std::min(static_cast<std::size_t>(fx0), n_ - 1);
  s.j0 = std::min(static_cast<std::size_t>(fy0), n_ - 1);
  s.i1 = (s.i0 + 1) % n_;
  s.j1 = (s.j0 + 1) % n_;
  s.fx = std::clamp(sx - fx0, 0.0, 1.0);
  s.fy = std::clamp(sy - fy0, 0.0, 1.0);
  return s;
}

double RockFace::height(double x, double y) const {
  const Stencil s = stencil(x, y);
  const double u = (1.0 - s.fy) * ((1.0 - s.fx) * u_[s.j0 * n_ + s.i0] + s.fx * u_[s.j0 * n_ + s.i1]) +
                   s.fy * ((1.0 - s.fx) * u_[s.j1 * n_ + s.i0] + s.fx * u_[s.j1 * n_ + s.i1]);
  return mean_ - normal_sign() * u;
}

Vec3 RockFace::node_position(std::size_t ix, std::size_t iy) const {
  return {spec_.origin_x + static_cast<double>(ix) * h_, spec_.origin_y + static_cast<double>(iy) * h_,
          node_height(ix, iy)};
}

double RockFace::max_height() const { return spec_.facing_up ? mean_ - u_min_ : mean_ + u_max_; }

double RockFace::min_height() const { return spec_.facing_up ? mean_ - u_max_ : mean_ + u_min_; }

void RockFace::begin(std::size_t grains) {
  if (shear_.size() != grains) shear_.assign(grains, Vec3{});
  totals_ = {};
  ++accumulated_steps_;
}

void RockFace::contact(const World& world, std::size_t i, std::size_t slot, Vec3& f, Vec3& t) {
  const ParticleState& p = world.particles();
  const double s = normal_sign();
  const double dist = s * (p.z[i] - height(p.x[i], p.y[i]));
  const double overlap = p.radius[i] - dist;
  if (overlap <= 0.0) {
    shear_[slot] = {};
    return;
  }
  const Vec3 n{0.0, 0.0, s};
  // The grain against a rigid face (the rock's compliance is the half-space's): the wall law of
  // contact_law.hpp with an infinitely stiff wall of the face material's friction.
  const double inf = std::numeric_limits<double>::infinity();
  const ContactSetup c =
      make_wall_contact(world.materials()[p.material[i]], p.radius[i], inf, inf, spec_.material.friction,
                        p.mass[i] * p.density_scale[i], world.settings().damping);
  const PairGeom g =
      wall_pair_geom(n, dist, p.radius[i], p.velocity(i), p.spin(i), Vec3{0.0, 0.0, velocity_});
  PairForce out;
  contact_force(c.model, g, c.c, shear_[slot], out, world.settings().timestep);
  const double fn = s * out.f.z;  // the shear force lies in the face plane (n = ±z)
  f += out.f;
  t += out.tj;
  totals_.force += fn;
  totals_.stiffness += contact_normal_stiffness(c.model, c.c, overlap);
  ++totals_.contacts;
  const Stencil st = stencil(p.x[i], p.y[i]);
  force_sum_[st.j0 * n_ + st.i0] += fn * (1.0 - st.fx) * (1.0 - st.fy);
  force_sum_[st.j0 * n_ + st.i1] += fn * st.fx * (1.0 - st.fy);
  force_sum_[st.j1 * n_ + st.i0] += fn * (1.0 - st.fx) * st.fy;
  force_sum_[st.j1 * n_ + st.i1] += fn * st.fx * st.fy;
}

void RockFace::update() {
  if (accumulated_steps_ == 0) return;
  // One pass in, one out (the face update runs every few steps): the pressure goes straight into the
  // operator's buffer (and p_, for pressure()) while the sums are cleared; the relaxation, its residual
  // and the extremes of u are one pass over the displacements left in the buffer.
  const double scale = 1.0 / (static_cast<double>(accumulated_steps_) * h_ * h_);
  const std::span<double> buf = half_space_.buffer();
  const std::size_t nn = u_.size();
  for (std::size_t k = 0; k < nn; ++k) {
    const double pk = force_sum_[k] * scale;
    p_[k] = pk;
    buf[k] = pk;
    force_sum_[k] = 0.0;
  }
  half_space_.solve_in_place();
  const double w = spec_.rock.relaxation;
  double residual = 0.0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < nn; ++k) {
    const double d = buf[k] - u_[k];
    residual = std::max(residual, std::abs(d));
    const double u = u_[k] + w * d;
    u_[k] = u;
    if (u < lo) lo = u;  // the first smallest and the last largest, as std::minmax_element
    if (!(u < hi)) hi = u;
  }
  residual_ = residual;
  u_min_ = lo;
  u_max_ = hi;
  accumulated_steps_ = 0;
}

FractureFaces::FractureFaces(const RockFaceSpec& bottom, const RockFaceSpec& top,
                             std::vector<std::size_t> grains)
    : bottom_(bottom), top_(top), grains_(std::move(grains)), near_face_(grains_.size(), 0) {}

bool FractureFaces::reach_valid(const World& world, double bottom_hi, double top_lo) const {
  if (reach_.world != &world || reach_.world_builds != world.neighbour_rebuilds()) return false;
  // A grain left out had z − R ≥ bottom_hi + extent (or z + R ≤ top_lo − extent) at the World's last
  // neighbour build and is at most drift_bound() from there. NaN (a blown-up state) rebuilds.
  const double moved = world.drift_bound() + std::max(0.0, bottom_hi - reach_.bottom_hi) +
                       std::max(0.0, reach_.top_lo - top_lo);
  return moved <= reach_.extent - 1e-3 * reach_.margin;  // 0.1 % of the margin for the roundings
}

void FractureFaces::build_reach(World& world, double bottom_hi, double top_lo) {
  ParticleState& p = world.particles();
  if (reach_.world == nullptr || reach_margin_ > 0.0) {
    double rmax = 0.0;
    for (std::size_t i : grains_) rmax = std::max(rmax, p.radius[i]);
    reach_.margin = reach_margin_ > 0.0 ? reach_margin_ : 0.3 * rmax;
  }
  // From the World's drift reference (its positions at the last neighbour build), with the margin plus
  // the drift so far: the list then holds until the drift grows by another margin (less the faces' motion)
  // or the World takes a new reference. With a rebuild pending the reference is stale: the current
  // positions (a list for this call: drift_bound() is infinite until the World has a new reference).
  const double drift = world.drift_bound();
  const bool pending = !(drift < std::numeric_limits<double>::infinity());
  const double m = reach_.margin + (pending ? 0.0 : drift);
  reach_.grains.clear();
  for (std::size_t k = 0; k < grains_.size(); ++k) {
    const std::size_t i = grains_[k];
    const double z = pending ? p.z[i] : world.reference_z(i);
    if (z - p.radius[i] < bottom_hi + m || z + p.radius[i] > top_lo - m) {
      reach_.grains.push_back(static_cast<std::uint32_t>(k));
    } else {  // no face load until it is back in the list (apply() sets only the list's grains)
      p.set_applied_force(i, {});
      p.set_applied_torque(i, {});
    }
  }
  reach_.extent = m;
  reach_.bottom_hi = bottom_hi;
  reach_.top_lo = top_lo;
  reach_.world_builds = world.neighbour_rebuilds();  // pending: the next step rebuilds, so does the list
  reach_.world = &world;
  ++reach_.rebuilds;
}

void FractureFaces::apply(World& world) {
  ParticleState& p = world.particles();
  bottom_.begin(grains_.size());
  top_.begin(grains_.size());
  // Grains whose lowest point is above the bottom face's highest point (or whose highest is below the
  // top face's lowest) cannot touch it; the near-face list holds every grain that may pass that test.
  const double bottom_hi = bottom_.max_height(), top_lo = top_.min_height();
  if (!reach_valid(world, bottom_hi, top_lo)) build_reach(world, bottom_hi, top_lo);
  for (const std::uint32_t k : reach_.grains) {
    const std::size_t i = grains_[k];
    Vec3 f{}, t{};
    if (p.z[i] - p.radius[i] < bottom_hi) bottom_.contact(world, i, k, f, t);
    if (p.z[i] + p.radius[i] > top_lo) top_.contact(world, i, k, f, t);
    p.set_applied_force(i, f);
    p.set_applied_torque(i, t);
  }
  if (++calls_ % bottom_.spec().rock.update_interval == 0) {
    bottom_.update();
    top_.update();
  }
}

void FractureFaces::advance(double dt) {
  bottom_.advance(dt);
  top_.advance(dt);
}

double FractureFaces::apply_density_scaling(World& world, double target_dt, bool keep_larger) {
  ParticleState& p = world.particles();
  if (base_scale_.size() == grains_.size()) {
    for (std::size_t k = 0; k < grains_.size(); ++k) p.density_scale[grains_[k]] = base_scale_[k];
  }
  double fmax = world.apply_density_scaling(target_dt, keep_larger);
  base_scale_.resize(grains_.size());
  const double bottom_hi = bottom_.max_height(), top_lo = top_.min_height();
  for (std::size_t k = 0; k < grains_.size(); ++k) {
    const std::size_t i = grains_[k];
    base_scale_[k] = p.density_scale[i];
    const double d = 2.0 * p.radius[i];
    if (p.z[i] - d < bottom_hi || p.z[i] + d > top_lo) near_face_[k] = 1;
    if (near_face_[k] == 0) continue;
    const Material& m = world.materials()[p.material[i]];
    const double physical = face_rate(p, m, i) * p.density_scale[i];  // rate at scale 1
    p.density_scale[i] += target_dt * target_dt * physical;
    fmax = std::max(fmax, p.density_scale[i]);
  }
  return fmax;
}

double FractureFaces::critical_timestep(World& world) const {
  const double dt_w = world.critical_timestep();
  const ParticleState& p = world.particles();
  double rate = 0.0;
  for (std::size_t i : grains_) rate = std::max(rate, face_rate(p, world.materials()[p.material[i]], i));
  const double inv = (std::isfinite(dt_w) ? 1.0 / (dt_w * dt_w) : 0.0) + rate;
  return inv > 0.0 ? 1.0 / std::sqrt(inv) : std::numeric_limits<double>::infinity();
}

FaceApertures measure_face_apertures(const FractureFaces& faces, double pillar_radius) {
  const RockFace& b = faces.bottom();
  const RockFace& t = faces.top();
  const std::size_t n = b.grid();
  const double h = b.spacing();
  const auto gap = [&](std::size_t ix, std::size_t iy) {
    return t.node_height(ix, iy) - b.node_height(ix, iy);
  };
  FaceApertures a;
  // Channel lines: node row 0 and column 0 (x or y = −l/2 ≡ +l/2); the corner node counted once.
  double sum = 0.0;
  std::size_t cnt = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sum += gap(k, 0);
    ++cnt;
    if (k > 0) {
      sum += gap(0, k);
      ++cnt;
    }
  }
  a.channel = sum / static_cast<double>(cnt);
  const std::size_t c = n / 2;  // node on the pillar axis
  a.pillar = gap(c, c);
  for (std::size_t d = 0; d <= c; ++d) {
    double g = 0.0;
    std::size_t m = 0;
    for (const auto& [ix, iy] :
         {std::pair{c + d, c}, std::pair{c - d, c}, std::pair{c, c + d}, std::pair{c, c - d}}) {
      if (ix >= n || iy >= n) continue;  // d = n/2: c + d wraps onto node 0, counted by c − d
      g += gap(ix, iy);
      ++m;
    }
    a.profile.push_back({static_cast<double>(d) * h, g / static_cast<double>(m), m});
  }
  a.slab_bottom = -std::numeric_limits<double>::infinity();
  a.slab_top = std::numeric_limits<double>::infinity();
  for (std::size_t iy = 0; iy < n; ++iy) {
    for (std::size_t ix = 0; ix < n; ++ix) {
      const double x = (static_cast<double>(ix) - static_cast<double>(c)) * h;
      const double y = (static_cast<double>(iy) - static_cast<double>(c)) * h;
      if (x * x + y * y > pillar_radius * pillar_radius) continue;
      a.slab_bottom = std::max(a.slab_bottom, b.node_height(ix, iy));
      a.slab_top = std::min(a.slab_top, t.node_height(ix, iy));
    }
  }
  return a;
}

}  // namespace chanfrac::dem
