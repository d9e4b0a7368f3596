// World: estimates (critical time step, density scaling) and measurements after a step (unbalanced
// force, contacts, momenta, energy).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dem_engine/contact_law.hpp"
#include "dem_engine/world.hpp"
#include "dem_engine/world_impl.hpp"

namespace chanfrac::dem {

World::Impl::StiffSums World::Impl::stiffness_sums() {
  Impl& im = *this;
  if (im.need_rebuild) im.rebuild();
  StiffSums s{std::vector<double>(p.size(), 0.0), std::vector<double>(p.size(), 0.0)};
  for (std::size_t k = 0; k < im.pairs.size(); ++k) {
    const PairSlot& q = im.pairs[k];
    const double ra = p.radius[q.i], rb = p.radius[q.j];
    double kn = q.c.kn, ks = q.c.ks;
    if (q.model != ContactModel::kLinear) {  // tangent stiffnesses at the current overlap
      const double overlap = im.pair_overlap(k);
      kn = contact_normal_stiffness(q.model, q.c, overlap);
      ks = contact_shear_stiffness(q.model, q.c, overlap);
    }
    s.k[q.i] += kn;
    s.k[q.j] += kn;
    s.krot[q.i] += ks * ra * ra;
    s.krot[q.j] += ks * rb * rb;
  }
  for (std::size_t m = 0; m < im.bonds.size(); ++m) {
    if (im.bonds.state[m] != BondFailureMode::kIntact) continue;
    const BondParams& b = im.bonds.params[m];
    const std::uint32_t a = im.bonds.a[m], c = im.bonds.b[m];
    const double ra = p.radius[a], rc = p.radius[c];
    s.k[a] += b.kn * b.area;
    s.k[c] += b.kn * b.area;
    s.krot[a] += b.ks * b.area * ra * ra + b.kn * b.inertia + b.ks * b.polar;
    s.krot[c] += b.ks * b.area * rc * rc + b.kn * b.inertia + b.ks * b.polar;
  }
  for (const auto& w : im.wall_slots) {
    const Wall& wl = im.walls[w.wall];
    const double r = p.radius[w.particle];
    const ContactSetup c =
        make_wall_contact(im.materials[p.material[w.particle]], r, wl.kn, wl.ks, wl.friction, 0.0, {});
    const double overlap = r - dot(p.position(w.particle) - wl.point, wl.normal);
    s.k[w.particle] += contact_normal_stiffness(c.model, c.c, overlap);
    s.krot[w.particle] += contact_shear_stiffness(c.model, c.c, overlap) * r * r;
  }
  return s;
}

double World::critical_timestep() {
  auto& im = *impl_;
  const Impl::StiffSums s = im.stiffness_sums();
  const auto& p = im.p;
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.has(i, kFlagFixed) || p.has(i, kFlagDriven)) continue;
    if (s.k[i] > 0.0) dt = std::min(dt, std::sqrt(p.mass[i] * p.density_scale[i] / s.k[i]));
    if (s.krot[i] > 0.0) dt = std::min(dt, std::sqrt(p.inertia[i] * p.density_scale[i] / s.krot[i]));
  }
  return dt;
}

double World::apply_density_scaling(double target_dt, bool keep_larger) {
  if (!(target_dt > 0.0)) {
    throw std::invalid_argument("apply_density_scaling: target_dt = " + std::to_string(target_dt) +
                                " s must be in (0, inf)");
  }
  auto& im = *impl_;
  const Impl::StiffSums s = im.stiffness_sums();
  auto& p = im.p;
  double fmax = 1.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    double f = 1.0;
    if (s.k[i] > 0.0) f = std::max(f, target_dt * target_dt * s.k[i] / p.mass[i]);
    if (s.krot[i] > 0.0) f = std::max(f, target_dt * target_dt * s.krot[i] / p.inertia[i]);
    if (keep_larger) f = std::max(f, p.density_scale[i]);
    p.density_scale[i] = f;
    fmax = std::max(fmax, f);
  }
  im.need_rebuild = true;
  return fmax;
}

double World::unbalanced_force_ratio() const {
  const auto& im = *impl_;
  const auto& p = im.p;
  double fsum = 0.0;
  std::size_t nfree = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.has(i, kFlagFixed) || p.has(i, kFlagDriven)) continue;
    fsum += std::sqrt(p.fx[i] * p.fx[i] + p.fy[i] * p.fy[i] + p.fz[i] * p.fz[i]);
    ++nfree;
  }
  double csum = 0.0;
  std::size_t nc = 0;
  const auto add = [&](const double* f) {
    const double m = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    if (m > 0.0) {
      csum += m;
      ++nc;
    }
  };
  for (std::size_t k = 0; k < im.pairs.size(); ++k) {
    const Vec3 f = im.pair_force(k);
    const double a[3] = {f.x, f.y, f.z};
    add(a);
  }
  for (std::size_t m = 0; m < im.bonds.size(); ++m) {
    const Vec3 f = im.bond_force(m);
    const double a[3] = {f.x, f.y, f.z};
    add(a);
  }
  for (const auto& w : im.wall_slots) {
    const double f[3] = {w.fx, w.fy, w.fz};
    add(f);
  }
  if (nc == 0 || nfree == 0 || csum == 0.0) return 0.0;
  return (fsum / static_cast<double>(nfree)) / (csum / static_cast<double>(nc));
}

