// World: the public API over World::Impl (construction, particles, bonds, walls, measurements).
#include "dem_engine/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "dem_engine/world_impl.hpp"

namespace chanfrac::dem {
namespace {

void check_settings(const WorldSettings& s) {
  if (!(s.timestep >= 0.0) || !std::isfinite(s.timestep)) {
    throw std::invalid_argument("WorldSettings.timestep = " + std::to_string(s.timestep) +
                                " s must be in [0, inf)");
  }
  if (!(s.local_damping >= 0.0 && s.local_damping < 1.0)) {
    throw std::invalid_argument("WorldSettings.local_damping = " + std::to_string(s.local_damping) +
                                " must be in [0, 1)");
  }
  if (!(s.damping.gamma_n >= 0.0)) {
    throw std::invalid_argument("ContactDamping.gamma_n = " + std::to_string(s.damping.gamma_n) +
                                " 1/s must be in [0, inf)");
  }
  if (!(s.neighbour.skin >= 0.0)) {
    throw std::invalid_argument("NeighbourSettings.skin = " + std::to_string(s.neighbour.skin) +
                                " m must be in [0, inf) (0 = automatic)");
  }
  if (s.parallel_blocks < 1 || s.parallel_blocks > 4096) {
    throw std::invalid_argument("WorldSettings.parallel_blocks = " + std::to_string(s.parallel_blocks) +
                                " must be in [1, 4096]");
  }
  const double lo[3] = {s.box.lo.x, s.box.lo.y, s.box.lo.z};
  const double hi[3] = {s.box.hi.x, s.box.hi.y, s.box.hi.z};
  for (std::size_t a = 0; a < 3; ++a) {
    if (s.box.periodic[a] && !(hi[a] > lo[a])) {
      throw std::invalid_argument("Box: periodic axis " + std::to_string(a) + " needs hi > lo (got [" +
                                  std::to_string(lo[a]) + ", " + std::to_string(hi[a]) + "])");
    }
  }
}

/// Calls f on every per-particle array of p (the particle order of all of them changes together).
template <class F>
void for_each_column(ParticleState& p, const F& f) {
  for (auto* v : {&p.x,      &p.y,      &p.z,      &p.vx,      &p.vy,
                  &p.vz,     &p.wx,     &p.wy,     &p.wz,      &p.fx,
                  &p.fy,     &p.fz,     &p.tx,     &p.ty,      &p.tz,
                  &p.ext_fx, &p.ext_fy, &p.ext_fz, &p.ext_tx,  &p.ext_ty,
                  &p.ext_tz, &p.radius, &p.mass,   &p.inertia, &p.density_scale,
                  &p.x0,     &p.y0,     &p.z0}) {
    f(*v);
  }
  f(p.material);
  f(p.flags);
  f(p.driver);
  f(p.image_x);
  f(p.image_y);
  f(p.image_z);
}

}  // namespace

World::World(WorldSettings settings, std::vector<Material> materials) : impl_(std::make_unique<Impl>()) {
  check_settings(settings);
  if (materials.empty() || materials.size() > 65535) {
    throw std::invalid_argument("World: number of materials = " + std::to_string(materials.size()) +
                                " must be in [1, 65535]");
  }
  validate_materials(materials);
  impl_->settings = settings;
  impl_->materials = std::move(materials);
  for (const auto& m : impl_->materials) impl_->any_hertz |= m.contact_model == ContactModel::kHertzMindlin;
  impl_->update_shifts();
}

World::World(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;
World World::clone() const { return World(std::make_unique<Impl>(*impl_)); }

const WorldSettings& World::settings() const { return impl_->settings; }
void World::set_timestep(double dt) {
  WorldSettings s = impl_->settings;
  s.timestep = dt;
  check_settings(s);
  impl_->settings.timestep = dt;
}
void World::set_local_damping(double alpha) {
  WorldSettings s = impl_->settings;
  s.local_damping = alpha;
  check_settings(s);
  impl_->settings.local_damping = alpha;
}
void World::set_gravity(const Vec3& g) { impl_->settings.gravity = g; }
void World::set_contact_damping(const ContactDamping& d) {
  WorldSettings s = impl_->settings;
  s.damping = d;
  check_settings(s);
  impl_->settings.damping = d;
  impl_->need_rebuild = true;
}
void World::set_threads(int threads) { impl_->settings.threads = std::max(0, threads); }
const std::vector<Material>& World::materials() const { return impl_->materials; }

std::size_t World::add_particle(const Vec3& position, double radius, std::uint16_t material,
                                std::uint8_t flags) {
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument("add_particle: radius = " + std::to_string(radius) +
                                " m must be in (0, inf)");
  }
  if (material >= impl_->materials.size()) {
    throw std::invalid_argument("add_particle: material = " + std::to_string(material) + " must be in [0, " +
                                std::to_string(impl_->materials.size() - 1) + "]");
  }
  if (impl_->p.size() >= std::numeric_limits<std::uint32_t>::max() / 2) {
    throw std::invalid_argument("add_particle: too many particles");
  }
  const double m = sphere_mass(impl_->materials[material].density, radius);
  const std::size_t i = impl_->p.push_back(position, radius, m, sphere_inertia(m, radius), material);
  impl_->p.flags[i] = flags;
  impl_->need_rebuild = true;
  return i;
}

void World::set_radius(std::size_t i, double radius) {
  if (i >= impl_->p.size()) throw std::invalid_argument("set_radius: index out of range");
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument("set_radius: radius = " + std::to_string(radius) + " m must be in (0, inf)");
  }
  auto& p = impl_->p;
  p.radius[i] = radius;
  p.mass[i] = sphere_mass(impl_->materials[p.material[i]].density, radius);
  p.inertia[i] = sphere_inertia(p.mass[i], radius);
  impl_->need_rebuild = true;
}

