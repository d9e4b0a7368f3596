// Fracture faces on a half-space (dem_engine/rock_face.hpp): heights and their interpolation, one grain
// pressed on a face (approach = F/k_grain + u under it; face force = load), friction, face apertures.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem_engine/half_space.hpp"
#include "dem_engine/material.hpp"
#include "dem_engine/rock_face.hpp"
#include "dem_engine/vtk.hpp"
#include "dem_engine/world.hpp"

using namespace chanfrac::dem;

namespace {

constexpr double kSide = 8e-3;
constexpr std::size_t kGrid = 32;

Material grain_material() {
  Material m;
  m.name = "grain";
  m.contact_modulus = 85e6;
  m.friction = 0.9;
  return m;
}

Material rock_material() {
  Material m;
  m.name = "rock";
  m.contact_modulus = 1e9;
  m.friction = 0.5;
  return m;
}

RockFaceSpec face_spec(bool up, double mean) {
  RockFaceSpec s;
  s.side = kSide;
  s.origin_x = s.origin_y = -0.5 * kSide;
  s.mean_height = mean;
  s.facing_up = up;
  s.rock = {.modulus = 1e9, .poisson = 0.25, .grid = kGrid, .update_interval = 10, .relaxation = 0.5};
  s.material = rock_material();
  return s;
}

struct Pressed {
  double load = 0.0, face_force = 0.0, approach = 0.0, kn = 0.0, u_under = 0.0, u_expected = 0.0;
};

/// One grain of radius R at (x, y), pushed onto the bottom (up = true) or top face by a body force
/// F = m g, run to rest.
Pressed press(bool up, double x, double y) {
  const double R = 0.5e-3, h0 = 4e-3;
  WorldSettings ws;
  ws.box.lo = {-0.5 * kSide, -0.5 * kSide, -kSide};
  ws.box.hi = {0.5 * kSide, 0.5 * kSide, h0 + kSide};
  ws.box.periodic = {true, true, false};
  ws.threads = 1;
  ws.local_damping = 0.7;
  World world(ws, {grain_material()});
  const std::size_t i = world.add_particle({x, y, up ? R : h0 - R}, R, 0);
  const double m = world.particles().mass[i];
  const double load = 10.0;  // N
  world.set_gravity({0.0, 0.0, (up ? -1.0 : 1.0) * load / m});
  FractureFaces faces(face_spec(true, 0.0), face_spec(false, h0), {i});
  const double kn = particle_normal_stiffness(grain_material(), R);
  world.set_timestep(0.2 * std::sqrt(m / kn));
  for (int s = 0; s < 6000; ++s) {
    faces.apply(world);
    world.step();
  }
  const RockFace& f = up ? faces.bottom() : faces.top();
  const ParticleState& p = world.particles();
  Pressed r;
  r.load = load;
  r.kn = kn;
  r.face_force = f.totals().force;
  // Approach of the grain to the mean plane: R − distance of its centre from z̄.
  r.approach = R - f.normal_sign() * (p.z[i] - f.mean_height());
  r.u_under = f.normal_sign() * (f.mean_height() - f.height(p.x[i], p.y[i]));
  // Independent: the half-space's answer to the grain's force spread on the grid as the face spreads it.
  const HalfSpace hs({.side = kSide, .grid = kGrid, .modulus = 1e9, .poisson = 0.25});
  std::vector<double> pr(kGrid * kGrid, 0.0), u(kGrid * kGrid);
  const double hh = kSide / kGrid;
  pr[(kGrid / 2) * kGrid + kGrid / 2] = load / (hh * hh);  // (0, 0) is node (n/2, n/2)
  hs.displacement(pr, u);
  r.u_expected = u[(kGrid / 2) * kGrid + kGrid / 2];
  return r;
}

}  // namespace

TEST_CASE("half-space rock settings are checked") {
  CHECK_NOTHROW(validate(HalfSpaceRock{}));
  CHECK_THROWS_AS(validate(HalfSpaceRock{.grid = 30 + 1}), std::invalid_argument);
  CHECK_THROWS_AS(validate(HalfSpaceRock{.update_interval = 0}), std::invalid_argument);
  CHECK_THROWS_AS(validate(HalfSpaceRock{.relaxation = 0.0}), std::invalid_argument);
  CHECK_THROWS_AS(validate(HalfSpaceRock{.poisson = 0.5}), std::invalid_argument);
}

