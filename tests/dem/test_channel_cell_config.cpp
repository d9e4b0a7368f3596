// The channel-cell key table (dem_engine/channel_cell_config.hpp): kinds, ranges and their text,
// conversions to SI, old names, reader scopes and the cross-key rock modulus rule. No DEM run.
#include <doctest/doctest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "dem_engine/channel_cell_config.hpp"

using namespace chanfrac::dem;

namespace {

std::string error_of(std::string_view name, const ConfigValue& v, CellReader reader = CellReader::dem_cell) {
  ChannelCellConfig c;
  try {
    apply_channel_cell_key(c, name, v, reader);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("every key is named once, documented, and its range says what it holds") {
  std::set<std::string_view> names, old_names;
  for (const CellKey& k : channel_cell_keys()) {
    CHECK_MESSAGE(names.insert(k.name).second, k.name);
    if (!k.old_name.empty()) CHECK_MESSAGE(old_names.insert(k.old_name).second, k.old_name);
    CHECK_MESSAGE(!k.doc.empty(), k.name);
    CHECK_MESSAGE(k.set != nullptr, k.name);
    CHECK_MESSAGE((k.scope == CellKeyScope::any || !k.campaign_source.empty()), k.name);
    const bool numeric = k.kind == KeyKind::number || k.kind == KeyKind::whole || k.kind == KeyKind::numbers;
    if (numeric) CHECK_MESSAGE(k.range.hi > k.range.lo, k.name);
    // A unit in the name and in the message agree ("_mm" ↔ "mm").
    if (!k.unit.empty() && k.unit != "kg/m2" && k.unit != "m/s") {
      std::string suffix(1, '_');
      suffix.append(k.unit);
      CHECK_MESSAGE(k.name.ends_with(suffix), k.name);
    }
  }
  for (std::string_view old : old_names) {
    const CellKey* k = find_renamed_channel_cell_key(old);
    if (old != "threads") CHECK_MESSAGE((k != nullptr && k->name != old), old);
  }
}

TEST_CASE("values are converted from the edge units to SI") {
  ChannelCellConfig c;
  apply_channel_cell_key(c, "rock.radius_mm", 0.5, CellReader::dem_cell);
  apply_channel_cell_key(c, "cell.pillar_radius_mm", 4.0, CellReader::dem_cell);
  apply_channel_cell_key(c, "rock.plate_layers", 3.0, CellReader::dem_cell);
  apply_channel_cell_key(c, "rock.fit_to_cell", true, CellReader::dem_cell);
  apply_channel_cell_key(c, "loading.stress_MPa", std::vector<double>{5, 10}, CellReader::dem_cell);
  apply_channel_cell_key(c, "loading.max_steps_per_stage", 1234.0, CellReader::dem_cell);
  apply_channel_cell_key(c, "materials", std::string("x.mat"), CellReader::dem_cell);
  apply_channel_cell_key(c, "loading.platen_max_travel_per_step", 4e-4, CellReader::campaign);
  CHECK(c.spec.platen_max_travel == 4e-4);
  CHECK(c.spec.rock_radius == 0.5e-3);
  CHECK(c.spec.pillar_radius == 4e-3);
  CHECK(c.spec.plate_layers == 3);
  CHECK(c.spec.fit_rock_to_cell);
  CHECK(c.spec.stages == std::vector<double>{5e6, 10e6});
  CHECK(c.spec.max_steps_per_stage == 1234);
  CHECK(c.materials == "x.mat");
}

TEST_CASE("bad values name the key, the value and the range") {
  CHECK(error_of("rock.radius_mm", 500.0) == "rock.radius_mm = 500 is outside the allowed range (0, 100] mm");
  CHECK(error_of("rock.radius_mm", 0.0) == "rock.radius_mm = 0 is outside the allowed range (0, 100] mm");
  CHECK(error_of("loading.damping", 0.0).empty());  // closed low end: [0, 0.99]
  CHECK(error_of("loading.damping", 1.0) == "loading.damping = 1 is outside the allowed range [0, 0.99]");
  CHECK(error_of("rock.plate_layers", 2.5) == "rock.plate_layers = 2.5 must be a whole number");
  CHECK(error_of("rock.plate_layers", 1.0).find("[2, 100]") != std::string::npos);
  CHECK(error_of("rock.fit_to_cell", 1.0) == "rock.fit_to_cell = 1 must be true or false");
  CHECK(error_of("rock.radius_mm", std::string("big")) == "rock.radius_mm = \"big\" must be a number");
  CHECK(error_of("loading.stress_MPa", std::vector<double>{10, 5}).find("strictly increasing (entry 2)") !=
        std::string::npos);
  CHECK(error_of("loading.stress_MPa", std::vector<double>{}).find("must not be empty") != std::string::npos);
  CHECK(error_of("rock.radiusmm", 1.0).find("rock.radiusmm is not a known key (known: seed, ") == 0);
}

TEST_CASE("old key names are rejected with the new name") {
  CHECK(error_of("rock_radius_mm", 0.5) == "rock_radius_mm was renamed: use rock.radius_mm");
  CHECK(error_of("fit_rock_to_cell", true) == "fit_rock_to_cell was renamed: use rock.fit_to_cell");
  CHECK(error_of("pack_growth_stages", 6.0) == "pack_growth_stages was renamed: use pack.growth_stages");
  CHECK(error_of("max_steps_per_stage", 6.0) ==
        "max_steps_per_stage was renamed: use loading.max_steps_per_stage");
  CHECK(error_of("threads", 1.0).empty());  // kept its name
}

TEST_CASE("a campaign may not set what its plan's axes set") {
  CHECK(error_of("cell.tau", 0.5, CellReader::campaign) ==
        "cell.tau is set by axes.tau in a campaign, not by a resolution key");
  CHECK(error_of("cell.tau", 0.5, CellReader::dem_cell).empty());
  CHECK(error_of("rock.modulus_GPa", 32.0, CellReader::campaign).find("axes.modulus_GPa") !=
        std::string::npos);
  CHECK(error_of("rock.E_per_Ec", 1.69, CellReader::campaign).empty());
}

TEST_CASE("the rock contact modulus: given, or E / (E/E_c), never both") {
  ChannelCellConfig c;
  CHECK(finish_channel_cell(c).rock_contact_modulus == 0.0);  // the material's own value
  c.rock_modulus = 32e9;
  CHECK_THROWS_WITH_AS(finish_channel_cell(c), doctest::Contains("go together"), std::invalid_argument);
  c.rock_E_per_Ec = 1.6;
  CHECK(finish_channel_cell(c).rock_contact_modulus == 32e9 / 1.6);
  c.rock_contact_modulus = 10e9;
  CHECK_THROWS_WITH_AS(finish_channel_cell(c), doctest::Contains("either rock.contact_modulus_GPa"),
                       std::invalid_argument);
  c.rock_modulus.reset();
  c.rock_E_per_Ec.reset();
  CHECK(finish_channel_cell(c).rock_contact_modulus == 10e9);
}

TEST_CASE("data/dem/cell-ci.toml documents every key") {
  std::ifstream in(std::string(CHANFRAC_SOURCE_DIR) + "/data/dem/cell-ci.toml");
  REQUIRE(in);
  std::ostringstream text;
  text << in.rdbuf();
  for (const CellKey& k : channel_cell_keys()) {
    const std::string leaf(k.name.substr(k.name.rfind('.') + 1));
    CHECK_MESSAGE(text.str().find(leaf) != std::string::npos, k.name);
  }
}

namespace {

/// The message of check_channel_cell_keys after the keys (name, value) are applied, "" if none.
std::string cross_error(const std::vector<std::pair<std::string, ConfigValue>>& keys) {
  ChannelCellConfig c;
  for (const auto& [name, v] : keys) apply_channel_cell_key(c, name, v, CellReader::dem_cell);
  try {
    check_channel_cell_keys(c);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("cell.geometry: fixed-radius (default, pillar_radius_mm) or fixed-side (side_mm)") {
  ChannelCellConfig c;
  CHECK(c.spec.geometry == CellGeometry::kFixedRadius);
  apply_channel_cell_key(c, "cell.geometry", std::string("fixed-side"), CellReader::campaign);
  apply_channel_cell_key(c, "cell.side_mm", 13.54, CellReader::campaign);
  CHECK(c.spec.geometry == CellGeometry::kFixedSide);
  CHECK(c.spec.cell_side == 13.54e-3);
  CHECK_NOTHROW(check_channel_cell_keys(c));
  CHECK(error_of("cell.geometry", std::string("fixed-area")) ==
        "cell.geometry = \"fixed-area\" is not a tau geometry (allowed: fixed-radius, fixed-side)");
  CHECK(error_of("cell.side_mm", 0.0) == "cell.side_mm = 0 is outside the allowed range (0, 1000] mm");
  CHECK(cross_error({{"cell.geometry", std::string("fixed-side")}})
            .find("cell.geometry = \"fixed-side\" needs cell.side_mm") == 0);
  CHECK(cross_error({{"cell.side_mm", 13.54}}).find("cell.side_mm needs cell.geometry = \"fixed-side\"") ==
        0);
  CHECK(cross_error({{"cell.geometry", std::string("fixed-radius")}, {"cell.side_mm", 13.54}})
            .find("needs cell.geometry") != std::string::npos);
  CHECK(cross_error({{"cell.geometry", std::string("fixed-side")},
                     {"cell.side_mm", 13.54},
                     {"cell.pillar_radius_mm", 5.0}})
            .find("cell.pillar_radius_mm is a fixed-radius key") == 0);
  CHECK(
      cross_error({{"cell.geometry", std::string("fixed-radius")}, {"cell.pillar_radius_mm", 5.0}}).empty());
}

TEST_CASE("rock.model = half-space refuses the bonded plates' keys, naming them") {
  const ConfigValue hs = std::string("half-space");
  CHECK(cross_error({{"rock.model", hs}, {"rock.face_grid", 32.0}, {"rock.poisson_ratio", 0.25}}).empty());
  CHECK(cross_error({{"rock.model", hs}, {"rock.radius_mm", 0.5}}) ==
        "rock.radius_mm is a bonded-particles key (rock plates); rock.model = \"half-space\" has no rock "
        "particles and takes rock.modulus_GPa as E itself");
  CHECK(cross_error({{"rock.plate_layers", 3.0}, {"rock.model", hs}, {"rock.fit_to_cell", true}})
            .find("rock.plate_layers, rock.fit_to_cell are bonded-particles keys") == 0);
  CHECK(cross_error({{"rock.model", hs}, {"rock.E_per_Ec", 1.6}}).find("rock.E_per_Ec is a bonded") == 0);
  CHECK(cross_error({{"rock.model", hs}, {"rock.contact_modulus_GPa", 10.0}})
            .find("rock.contact_modulus_GPa is a bonded") == 0);
  // The same keys are fine for the bonded plates, and finish_channel_cell applies the rule too.
  CHECK(
      cross_error({{"rock.radius_mm", 0.5}, {"rock.plate_layers", 3.0}, {"rock.fit_to_cell", true}}).empty());
  ChannelCellConfig c;
  apply_channel_cell_key(c, "rock.model", hs, CellReader::dem_cell);
  apply_channel_cell_key(c, "rock.plate_layers", 3.0, CellReader::dem_cell);
  CHECK_THROWS_WITH_AS(finish_channel_cell(c),
                       doctest::Contains("rock.plate_layers is a bonded-particles key"),
                       std::invalid_argument);
  // Every key the rule names is a rock key.
  for (const CellKey& k : channel_cell_keys()) {
    if (k.rock == CellKeyRock::bonded_plates) CHECK_MESSAGE(k.name.starts_with("rock."), k.name);
  }
}

TEST_CASE("rock.backing: platen (default) or pressure, a bonded-plates key") {
  ChannelCellConfig c;
  CHECK(c.spec.backing == PlateBacking::kPlaten);
  apply_channel_cell_key(c, "rock.backing", std::string("pressure"), CellReader::campaign);
  CHECK(c.spec.backing == PlateBacking::kPressure);
  apply_channel_cell_key(c, "rock.backing", std::string("platen"), CellReader::campaign);
  CHECK(c.spec.backing == PlateBacking::kPlaten);
  CHECK(error_of("rock.backing", std::string("spring")) ==
        "rock.backing = \"spring\" is not a backing (allowed: platen, pressure)");
  CHECK(cross_error({{"rock.model", std::string("half-space")}, {"rock.backing", std::string("pressure")}})
            .find("rock.backing is a bonded-particles key") == 0);
}

TEST_CASE("cell.layout: pillar (default) or uniform; proppant.areal_mass_kg_m2 only for the layer") {
  ChannelCellConfig c;
  CHECK(c.spec.layout == CellLayout::kPillar);
  apply_channel_cell_key(c, "cell.layout", std::string("uniform"), CellReader::campaign);
  apply_channel_cell_key(c, "proppant.areal_mass_kg_m2", 3.5, CellReader::campaign);
  CHECK(c.spec.layout == CellLayout::kUniform);
  CHECK(c.spec.layer_areal_mass == 3.5);
  CHECK_NOTHROW(check_channel_cell_keys(c));
  CHECK(error_of("cell.layout", std::string("channels")) ==
        "cell.layout = \"channels\" is not a layout (allowed: pillar, uniform)");
  CHECK(
      cross_error({{"proppant.areal_mass_kg_m2", 3.5}}).find("proppant.areal_mass_kg_m2 needs cell.layout") ==
      0);
  CHECK(cross_error({{"cell.layout", std::string("pillar")}, {"proppant.areal_mass_kg_m2", 3.5}})
            .find("needs cell.layout = \"uniform\"") != std::string::npos);
}
