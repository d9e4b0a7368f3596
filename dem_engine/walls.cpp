// Wall contacts (the same contact laws as the pairs, contact_law.hpp) and the walls' stress servo
// (servo.hpp), serial and in a fixed order, once per step between the pair forces and the update.
#include <algorithm>
#include <cmath>

#include "dem_engine/contact_law.hpp"
#include "dem_engine/servo.hpp"
#include "dem_engine/world_impl.hpp"

namespace chanfrac::dem {

double World::Impl::pair_overlap(std::size_t k) const {
  const PairSlot& s = pairs[k];
  const Vec3 d = p.position(s.j) + shift[s.code] - p.position(s.i);
  return p.radius[s.i] + p.radius[s.j] - norm(d);
}

void World::Impl::wall_forces() {
  for (auto& st : wall_states) {
    st.force = {};
    st.stiffness_sum = 0.0;
    st.contacts = 0;
  }
  if (walls.empty()) return;
  const double dt = settings.timestep;
  for (auto& s : wall_slots) {
    const Wall& w = walls[s.wall];
    WallState& st = wall_states[s.wall];
    const std::size_t i = s.particle;
    const double dist = dot(p.position(i) - w.point, w.normal);
    const double overlap = p.radius[i] - dist;
    s.overlap = overlap;
    if (overlap <= 0.0) {
      s.h = {};
      s.fx = s.fy = s.fz = 0.0;
      continue;
    }
    const double m = p.has(i, kFlagFixed) ? 0.0 : p.mass[i] * p.density_scale[i];
    const ContactSetup c =
        make_wall_contact(materials[p.material[i]], p.radius[i], w.kn, w.ks, w.friction, m, settings.damping);
    const PairGeom g = wall_pair_geom(w.normal, dist, p.radius[i], p.velocity(i), p.spin(i), w.velocity);
    PairForce out;
    contact_force(c.model, g, c.c, s.h, out, dt);
    s.fx = out.f.x;
    s.fy = out.f.y;
    s.fz = out.f.z;
    acc[i].add(out.f, out.tj);
    st.force -= out.f;
    st.stiffness_sum += contact_normal_stiffness(c.model, c.c, overlap);
    ++st.contacts;
  }
}

void World::Impl::update_walls() {
  const double dt = settings.timestep;
  const Vec3 g = settings.gravity;
  // Driven particles: what the rest of the assembly does to them loads their wall. Forces between
  // particles of the same platen cancel in the sum; the applied load and gravity are taken out.
  for (std::uint32_t i : driven) {
    const auto w = static_cast<std::size_t>(p.driver[i]);
    const Acc& a = acc[i];
    wall_states[w].force +=
        Vec3{a.f[0] - p.ext_fx[i] - p.mass[i] * g.x, a.f[1] - p.ext_fy[i] - p.mass[i] * g.y,
             a.f[2] - p.ext_fz[i] - p.mass[i] * g.z};
    for (std::uint32_t q = pair_start[i]; q < pair_start[i + 1]; ++q) {
      const std::uint32_t k = pair_inc[q] >> 1U;
      const PairSlot& s = pairs[k];
      const std::uint32_t other = (pair_inc[q] & 1U) ? s.i : s.j;
      if (p.has(other, kFlagDriven) && p.driver[other] == p.driver[i]) continue;
      if (touch[k] & kTouchContact) wall_states[w].stiffness_sum += slot_normal_stiffness(k);
    }
    for (std::uint32_t q = bond_start[i]; q < bond_start[i + 1]; ++q) {
      const std::size_t m = bond_inc[q] >> 1U;
      const std::uint32_t other = (bond_inc[q] & 1U) ? bonds.a[m] : bonds.b[m];
      if (p.has(other, kFlagDriven) && p.driver[other] == p.driver[i]) continue;
      if (bonds.state[m] == BondFailureMode::kIntact) {
        wall_states[w].stiffness_sum += bonds.params[m].kn * bonds.params[m].area;
      }
    }
  }
  for (std::size_t w = 0; w < walls.size(); ++w) {
    Wall& wl = walls[w];
    WallState& st = wall_states[w];
    st.stress = wl.servo.area > 0.0 ? -dot(st.force, wl.normal) / wl.servo.area : 0.0;
    if (!wl.servo.enabled) continue;
    const double vn = wall_servo_velocity(wl.servo, st.stress, st.stiffness_sum, dt);
    wl.velocity = wl.velocity - dot(wl.velocity, wl.normal) * wl.normal + vn * wl.normal;
  }
}

}  // namespace chanfrac::dem