ParticleState& World::particles() { return impl_->p; }
const ParticleState& World::particles() const { return impl_->p; }
void World::invalidate_neighbours() { impl_->need_rebuild = true; }

std::size_t World::remove_particles(const std::function<bool(std::size_t)>& remove) {
  auto& im = *impl_;
  auto& p = im.p;
  const std::size_t n = p.size();
  std::vector<std::int64_t> map(n, -1);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!remove(i)) map[i] = static_cast<std::int64_t>(kept++);
  }
  if (kept == n) return 0;
  const auto compact = [&](auto& v) {
    std::size_t o = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (map[i] >= 0) v[o++] = v[i];
    }
    v.resize(kept);
  };
  for_each_column(p, compact);
  // Bonds: drop those touching removed particles; failures keep their original indices.
  BondArrays nb;
  auto& b = im.bonds;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (map[b.a[k]] < 0 || map[b.b[k]] < 0) continue;
    nb.a.push_back(static_cast<std::uint32_t>(map[b.a[k]]));
    nb.b.push_back(static_cast<std::uint32_t>(map[b.b[k]]));
    nb.state.push_back(b.state[k]);
    nb.fn.push_back(b.fn[k]);
    nb.fsx.push_back(b.fsx[k]);
    nb.fsy.push_back(b.fsy[k]);
    nb.fsz.push_back(b.fsz[k]);
    nb.twist.push_back(b.twist[k]);
    nb.bendx.push_back(b.bendx[k]);
    nb.bendy.push_back(b.bendy[k]);
    nb.bendz.push_back(b.bendz[k]);
    nb.params.push_back(b.params[k]);
  }
  b = std::move(nb);
  // Pair and wall histories: remap (monotone, so the sorted order is preserved).
  std::vector<PairSlot> np;
  for (const auto& s : im.pairs) {
    if (map[s.i] < 0 || map[s.j] < 0) continue;
    PairSlot t = s;
    t.i = static_cast<std::uint32_t>(map[s.i]);
    t.j = static_cast<std::uint32_t>(map[s.j]);
    np.push_back(t);
  }
  im.pairs.swap(np);
  std::vector<WallSlot> nw;
  for (const auto& s : im.wall_slots) {
    if (map[s.particle] < 0) continue;
    WallSlot t = s;
    t.particle = static_cast<std::uint32_t>(map[s.particle]);
    nw.push_back(t);
  }
  im.wall_slots.swap(nw);
  im.need_rebuild = true;
  return n - kept;
}

