// Material files: the writer next to the reader, round trip exact for linear and Hertz–Mindlin sets.
#include <doctest/doctest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "dem/dem_fixtures.hpp"
#include "dem_engine/material_file.hpp"

using namespace chanfrac::dem;

namespace {
void check_same(const Material& a, const Material& b) {
  CHECK(a.name == b.name);
  CHECK(a.density == b.density);
  CHECK(a.contact_modulus == b.contact_modulus);
  CHECK(a.kn_factor == b.kn_factor);
  CHECK(a.ks_factor == b.ks_factor);
  CHECK(a.friction == b.friction);
  CHECK(a.bond_modulus == b.bond_modulus);
  CHECK(a.bond_kn_factor == b.bond_kn_factor);
  CHECK(a.bond_ks_factor == b.bond_ks_factor);
  CHECK(a.bond_tensile_strength == b.bond_tensile_strength);
  CHECK(a.bond_shear_strength == b.bond_shear_strength);
  CHECK(a.bond_radius_multiplier == b.bond_radius_multiplier);
  CHECK(a.contact_model == b.contact_model);
  CHECK(a.youngs_modulus == b.youngs_modulus);
  CHECK(a.poisson_ratio == b.poisson_ratio);
}
}  // namespace

TEST_CASE("material file: format_materials reads back exactly (linear and hertz-mindlin), header kept") {
  Material rock = test::simple_material(0.5, 38e6);
  rock.name = "rock";
  rock.contact_modulus = 5.7e9 / 1.69;  // not a short decimal
  rock.kn_factor = 5.2;
  rock.bond_kn_factor = 2.6;
  Material grain = test::simple_material(0.9, 1.0 / 3.0);
  grain.name = "proppant";
  grain.contact_model = ContactModel::kHertzMindlin;
  grain.youngs_modulus = 2.1e11;
  grain.poisson_ratio = 0.23;
  const std::vector<Material> set{rock, grain};
  const std::string text = format_materials(set, "# calibrated\n");
  CHECK(text.rfind("# calibrated\n", 0) == 0);
  CHECK(text.find("youngs_modulus") != std::string::npos);
  const auto back = parse_materials(text, "round-trip");
  REQUIRE(back.size() == 2);
  check_same(back[0], rock);
  check_same(back[1], grain);
  // A linear material is written with the original eleven keys only.
  const std::string lin = format_materials({rock});
  CHECK(lin.find("contact_model") == std::string::npos);
  CHECK(lin.find("poisson_ratio") == std::string::npos);
  // The file variant.
  const std::string path = "test_material_file_roundtrip.mat";
  save_materials(path, set, "# x\n");
  const auto file = load_materials(path);
  REQUIRE(file.size() == 2);
  check_same(file[1], grain);
  std::remove(path.c_str());
}
