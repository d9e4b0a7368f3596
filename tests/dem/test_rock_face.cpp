// Fracture faces on a half-space (dem_engine/rock_face.hpp): heights and their interpolation, one grain
// pressed on a face (approach = F/k_grain + u under it; face force = load), friction, face apertures.
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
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

namespace {

/// The face coupling as FractureFaces::apply ran before the near-face list: every grain tested, in grain
/// order (the oracle the list must reproduce bit for bit).
void apply_full_scan(FractureFaces& faces, World& world, const std::vector<std::size_t>& grains,
                     std::size_t& calls) {
  ParticleState& p = world.particles();
  faces.bottom().begin(grains.size());
  faces.top().begin(grains.size());
  const double bottom_hi = faces.bottom().max_height(), top_lo = faces.top().min_height();
  for (std::size_t k = 0; k < grains.size(); ++k) {
    const std::size_t i = grains[k];
    Vec3 f{}, t{};
    if (p.z[i] - p.radius[i] < bottom_hi) faces.bottom().contact(world, i, k, f, t);
    if (p.z[i] + p.radius[i] > top_lo) faces.top().contact(world, i, k, f, t);
    p.set_applied_force(i, f);
    p.set_applied_torque(i, t);
  }
  if (++calls % faces.bottom().spec().rock.update_interval == 0) {
    faces.bottom().update();
    faces.top().update();
  }
}

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

struct ReachRun {
  std::size_t grains = 0, mismatches = 0, missed = 0, rebuilds = 0, world_rebuilds = 0;
  std::size_t max_reach = 0, bottom_contacts = 0, top_contacts = 0, left_loaded = 0;
};

/// How the grains and faces move in a run_reach.
struct ReachCase {
  const char* name;
  double gravity = 0.0;  ///< [m/s²], downwards
  double damping = 0.7;  ///< local damping α
  double rain = 0.0;     ///< initial speed of the grains [m/s]: down in even columns, up in odd ones
  double bottom_velocity = 0.0, top_velocity = 0.0;  ///< of the mean planes, +z [m/s]
  double margin = 0.0;                               ///< FractureFaces::set_reach_margin
  bool outside_builds = true;  ///< neighbour builds outside a step every 250 steps (as between stages)
};

/// Three layers of 8 × 8 grains between the faces at staggered heights (so that they reach the faces one
/// after another), moving as `c` says; the same World and faces run with apply() and with the full scan.
/// Counts the steps whose states differ in any bit, the grains the full scan would test against a face
/// that the list did not hold, and the grains outside the list that still carry a face load.
ReachRun run_reach(const ReachCase& c, std::size_t steps) {
  const double h0 = 4e-3;
  WorldSettings ws;
  ws.box.lo = {-0.5 * kSide, -0.5 * kSide, -kSide};
  ws.box.hi = {0.5 * kSide, 0.5 * kSide, h0 + kSide};
  ws.box.periodic = {true, true, false};
  ws.threads = 1;
  ws.local_damping = c.damping;
  ws.neighbour.skin = 0.2e-3;  // rebuilds rarely: the list's own drift test has to hold between them
  World a(ws, {grain_material()});
  std::vector<std::size_t> grains;
  for (int iz = 0; iz < 3; ++iz) {
    for (int iy = 0; iy < 8; ++iy) {
      for (int ix = 0; ix < 8; ++ix) {
        const int col = ix + 8 * iy;
        const double stagger = 0.9e-3 * static_cast<double>((col * 37) % 64) / 64.0;
        const double r = 0.2e-3 + 0.02e-3 * static_cast<double>((ix + 2 * iy + iz) % 4);
        const std::size_t i =
            a.add_particle({-0.5 * kSide + (ix + 0.5) * 1e-3, -0.5 * kSide + (iy + 0.5) * 1e-3,
                            0.35e-3 + 1.2e-3 * iz + stagger},
                           r, 0);
        a.particles().set_velocity(i, {0.0, 0.0, (col % 2 == 0 ? -1.0 : 1.0) * c.rain});
        a.particles().set_applied_force(i, {0.0, 0.0, 1e-3});  // cleared by the first apply()
        a.particles().set_applied_torque(i, {1e-9, 0.0, 0.0});
        grains.push_back(i);
      }
    }
  }
  a.set_gravity({0.0, 0.0, -c.gravity});
  const double m = a.particles().mass[0];
  a.set_timestep(0.2 * std::sqrt(m / particle_normal_stiffness(grain_material(), 0.2e-3)));
  World b = a.clone();
  FractureFaces fa(face_spec(true, 0.0), face_spec(false, h0), grains);
  FractureFaces fb(face_spec(true, 0.0), face_spec(false, h0), grains);
  fa.set_reach_margin(c.margin);
  for (FractureFaces* f : {&fa, &fb}) {
    f->bottom().set_velocity(c.bottom_velocity);
    f->top().set_velocity(c.top_velocity);
  }
  ReachRun r;
  r.grains = grains.size();
  std::size_t calls = 0;
  std::vector<char> in(grains.size());
  for (std::size_t s = 0; s < steps; ++s) {
    // Neighbour builds outside a step (as between two stages): a new drift reference.
    if (c.outside_builds && s % 250 == 100) {
      for (World* w : {&a, &b}) {
        w->invalidate_neighbours();
        (void)w->critical_timestep();
      }
    }
    fa.apply(a);
    apply_full_scan(fb, b, grains, calls);
    const ParticleState &p = a.particles(), &q = b.particles();
    const double bottom_hi = fa.bottom().max_height(), top_lo = fa.top().min_height();
    std::fill(in.begin(), in.end(), 0);
    for (std::uint32_t k : fa.reach()) in[k] = 1;
    for (std::size_t k = 0; k < grains.size(); ++k) {
      const std::size_t i = grains[k];
      if (in[k] != 0) continue;
      if (p.z[i] - p.radius[i] < bottom_hi || p.z[i] + p.radius[i] > top_lo) ++r.missed;
      if (p.ext_fz[i] != 0.0 || p.ext_tx[i] != 0.0) ++r.left_loaded;
    }
    r.max_reach = std::max(r.max_reach, fa.reach_size());
    r.bottom_contacts += fa.bottom().totals().contacts;
    r.top_contacts += fa.top().totals().contacts;
    a.step();
    b.step();
    fa.advance(a.settings().timestep);
    fb.advance(b.settings().timestep);
    bool equal = same(fa.top().mean_height(), fb.top().mean_height());
    for (std::size_t i = 0; i < p.size(); ++i) {
      equal = equal && same(p.z[i], q.z[i]) && same(p.x[i], q.x[i]) && same(p.vz[i], q.vz[i]) &&
              same(p.wx[i], q.wx[i]) && same(p.ext_fz[i], q.ext_fz[i]) && same(p.ext_tx[i], q.ext_tx[i]);
    }
    for (std::size_t k = 0; k < fa.bottom().displacement().size(); ++k) {
      equal = equal && same(fa.bottom().displacement()[k], fb.bottom().displacement()[k]) &&
              same(fa.top().displacement()[k], fb.top().displacement()[k]);
    }
    if (!equal) ++r.mismatches;
  }
  r.rebuilds = fa.reach_rebuilds();
  r.world_rebuilds = a.neighbour_rebuilds();
  return r;
}

}  // namespace