TEST_CASE("a flat face: heights equal the mean plane, periodic in x and y") {
  const RockFace f(face_spec(true, 1e-3));
  CHECK(f.height(0.1e-3, -2.3e-3) == 1e-3);
  CHECK(f.height(0.1e-3 + kSide, -2.3e-3 - 3 * kSide) == 1e-3);
  CHECK(f.node_position(kGrid / 2, kGrid / 2).x == doctest::Approx(0.0));
}

TEST_CASE("one grain pressed on each face: face force = load, approach = F/k_grain + u under it") {
  for (bool up : {true, false}) {
    // On a node (all force on one element) and between nodes (bilinear spreading and interpolation).
    const Pressed on = press(up, 0.0, 0.0);
    CAPTURE(up);
    CHECK(on.face_force == doctest::Approx(on.load).epsilon(1e-6));
    CHECK(on.u_under > 0.0);  // pushed into the rock
    CHECK(on.u_under == doctest::Approx(on.u_expected).epsilon(1e-4));
    CHECK(on.approach == doctest::Approx(on.load / on.kn + on.u_under).epsilon(1e-6));
    CHECK(on.u_under > 0.1 * on.load / on.kn);  // the rock's compliance is visible in this test
    const Pressed off = press(up, 0.3 * kSide / kGrid, 0.6 * kSide / kGrid);
    CHECK(off.face_force == doctest::Approx(off.load).epsilon(1e-6));
    CHECK(off.approach == doctest::Approx(off.load / off.kn + off.u_under).epsilon(1e-6));
    CHECK(off.u_under < on.u_under);  // spread over four elements: less indentation
  }
}

TEST_CASE("face friction: a grain dragged along the face slides at mu = min(grain, rock) F_n") {
  const double R = 0.5e-3;
  WorldSettings ws;
  ws.box.lo = {-0.5 * kSide, -0.5 * kSide, -kSide};
  ws.box.hi = {0.5 * kSide, 0.5 * kSide, kSide};
  ws.box.periodic = {true, true, false};
  ws.threads = 1;
  ws.local_damping = 0.0;
  World world(ws, {grain_material()});
  const std::size_t i = world.add_particle({0.0, 0.0, R - 1e-5}, R, 0);
  world.particles().flags[i] = kFlagFixed;  // held at a fixed overlap, moved by hand
  world.particles().set_velocity(i, {0.1, 0.0, 0.0});
  FractureFaces faces(face_spec(true, 0.0), face_spec(false, 5e-3), {i});
  world.set_timestep(1e-7);
  for (int s = 0; s < 2000; ++s) {
    faces.apply(world);
    world.step();
  }
  const ParticleState& p = world.particles();
  const double fn = p.ext_fz[i];
  CHECK(fn > 0.0);
  CHECK(-p.ext_fx[i] == doctest::Approx(0.5 * fn).epsilon(1e-9));  // rock friction 0.5 < grain 0.9
}

TEST_CASE("VTK: the faces as two closed quad meshes with u, pressure and face id") {
  FractureFaces faces(face_spec(true, 0.0), face_spec(false, 4e-3), {});
  const std::string path = std::string(CHANFRAC_BINARY_DIR) + "/test_faces.vtk";
  write_vtk_faces(faces, path);
  std::ifstream in(path);
  std::string text, line;
  while (std::getline(in, line)) text += line + '\n';
  const std::size_t m = kGrid + 1;
  CHECK(text.find("POINTS " + std::to_string(2 * m * m) + " double") != std::string::npos);
  CHECK(text.find("POLYGONS " + std::to_string(2 * kGrid * kGrid)) != std::string::npos);
  for (const char* f : {"displacement", "pressure", "face"})
    CHECK(text.find(std::string("SCALARS ") + f) != std::string::npos);
  // The last point of the bottom face closes the cell at (+l/2, +l/2, 0).
  CHECK(text.find("\n0.004 0.004 0\n") != std::string::npos);
}