std::vector<std::size_t> World::sort_particles_spatially() {
  auto& im = *impl_;
  auto& p = im.p;
  const std::size_t n = p.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (n < 2) return order;
  double rmax = 0.0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  const double cs = 2.0 * rmax;
  const auto [xmn, xmx] = std::minmax_element(p.x.begin(), p.x.end());
  const auto [ymn, ymx] = std::minmax_element(p.y.begin(), p.y.end());
  const auto [zmn, zmx] = std::minmax_element(p.z.begin(), p.z.end());
  const auto cells = [cs](double lo, double hi) { return static_cast<std::uint64_t>((hi - lo) / cs) + 1; };
  const std::uint64_t nx = cells(*xmn, *xmx), ny = cells(*ymn, *ymx);
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto cx = static_cast<std::uint64_t>((p.x[i] - *xmn) / cs);
    const auto cy = static_cast<std::uint64_t>((p.y[i] - *ymn) / cs);
    const auto cz = static_cast<std::uint64_t>((p.z[i] - *zmn) / cs);
    key[i] = (cz * ny + cy) * nx + cx;
  }
  (void)zmx;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  std::vector<std::uint32_t> inv(n);
  for (std::size_t k = 0; k < n; ++k) inv[order[k]] = static_cast<std::uint32_t>(k);
  const auto permute = [&](auto& v) {
    auto old = v;
    for (std::size_t k = 0; k < n; ++k) v[k] = old[order[k]];
  };
  for_each_column(p, permute);
  // Bonds keep a < b; a swapped pair flips the sign of the vectors stored as "acting on b".
  auto& b = im.bonds;
  for (std::size_t k = 0; k < b.size(); ++k) {
    std::uint32_t a = inv[b.a[k]], c = inv[b.b[k]];
    if (a > c) {
      std::swap(a, c);
      b.fsx[k] = -b.fsx[k];
      b.fsy[k] = -b.fsy[k];
      b.fsz[k] = -b.fsz[k];
      b.bendx[k] = -b.bendx[k];
      b.bendy[k] = -b.bendy[k];
      b.bendz[k] = -b.bendz[k];
    }
    b.a[k] = a;
    b.b[k] = c;
  }
  for (auto& s : im.pairs) {
    std::uint32_t a = inv[s.i], c = inv[s.j];
    if (a > c) {
      std::swap(a, c);
      s.h = -s.h;
    }
    s.i = a;
    s.j = c;
  }
  std::sort(im.pairs.begin(), im.pairs.end(),
            [](const PairSlot& u, const PairSlot& v) { return u.i < v.i || (u.i == v.i && u.j < v.j); });
  for (auto& s : im.wall_slots) s.particle = inv[s.particle];
  std::sort(im.wall_slots.begin(), im.wall_slots.end(), [](const WallSlot& u, const WallSlot& v) {
    return u.wall < v.wall || (u.wall == v.wall && u.particle < v.particle);
  });
  im.need_rebuild = true;
  return order;
}

void World::reset_displacement_reference() {
  auto& p = impl_->p;
  const Box& b = impl_->settings.box;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x0[i] = p.x[i] + p.image_x[i] * (b.hi.x - b.lo.x);
    p.y0[i] = p.y[i] + p.image_y[i] * (b.hi.y - b.lo.y);
    p.z0[i] = p.z[i] + p.image_z[i] * (b.hi.z - b.lo.z);
  }
}

Vec3 World::displacement(std::size_t i) const {
  const auto& p = impl_->p;
  const Box& b = impl_->settings.box;
  return {p.x[i] + p.image_x[i] * (b.hi.x - b.lo.x) - p.x0[i],
          p.y[i] + p.image_y[i] * (b.hi.y - b.lo.y) - p.y0[i],
          p.z[i] + p.image_z[i] * (b.hi.z - b.lo.z) - p.z0[i]};
}

std::size_t World::add_bond(std::size_t a, std::size_t b) {
  auto& im = *impl_;
  const std::size_t n = im.p.size();
  if (a >= n || b >= n || a == b) {
    throw std::invalid_argument("add_bond: particles (" + std::to_string(a) + ", " + std::to_string(b) +
                                ") must be two different indices in [0, " + std::to_string(n) + ")");
  }
  if (a > b) std::swap(a, b);
  auto& bd = im.bonds;
  bd.a.push_back(static_cast<std::uint32_t>(a));
  bd.b.push_back(static_cast<std::uint32_t>(b));
  bd.state.push_back(BondFailureMode::kIntact);
  for (auto* v : {&bd.fn, &bd.fsx, &bd.fsy, &bd.fsz, &bd.twist, &bd.bendx, &bd.bendy, &bd.bendz})
    v->push_back(0.0);
  const auto& p = im.p;
  bd.params.push_back(
      make_bond_params(im.materials[p.material[a]], p.radius[a], im.materials[p.material[b]], p.radius[b]));
  im.need_rebuild = true;
  return bd.size() - 1;
}

