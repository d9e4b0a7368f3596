// The channel-cell config file (campaign/cell_config.hpp) and the plan's [resolution]: one key table
// for both (dem_engine/channel_cell_config.hpp), old names refused, spec hashes of stored points kept.
#include <doctest/doctest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "campaign/cell_config.hpp"
#include "campaign/channel_point.hpp"
#include "campaign/plan.hpp"
#include "campaign/store.hpp"
#include "dem_engine/material_file.hpp"

using namespace chanfrac;
namespace fs = std::filesystem;

namespace {

const std::string dem_dir = std::string(CHANFRAC_SOURCE_DIR) + "/data/dem/";

std::string error_of(const std::string& text) {
  try {
    (void)campaign::parse_cell_config(text, dem_dir + "t.toml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("every shipped channel-cell config reads and validates") {
  std::size_t n = 0;
  for (const fs::path& dir : {fs::path(dem_dir), fs::path(dem_dir) / "study"}) {
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (e.path().extension() != ".toml" || name.starts_with("triaxial") || name.starts_with("pillar"))
        continue;
      const dem::ChannelCellSpec s = campaign::load_cell_config(e.path());
      CHECK_NOTHROW(dem::validate(s));
      ++n;
    }
  }
  CHECK(n >= 30);
  const dem::ChannelCellSpec ci = campaign::load_cell_config(dem_dir + "cell-ci.toml");
  CHECK(ci.rock_radius == 1e-3);
  CHECK(ci.stages == std::vector<double>{5e6, 10e6});
  CHECK(ci.rock.name == "rock");
}

TEST_CASE("config errors name the file, the line and the key; old names give the new one") {
  const std::string base = "[loading]\nstress_MPa = [5]\n";
  CHECK(error_of(base).empty());
  CHECK(error_of(base + "[rock]\nradius_mm = 500\n") ==
        dem_dir + "t.toml:4: rock.radius_mm = 500 is outside the allowed range (0, 100] mm");
  CHECK(error_of(base + "rock_radius_mm = 0.5\n")
            .find(dem_dir + "t.toml:3: loading.rock_radius_mm is not a known key") == 0);
  CHECK(error_of("rock_radius_mm = 0.5\n" + base) ==
        dem_dir + "t.toml:1: rock_radius_mm was renamed: use rock.radius_mm");
  CHECK(error_of("fit_rock_to_cell = true\n" + base) ==
        dem_dir + "t.toml:1: fit_rock_to_cell was renamed: use rock.fit_to_cell");
  CHECK(error_of("[cell]\ntau = 0.5\n").find("required key loading.stress_MPa is missing") !=
        std::string::npos);
  CHECK(error_of("[loading]\nstress_MPa = {start = 5, step = 5, max = 20}\n").empty());
  CHECK(
      error_of("[loading]\nstress_MPa = {start = 5, step = 5}\n").find("needs numbers start, step and max") !=
      std::string::npos);
  CHECK(error_of(base + "[rock]\nmodulus_GPa = 32\n").find("go together") != std::string::npos);
}

TEST_CASE("the same settings give the same spec from a dem cell config and from a plan") {
  const campaign::Plan plan = campaign::load_plan(std::string(CHANFRAC_SOURCE_DIR) + "/data/plans/ci.toml");
  campaign::PointSpec p = campaign::expand(plan).front();
  const auto set = dem::load_materials(plan.materials.string());
  const dem::ChannelCellSpec from_plan = campaign::channel_cell_spec(
      p, dem::find_material(set, "rock"), dem::find_material(set, "proppant"), "ci");
  // The plan's [resolution] as a config: the same key names (TOML dotted keys), the point's axes added.
  std::string text = "materials = \"" + plan.materials.string() + "\"\n";
  for (const auto& [name, v] : p.resolution) text += name + " = " + dem::config_value_text(v) + "\n";
  text += "seed = " + std::to_string(p.seed) + "\ncell.tau = " + dem::config_value_text(p.tau) +
          "\nproppant.radius_min_mm = " + dem::config_value_text(0.5e3 * p.d_min_m) +
          "\nproppant.radius_max_mm = " + dem::config_value_text(0.5e3 * p.d_max_m) +
          "\nproppant.concentration_kg_m2 = " + dem::config_value_text(p.concentration_kg_m2) +
          "\nrock.modulus_GPa = " + dem::config_value_text(p.modulus_Pa * 1e-9) + "\nloading.stress_MPa = [";
  for (double st : p.stages_Pa) text += dem::config_value_text(st * 1e-6) + ",";
  text += "]\n";
  const dem::ChannelCellSpec from_cell = campaign::parse_cell_config(text, dem_dir + "t.toml");
  CHECK(from_cell.rock_radius == from_plan.rock_radius);
  CHECK(from_cell.fit_rock_to_cell == from_plan.fit_rock_to_cell);
  CHECK(from_cell.plate_layers == from_plan.plate_layers);
  CHECK(from_cell.pillar_height == from_plan.pillar_height);
  CHECK(from_cell.unbalanced_threshold == from_plan.unbalanced_threshold);
  CHECK(from_cell.density_scaling == from_plan.density_scaling);
  CHECK(from_cell.pack_max_final_steps == from_plan.pack_max_final_steps);
  CHECK(from_cell.tau == from_plan.tau);
  CHECK(from_cell.seed == from_plan.seed);
  CHECK(from_cell.proppant_r_min == doctest::Approx(from_plan.proppant_r_min));
  CHECK(from_cell.rock_contact_modulus == doctest::Approx(from_plan.rock_contact_modulus));
  CHECK(from_cell.stages.size() == from_plan.stages.size());
  CHECK(from_cell.rock.contact_modulus == from_plan.rock.contact_modulus);
}

TEST_CASE("the default plan under the one naming finds all 648 stored points (spec hashes unchanged)") {
  const fs::path root(CHANFRAC_SOURCE_DIR);
  const campaign::Plan plan = campaign::load_plan(root / "data/plans/default.toml");
  const campaign::Store store(root / plan.store);
  std::size_t found = 0, points = 0;
  for (const campaign::PointSpec& p : campaign::expand(plan)) {
    ++points;
    const campaign::Lookup l = store.lookup(p);
    found += l.state == campaign::Lookup::State::ok || l.state == campaign::Lookup::State::failed;
  }
  CHECK(points == 648);
  CHECK(found == 648);
}

TEST_CASE("every shipped triaxial and pillar config reads through its key table") {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dem_dir)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".toml") continue;
    if (name.starts_with("triaxial")) {
      const dem::TriaxialConfig c = campaign::load_triaxial_config(e.path());
      CHECK_MESSAGE(fs::exists(c.materials), name);  // resolved against the config's folder
      ++n;
    } else if (name.starts_with("pillar")) {
      const dem::PillarConfig c = campaign::load_pillar_config(e.path());
      CHECK_MESSAGE(fs::exists(c.materials), name);
      ++n;
    }
  }
  CHECK(n >= 3);
}

