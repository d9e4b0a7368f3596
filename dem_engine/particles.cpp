#include "dem_engine/particles.hpp"

namespace chanfrac::dem {

std::size_t ParticleState::push_back(const Vec3& pos, double radius_m, double mass_kg, double inertia_kgm2,
                                     std::uint16_t material_id) {
  const std::size_t i = x.size();
  x.push_back(pos.x);
  y.push_back(pos.y);
  z.push_back(pos.z);
  for (auto* v : {&vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &ext_fx, &ext_fy, &ext_fz,
                  &ext_tx, &ext_ty, &ext_tz}) {
    v->push_back(0.0);
  }
  radius.push_back(radius_m);
  mass.push_back(mass_kg);
  inertia.push_back(inertia_kgm2);
  density_scale.push_back(1.0);
  material.push_back(material_id);
  flags.push_back(kFlagNone);
  driver.push_back(-1);
  x0.push_back(pos.x);
  y0.push_back(pos.y);
  z0.push_back(pos.z);
  image_x.push_back(0);
  image_y.push_back(0);
  image_z.push_back(0);
  return i;
}

void ParticleState::clear() { *this = ParticleState{}; }

}  // namespace chanfrac::dem