std::size_t World::bond_neighbours(double gap_tolerance,
                                   const std::function<bool(std::size_t, std::size_t)>& accept) {
  if (!(gap_tolerance >= 0.0)) {
    throw std::invalid_argument("bond_neighbours: gap_tolerance = " + std::to_string(gap_tolerance) +
                                " m must be in [0, inf)");
  }
  auto& im = *impl_;
  im.update_shifts();
  im.wrap_positions();
  std::vector<PairSlot> cand;
  im.find_pairs(gap_tolerance, cand);
  // Existing bonds are not duplicated.
  std::vector<std::uint64_t> have;
  have.reserve(im.bonds.size());
  for (std::size_t k = 0; k < im.bonds.size(); ++k) {
    have.push_back((static_cast<std::uint64_t>(im.bonds.a[k]) << 32U) | im.bonds.b[k]);
  }
  std::sort(have.begin(), have.end());
  std::size_t added = 0;
  for (const auto& s : cand) {
    const bool ok = accept ? accept(s.i, s.j) : im.p.material[s.i] == im.p.material[s.j];
    if (!ok) continue;
    const std::uint64_t key = (static_cast<std::uint64_t>(s.i) << 32U) | s.j;
    if (std::binary_search(have.begin(), have.end(), key)) continue;
    add_bond(s.i, s.j);
    ++added;
  }
  return added;
}

const BondArrays& World::bonds() const { return impl_->bonds; }
const std::vector<BondFailure>& World::bond_failures() const { return impl_->failures; }
std::size_t World::intact_bond_count() const {
  return static_cast<std::size_t>(
      std::count(impl_->bonds.state.begin(), impl_->bonds.state.end(), BondFailureMode::kIntact));
}
std::size_t World::tensile_failure_count() const { return impl_->tensile_failures; }
std::size_t World::shear_failure_count() const { return impl_->shear_failures; }

std::size_t World::add_wall(const Wall& wall) {
  const double nn = norm(wall.normal);
  if (!(nn > 0.0) || !std::isfinite(nn))
    throw std::invalid_argument("add_wall: normal must be a non-zero vector");
  if (!(wall.kn > 0.0) || !(wall.ks >= 0.0)) {
    throw std::invalid_argument("add_wall: kn = " + std::to_string(wall.kn) +
                                " N/m must be in (0, inf], ks = " + std::to_string(wall.ks) +
                                " N/m in [0, inf]");
  }
  if (wall.servo.enabled &&
      (!(wall.servo.area > 0.0) || !(wall.servo.relaxation > 0.0 && wall.servo.relaxation <= 1.0) ||
       !(wall.servo.max_speed > 0.0))) {
    throw std::invalid_argument(
        "add_wall: servo needs area > 0 m^2, relaxation in (0, 1] and max_speed > 0 m/s");
  }
  Wall w = wall;
  w.normal = wall.normal * (1.0 / nn);
  impl_->walls.push_back(w);
  impl_->wall_states.emplace_back();
  impl_->need_rebuild = true;
  return impl_->walls.size() - 1;
}
std::size_t World::wall_count() const { return impl_->walls.size(); }
Wall& World::wall(std::size_t w) { return impl_->walls.at(w); }
const Wall& World::wall(std::size_t w) const { return impl_->walls.at(w); }
const WallState& World::wall_state(std::size_t w) const { return impl_->wall_states.at(w); }

void World::step() { impl_->step_once(); }
void World::step(std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) impl_->step_once();
}

std::size_t World::run(std::size_t steps, const ProgressCallback& progress, std::size_t report_every) {
  const std::size_t every = std::max<std::size_t>(1, report_every);
  for (std::size_t k = 0; k < steps; ++k) {
    impl_->step_once();
    const std::size_t done = k + 1;
    if (progress && (done % every == 0 || done == steps)) {
      if (!progress(Progress{impl_->steps, impl_->time, done, steps})) return done;
    }
  }
  return steps;
}

double World::time() const { return impl_->time; }
std::uint64_t World::step_count() const { return impl_->steps; }
std::size_t World::neighbour_rebuilds() const { return impl_->rebuilds; }
double World::drift_bound() const {
  return impl_->need_rebuild ? std::numeric_limits<double>::infinity() : std::sqrt(impl_->drift2);
}
double World::reference_z(std::size_t i) const { return impl_->rz.at(i); }

}  // namespace chanfrac::dem