TEST_CASE("triaxial and pillar config errors name the file, the line, the key, the value and the range") {
  const auto error = [](auto&& parse, const std::string& text) {
    try {
      (void)parse(text, dem_dir + "t.toml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const auto tri = [](std::string_view t, const std::string& s) {
    return campaign::parse_triaxial_config(t, s);
  };
  const auto pil = [](std::string_view t, const std::string& s) {
    return campaign::parse_pillar_config(t, s);
  };
  CHECK(error(tri, "seed = 1\n[sample]\nradius_mm = 500\n") ==
        dem_dir + "t.toml:3: sample.radius_mm = 500 is outside the allowed range [0.001, 100] mm");
  CHECK(error(pil, "[pillar]\nradius_mm = 2\n[loading]\nsample_interval = 2.5\n") ==
        dem_dir + "t.toml:4: loading.sample_interval = 2.5 must be a whole number");
  CHECK(
      error(pil, "[pillar]\nradius = 2\n").rfind(dem_dir + "t.toml:2: pillar.radius is not a known key", 0) ==
      0);
  CHECK(error(tri, "[sample\n").rfind(dem_dir + "t.toml:1: ", 0) == 0);  // TOML syntax, with its line
  const dem::PillarConfig c = campaign::parse_pillar_config("materials = \"m.mat\"\n", dem_dir + "t.toml");
  CHECK(fs::path(c.materials) == fs::path(dem_dir) / "m.mat");
}