Vec3 World::separation(std::size_t a, std::size_t b) const {
  const auto& im = *impl_;
  const Box& box = im.settings.box;
  Vec3 d = im.p.position(b) - im.p.position(a);
  double* c[3] = {&d.x, &d.y, &d.z};
  const double len[3] = {box.hi.x - box.lo.x, box.hi.y - box.lo.y, box.hi.z - box.lo.z};
  for (std::size_t k = 0; k < 3; ++k) {
    if (box.periodic[k]) *c[k] -= len[k] * std::round(*c[k] / len[k]);
  }
  return d;
}

std::size_t World::contact_count() const {
  const auto& im = *impl_;
  std::size_t c = 0;
  for (const auto& s : im.pairs) {
    const Vec3 d = im.p.position(s.j) + im.shift[s.code] - im.p.position(s.i);
    const double rs = im.p.radius[s.i] + im.p.radius[s.j];
    if (dot(d, d) < rs * rs) ++c;
  }
  return c;
}

void World::for_each_contact(const std::function<void(const ContactInfo&)>& visit) const {
  const auto& im = *impl_;
  const auto& p = im.p;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> bond_of;
  for (std::size_t k = 0; k < im.bonds.size(); ++k) {
    if (im.bonds.state[k] != BondFailureMode::kIntact) continue;
    bond_of.emplace_back((static_cast<std::uint64_t>(im.bonds.a[k]) << 32U) | im.bonds.b[k],
                         static_cast<std::uint32_t>(k));
  }
  std::sort(bond_of.begin(), bond_of.end());
  std::vector<bool> bond_seen(im.bonds.size(), false);
  const auto info = [&](std::size_t a, std::size_t b) {
    ContactInfo c;
    c.a = a;
    c.b = b;
    c.branch = separation(a, b);
    const double r = norm(c.branch);
    c.normal = r > 0.0 ? c.branch * (1.0 / r) : Vec3{};
    c.overlap = p.radius[a] + p.radius[b] - r;
    c.touching = c.overlap > 0.0;
    return c;
  };
  for (std::size_t k = 0; k < im.pairs.size(); ++k) {
    const auto& s = im.pairs[k];
    ContactInfo c = info(s.i, s.j);
    c.force = im.pair_force(k);
    if (c.touching) c.normal_stiffness = im.slot_normal_stiffness(k);
    const std::uint64_t key = (static_cast<std::uint64_t>(s.i) << 32U) | s.j;
    const auto it = std::lower_bound(bond_of.begin(), bond_of.end(), std::make_pair(key, std::uint32_t{0}));
    if (it != bond_of.end() && it->first == key) {
      c.bonded = true;
      bond_seen[it->second] = true;
      c.force += im.bond_force(it->second);
    }
    visit(c);
  }
  for (const auto& [key, k] : bond_of) {
    if (bond_seen[k]) continue;
    ContactInfo c = info(im.bonds.a[k], im.bonds.b[k]);
    c.bonded = true;
    c.force = im.bond_force(k);
    visit(c);
  }
}

void World::for_each_wall_contact(const std::function<void(const WallContactInfo&)>& visit) const {
  const auto& im = *impl_;
  for (const auto& s : im.wall_slots) {
    if (s.overlap <= 0.0) continue;
    const Wall& w = im.walls[s.wall];
    const Vec3 x = im.p.position(s.particle);
    const Vec3 point = x - dot(x - w.point, w.normal) * w.normal;
    visit({s.wall, s.particle, point, {s.fx, s.fy, s.fz}, s.overlap});
  }
}

Vec3 World::linear_momentum() const {
  const auto& p = impl_->p;
  Vec3 m{};
  for (std::size_t i = 0; i < p.size(); ++i) m += p.mass[i] * p.velocity(i);
  return m;
}

Vec3 World::angular_momentum() const {
  const auto& p = impl_->p;
  Vec3 l{};
  for (std::size_t i = 0; i < p.size(); ++i) {
    l += p.mass[i] * cross(p.position(i), p.velocity(i)) + p.inertia[i] * p.spin(i);
  }
  return l;
}

double World::kinetic_energy() const {
  const auto& p = impl_->p;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e += 0.5 * (p.mass[i] * dot(p.velocity(i), p.velocity(i)) + p.inertia[i] * dot(p.spin(i), p.spin(i)));
  }
  return e;
}

}  // namespace chanfrac::dem
