// The channel-cell key table and its checks (channel_cell_config.hpp).
#include "dem_engine/channel_cell_config.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace chanfrac::dem {
namespace {

using Spec = ChannelCellSpec;
using Config = ChannelCellConfig;
using Setter = std::function<void(Config&, const ConfigValue&)>;

constexpr bool open = true;
constexpr bool closed = false;
constexpr KeyKind number = KeyKind::number;
constexpr KeyKind whole = KeyKind::whole;
constexpr KeyKind flag = KeyKind::flag;
constexpr KeyKind text = KeyKind::text;
constexpr KeyKind numbers = KeyKind::numbers;
constexpr CellKeyScope any = CellKeyScope::any;
constexpr CellKeyScope cell_only = CellKeyScope::cell_only;
constexpr CellKeyRock bonded = CellKeyRock::bonded_plates;

/// A spec field set from a number times `scale` (edge unit → SI), a whole number, or a list.
template <class T>
Setter to(T Spec::*field, double scale = 1.0) {
  return [field, scale](Config& c, const ConfigValue& v) {
    if constexpr (std::is_same_v<T, std::vector<double>>) {
      std::vector<double> out;
      for (double x : std::get<std::vector<double>>(v)) out.push_back(x * scale);
      c.spec.*field = std::move(out);
    } else {
      c.spec.*field = static_cast<T>(std::get<double>(v) * scale);
    }
  };
}

/// A spec flag.
Setter to(bool Spec::*field) {
  return [field](Config& c, const ConfigValue& v) { c.spec.*field = std::get<bool>(v); };
}

/// A field of the config outside the spec (resolved by finish_channel_cell or by the reader).
Setter to_config(std::optional<double> Config::*field, double scale) {
  return [field, scale](Config& c, const ConfigValue& v) { c.*field = std::get<double>(v) * scale; };
}
Setter to_config(std::string Config::*field) {
  return [field](Config& c, const ConfigValue& v) { c.*field = std::get<std::string>(v); };
}

/// A field of the half-space rock (spec.half_space), a number or a whole number.
template <class T>
Setter to_half_space(T HalfSpaceRock::*field) {
  return [field](Config& c, const ConfigValue& v) {
    c.spec.half_space.*field = static_cast<T>(std::get<double>(v));
  };
}

/// A text key naming one of a few choices (`rock.model = "half-space"`): the spec field takes the named
/// value; any other text is refused with the key, the value and the allowed names.
template <class E>
Setter choice(const char* key, const char* what, E Spec::*field,
              std::vector<std::pair<std::string, E>> names) {
  return [key, what, field, names = std::move(names)](Config& c, const ConfigValue& v) {
    const std::string& s = std::get<std::string>(v);
    std::string allowed;
    for (const auto& [name, value] : names) {
      if (name == s) {
        c.spec.*field = value;
        return;
      }
      allowed += (allowed.empty() ? "" : ", ") + name;
    }
    throw std::invalid_argument(std::string(key) + " = \"" + s + "\" is not " + what +
                                " (allowed: " + allowed + ")");
  };
}

Setter rock_model() {
  return choice("rock.model", "a rock model", &Spec::rock_model,
                {{"bonded-particles", RockModel::kBondedParticles}, {"half-space", RockModel::kHalfSpace}});
}
Setter cell_geometry() {
  return choice("cell.geometry", "a tau geometry", &Spec::geometry,
                {{"fixed-radius", CellGeometry::kFixedRadius}, {"fixed-side", CellGeometry::kFixedSide}});
}
Setter plate_backing() {
  return choice("rock.backing", "a backing", &Spec::backing,
                {{"platen", PlateBacking::kPlaten}, {"pressure", PlateBacking::kPressure}});
}
Setter cell_layout() {
  return choice("cell.layout", "a layout", &Spec::layout,
                {{"pillar", CellLayout::kPillar}, {"uniform", CellLayout::kUniform}});
}

/// rock.face_grid: an even number of nodes per side.
Setter face_grid() {
  return [](Config& c, const ConfigValue& v) {
    const double n = std::get<double>(v);
    if (std::fmod(n, 2.0) != 0.0) fail_key("rock.face_grid", v, "must be an even whole number");
    c.spec.half_space.grid = static_cast<std::size_t>(n);
  };
}

// clang-format off
const std::vector<CellKey>& table() {
  static const std::vector<CellKey> keys = {
    // name, kind, range, unit, doc, setter, scope, campaign source, old plan name
    {"seed", whole, {0, 1.8e19, closed}, "", "random seed of the pack", to(&Spec::seed), cell_only, "axes.seeds", ""},
    {"threads", whole, {0, 256, closed}, "", "OpenMP threads (results do not depend on it)", to(&Spec::threads), any, "", "threads"},
    {"materials", text, {}, "", "material file (paper Tables 1, 2), relative to the config file", to_config(&Config::materials), cell_only, "the plan's materials", ""},
    {"rock_material", text, {}, "", "rock section of the material file", to_config(&Config::rock_material), cell_only, "the section [rock]", ""},
    {"proppant_material", text, {}, "", "proppant section of the material file", to_config(&Config::proppant_material), cell_only, "the section [proppant]", ""},
    {"cell.tau", number, {0, 3.67, open}, "", "nominal time ratio t_p/t_f", to(&Spec::tau), cell_only, "axes.tau", ""},
    {"cell.geometry", text, {}, "", "tau geometry: \"fixed-radius\" (r = pillar_radius_mm, l from tau by Eq. 5) or \"fixed-side\" (l = side_mm, r = l sqrt(tau/(pi(1+tau))))", cell_geometry(), any, "", ""},
    {"cell.pillar_radius_mm", number, {0, 1000, open}, "mm", "pillar radius r (fixed-radius geometry)", to(&Spec::pillar_radius, 1e-3), any, "", "pillar_radius_mm"},
    {"cell.side_mm", number, {0, 1000, open}, "mm", "cell side l (fixed-side geometry)", to(&Spec::cell_side, 1e-3), any, "", ""},
    {"cell.layout", text, {}, "", "proppant layout: \"pillar\" (the channel cell) or \"uniform\" (the conventional reference: a uniform layer over the whole cell)", cell_layout(), any, "", ""},
    {"cell.pillar_height_mm", number, {0, 1000, open}, "mm", "pillar height h0 = initial aperture w0", to(&Spec::pillar_height, 1e-3), any, "", "pillar_height_mm"},
    {"proppant.radius_min_mm", number, {0, 100, open}, "mm", "smallest proppant radius", to(&Spec::proppant_r_min, 1e-3), cell_only, "axes.mesh", ""},
    {"proppant.radius_max_mm", number, {0, 100, open}, "mm", "largest proppant radius", to(&Spec::proppant_r_max, 1e-3), cell_only, "axes.mesh", ""},
    {"proppant.concentration_kg_m2", number, {0, 1000, open}, "kg/m2", "areal proppant mass over the pillar footprint", to(&Spec::concentration), cell_only, "axes.concentration_kg_m2", ""},
    {"proppant.areal_mass_kg_m2", number, {0, 1000, open}, "kg/m2", "uniform layout: the layer's mass per fracture area (default c tau/(1+tau), the channel cell's)", to(&Spec::layer_areal_mass), any, "", ""},
    {"proppant.bond_gap_ratio", number, {0, 1, closed}, "", "bond where gap <= ratio x mean radius", to(&Spec::bond_gap_ratio), any, "", "bond_gap_ratio"},
    {"rock.radius_mm", number, {0, 100, open}, "mm", "rock grain radius R_rock", to(&Spec::rock_radius, 1e-3), any, "", "rock_radius_mm", bonded},
    {"rock.plate_layers", whole, {2, 100, closed}, "", "BCC layers per rock plate", to(&Spec::plate_layers), any, "", "plate_layers", bonded},
    {"rock.fit_to_cell", flag, {}, "", "fit the rock radius to the exact cell side of tau", to(&Spec::fit_rock_to_cell), any, "", "fit_rock_to_cell", bonded},
    {"rock.backing", text, {}, "", "bonded plates: \"platen\" (the top plate's back layer glued to the servo platen) or \"pressure\" (a uniform force sigma l^2 / n on each of its n back-layer particles)", plate_backing(), any, "", "", bonded},
    {"rock.contact_modulus_GPa", number, {0, 1e4, open}, "GPa", "rock contact modulus E_c (instead of modulus_GPa + E_per_Ec)", to_config(&Config::rock_contact_modulus, 1e9), cell_only, "axes.modulus_GPa with rock.E_per_Ec", "", bonded},
    {"rock.modulus_GPa", number, {0, 1e4, open}, "GPa", "macroscopic rock E (with E_per_Ec: E_c = E / E_per_Ec)", to_config(&Config::rock_modulus, 1e9), cell_only, "axes.modulus_GPa", ""},
    {"rock.E_per_Ec", number, {0, 1e3, open}, "", "E over E_c from the triaxial calibration", to_config(&Config::rock_E_per_Ec, 1.0), any, "", "E_per_Ec", bonded},
    {"rock.model", text, {}, "", "rock model: \"bonded-particles\" (the plate keys) or \"half-space\" (docs/rock-face.md; modulus_GPa is E itself)", rock_model(), any, "", ""},
    {"rock.poisson_ratio", number, {0, 0.4999, closed}, "", "half-space: Poisson ratio nu of the rock", to_half_space(&HalfSpaceRock::poisson), any, "", ""},
    {"rock.face_grid", whole, {4, 4096, closed}, "", "half-space: face grid nodes per side (even)", face_grid(), any, "", ""},
    {"rock.face_update_interval", whole, {0, 1e6, closed}, "", "half-space: steps between face updates", to_half_space(&HalfSpaceRock::update_interval), any, "", ""},
    {"rock.face_relaxation", number, {0, 1, closed}, "", "half-space: relaxation of each face update", to_half_space(&HalfSpaceRock::relaxation), any, "", ""},
    {"loading.stress_MPa", numbers, {0, 1e4, open}, "MPa", "closure-stress stages, increasing", to(&Spec::stages, 1e6), cell_only, "axes.stress_MPa", ""},
    {"loading.servo_tolerance", number, {0, 0.5, open}, "", "platen stress within this fraction of the target", to(&Spec::servo_tolerance), any, "", "servo_tolerance"},
    {"loading.unbalanced_threshold", number, {0, 1, open}, "", "equilibrium: unbalanced-force ratio below this", to(&Spec::unbalanced_threshold), any, "", "unbalanced_threshold"},
    {"loading.max_steps_per_stage", whole, {1, 1e12, closed}, "", "steps before a stage is recorded unconverged", to(&Spec::max_steps_per_stage), any, "", "max_steps_per_stage"},
    {"loading.check_interval", whole, {1, 1e9, closed}, "", "steps between equilibrium checks", to(&Spec::check_interval), any, "", "check_interval"},
    {"loading.servo_relaxation", number, {0, 1, open}, "", "servo gain alpha", to(&Spec::servo_relaxation), any, "", "servo_relaxation"},
    {"loading.platen_max_speed_m_s", number, {0, 1e3, open}, "m/s", "servo platen speed limit", to(&Spec::platen_max_speed), any, "", "platen_max_speed_m_s"},
    {"loading.platen_max_travel_per_step", number, {0, 0.999, open}, "", "servo platen speed limit as travel per step over the mean proppant radius (replaces platen_max_speed_m_s)", to(&Spec::platen_max_travel), any, "", ""},
    {"loading.damping", number, {0, 0.99, closed}, "", "local non-viscous damping coefficient", to(&Spec::damping), any, "", "damping"},
    {"loading.density_scaling", flag, {}, "", "quasi-static inertia scaling", to(&Spec::density_scaling), any, "", "density_scaling"},
    {"loading.stop_when_closed", flag, {}, "", "end the loading when the channel closes (w_f <= 0.1 d_ave), as at a crushed pillar", to(&Spec::stop_when_closed), any, "", ""},
    {"loading.timestep_safety", number, {0, 1, open}, "", "time step over the critical step", to(&Spec::timestep_safety), any, "", "timestep_safety"},
    {"pack.growth_stages", whole, {1, 1e4, closed}, "", "radius-expansion stages", to(&Spec::pack_growth_stages), any, "", "pack_growth_stages"},
    {"pack.relax_ratio", number, {0, 1, open}, "", "pack relaxation criterion", to(&Spec::pack_relax_ratio), any, "", "pack_relax_ratio"},
    {"pack.max_steps_per_stage", whole, {1, 1e12, closed}, "", "pack steps per growth stage", to(&Spec::pack_max_steps_per_stage), any, "", "pack_max_steps_per_stage"},
    {"pack.max_final_steps", whole, {1, 1e12, closed}, "", "pack relaxation steps at the end", to(&Spec::pack_max_final_steps), any, "", "pack_max_final_steps"},
  };
  return keys;
}
// clang-format on

}  // namespace