TEST_CASE("near-face list: the same grains, forces and faces as the full scan, bit for bit") {
  // Grains settling under gravity onto a face that rises (drift, face motion, face updates moving the
  // extremes); grains flying at both faces and bouncing off (each column at its own time) while the faces
  // close; resting grains reached by one moving face (face motion alone); small margins (many list
  // rebuilds) and the default one; neighbour builds outside a step (not with one moving face, so that
  // nothing but its motion rebuilds the list before the first contact); applied loads set before the
  // first apply() on every grain.
  const std::size_t steps = 3000;
  std::vector<ReachCase> cases;
  cases.push_back({.name = "settling", .gravity = 5000.0, .bottom_velocity = 0.2, .margin = 0.02e-3});
  cases.push_back(
      {.name = "rain", .rain = 1.0, .bottom_velocity = 0.3, .top_velocity = -0.3, .margin = 0.02e-3});
  cases.push_back(
      {.name = "rising bottom face", .bottom_velocity = 1.0, .margin = 0.02e-3, .outside_builds = false});
  cases.push_back(
      {.name = "closing top face", .top_velocity = -1.0, .margin = 0.02e-3, .outside_builds = false});
  cases.push_back({.name = "rain, default margin", .rain = 1.0, .top_velocity = -0.5});
  cases.push_back({.name = "settling, default margin", .gravity = 5000.0, .top_velocity = -0.8});
  for (const ReachCase& c : cases) {
    const ReachRun r = run_reach(c, steps);
    const std::string name = c.name;
    CAPTURE(name);
    CHECK(r.missed == 0);
    CHECK(r.left_loaded == 0);
    CHECK(r.mismatches == 0);
    CHECK(r.bottom_contacts + r.top_contacts > 1000);  // the faces carry grains
    CHECK(r.max_reach < r.grains);                     // the list leaves grains out ...
    CHECK(r.rebuilds > 1);                             // ... and follows them
    CHECK(r.rebuilds < steps / 3);                     // while it is reused for most steps
    MESSAGE(name, ": list rebuilds ", r.rebuilds, ", World rebuilds ", r.world_rebuilds, ", list size up to ",
            r.max_reach, " of ", r.grains, ", face contacts ", r.bottom_contacts, " / ", r.top_contacts);
  }
}
