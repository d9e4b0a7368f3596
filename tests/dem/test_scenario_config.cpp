// The triaxial and pillar key tables (dem_engine/scenario_config.hpp) on the shared core
// (config_keys.hpp): each key sets its spec field in SI, and a bad value gets the message that names the
// key, the value and the allowed range.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "dem_engine/scenario_config.hpp"

using namespace chanfrac::dem;

namespace {

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("triaxial keys set the spec in SI") {
  TriaxialConfig c;
  apply_triaxial_key(c, "sample.radius_mm", 0.5);
  apply_triaxial_key(c, "rock.contact_modulus_GPa", 20.0);
  apply_triaxial_key(c, "loading.confining_MPa", 3.0);
  apply_triaxial_key(c, "loading.lateral_walls", 12.0);
  apply_triaxial_key(c, "seed", 7.0);
  apply_triaxial_key(c, "rock_material", std::string("granite"));
  CHECK(c.spec.particle_radius == 0.5e-3);
  CHECK(c.spec.contact_modulus == 20e9);
  CHECK(c.spec.confining_stress == 3e6);
  CHECK(c.spec.lateral_walls == 12);
  CHECK(c.spec.seed == 7);
  CHECK(c.rock_material == "granite");
}

TEST_CASE("triaxial keys refuse out-of-range, fractional, wrongly typed and unknown values by name") {
  TriaxialConfig c;
  CHECK(message_of([&] { apply_triaxial_key(c, "sample.radius_mm", 500.0); }) ==
        "sample.radius_mm = 500 is outside the allowed range [0.001, 100] mm");
  CHECK(message_of([&] { apply_triaxial_key(c, "seed", 1.5); }) == "seed = 1.5 must be a whole number");
  CHECK(message_of([&] { apply_triaxial_key(c, "loading.damping", std::string("x")); }) ==
        "loading.damping = \"x\" must be a number");
  const std::string unknown = message_of([&] { apply_triaxial_key(c, "sample.radius", 1.0); });
  CHECK(unknown.rfind("sample.radius is not a known key (known: seed, threads, ", 0) == 0);
  CHECK(unknown.find("sample.radius_mm") != std::string::npos);
  CHECK(c.spec.particle_radius == TriaxialSpec{}.particle_radius);  // nothing set by a refused value
}

TEST_CASE("pillar keys: radii kept apart from the mesh, milestones every porosity_every_MPa") {
  PillarConfig c;
  apply_pillar_key(c, "proppant.mesh", std::string("20/40"));
  apply_pillar_key(c, "proppant.radius_min_mm", 0.3);
  apply_pillar_key(c, "pillar.height_mm", 4.0);
  apply_pillar_key(c, "loading.max_stress_MPa", 20.0);
  apply_pillar_key(c, "loading.porosity_every_MPa", 7.5);
  CHECK(c.mesh == "20/40");
  REQUIRE(c.r_min.has_value());
  CHECK(*c.r_min == 0.3e-3);
  CHECK_FALSE(c.r_max.has_value());
  CHECK(c.spec.pillar_height == 4e-3);
  CHECK(c.spec.max_stress == 20e6);
  CHECK(porosity_milestones(c.porosity_every_MPa, c.spec.max_stress) == std::vector<double>{7.5e6, 15e6});
  CHECK(porosity_milestones(5.0, 20e6) == std::vector<double>{5e6, 10e6, 15e6, 20e6});  // the end kept
  CHECK(message_of([&] { apply_pillar_key(c, "loading.max_strain", 0.95); }) ==
        "loading.max_strain = 0.95 is outside the allowed range [1e-04, 0.94]");
  CHECK(message_of([&] { apply_pillar_key(c, "pack.growth_stages", 0.0); }) ==
        "pack.growth_stages = 0 is outside the allowed range [1, 10000]");
}