const std::vector<CellKey>& channel_cell_keys() { return table(); }

const CellKey* find_channel_cell_key(std::string_view name) {
  for (const CellKey& k : table()) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

const CellKey* find_renamed_channel_cell_key(std::string_view old_name) {
  for (const CellKey& k : table()) {
    if (!k.old_name.empty() && k.old_name == old_name && k.old_name != k.name) return &k;
  }
  return nullptr;
}

void apply_channel_cell_key(ChannelCellConfig& config, std::string_view name, const ConfigValue& value,
                            CellReader reader) {
  const CellKey* k = find_channel_cell_key(name);
  if (k == nullptr) {
    if (const CellKey* renamed = find_renamed_channel_cell_key(name)) {
      throw std::invalid_argument(std::string(name) + " was renamed: use " + std::string(renamed->name));
    }
    std::string list;
    for (const CellKey& c : table()) list += (list.empty() ? "" : ", ") + std::string(c.name);
    throw std::invalid_argument(std::string(name) + " is not a known key (known: " + list + ")");
  }
  if (reader == CellReader::campaign && k->scope == CellKeyScope::cell_only) {
    throw std::invalid_argument(std::string(name) + " is set by " + std::string(k->campaign_source) +
                                " in a campaign, not by a resolution key");
  }
  check_key_value(name, k->kind, k->range, k->unit, value);
  k->set(config, value);
  config.given.emplace_back(k->name);
}

void check_channel_cell_keys(const ChannelCellConfig& config) {
  const auto given = [&config](std::string_view name) {
    return std::find(config.given.begin(), config.given.end(), name) != config.given.end();
  };
  if (config.spec.geometry == CellGeometry::kFixedSide) {
    if (!given("cell.side_mm")) {
      throw std::invalid_argument(
          "cell.geometry = \"fixed-side\" needs cell.side_mm (the cell side l; the pillar radius is "
          "l sqrt(tau/(pi(1+tau))))");
    }
    if (given("cell.pillar_radius_mm")) {
      throw std::invalid_argument(
          "cell.pillar_radius_mm is a fixed-radius key: with cell.geometry = \"fixed-side\" the pillar "
          "radius follows from cell.side_mm and tau");
    }
  } else if (given("cell.side_mm")) {
    throw std::invalid_argument(
        "cell.side_mm needs cell.geometry = \"fixed-side\" (the fixed-radius geometry, the default, takes "
        "cell.pillar_radius_mm and the side from tau by Eq. 5)");
  }
  if (config.spec.layout != CellLayout::kUniform && given("proppant.areal_mass_kg_m2")) {
    throw std::invalid_argument(
        "proppant.areal_mass_kg_m2 needs cell.layout = \"uniform\" (a pillar's mass is "
        "proppant.concentration_kg_m2 over its footprint)");
  }
  if (config.spec.rock_model != RockModel::kHalfSpace) return;
  std::string bonded_keys;
  for (const std::string& name : config.given) {
    const CellKey* k = find_channel_cell_key(name);
    if (k != nullptr && k->rock == CellKeyRock::bonded_plates &&
        bonded_keys.find(name) == std::string::npos) {
      bonded_keys += (bonded_keys.empty() ? "" : ", ") + name;
    }
  }
  if (!bonded_keys.empty()) {
    throw std::invalid_argument(bonded_keys +
                                (bonded_keys.find(',') == std::string::npos ? " is a bonded-particles key"
                                                                            : " are bonded-particles keys") +
                                " (rock plates); rock.model = \"half-space\" has no rock particles and "
                                "takes rock.modulus_GPa as E itself");
  }
}

ChannelCellSpec finish_channel_cell(const ChannelCellConfig& config) {
  check_channel_cell_keys(config);
  ChannelCellSpec s = config.spec;
  if (s.rock_model == RockModel::kHalfSpace) {  // E itself, no E_c calibration (docs/rock-face.md)
    if (config.rock_modulus) s.half_space.modulus = *config.rock_modulus;
    return s;
  }
  const bool e = config.rock_modulus.has_value();
  const bool ratio = config.rock_E_per_Ec.has_value();
  if (config.rock_contact_modulus && (e || ratio)) {
    throw std::invalid_argument(
        "give either rock.contact_modulus_GPa or rock.modulus_GPa with rock.E_per_Ec");
  }
  if (e != ratio) {
    throw std::invalid_argument("rock.modulus_GPa and rock.E_per_Ec go together (E_c = E / E_per_Ec)");
  }
  if (config.rock_contact_modulus) s.rock_contact_modulus = *config.rock_contact_modulus;
  if (e) s.rock_contact_modulus = *config.rock_modulus / *config.rock_E_per_Ec;
  return s;
}

}  // namespace chanfrac::dem
