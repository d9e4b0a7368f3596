// The triaxial and pillar key tables (scenario_config.hpp).
#include "dem_engine/scenario_config.hpp"

namespace chanfrac::dem {
namespace {

constexpr bool closed = false;
constexpr KeyKind number = KeyKind::number;
constexpr KeyKind whole = KeyKind::whole;
constexpr KeyKind text = KeyKind::text;

using Tri = TriaxialConfig;
using TriSpec = TriaxialSpec;
using Pil = PillarConfig;
using PilSpec = PillarSpec;

/// Setter of an optional length of the pillar config from mm.
std::function<void(Pil&, const ConfigValue&)> to_mm(std::optional<double> Pil::*field) {
  return [field](Pil& c, const ConfigValue& v) { c.*field = std::get<double>(v) * 1e-3; };
}

}  // namespace

// clang-format off
const std::vector<ConfigKey<TriaxialConfig>>& triaxial_keys() {
  static const std::vector<ConfigKey<Tri>> keys = {
    // name, kind, range, unit, doc, setter
    {"seed", whole, {0, 1.8e19, closed}, "", "random seed of the sample", to_spec<Tri>(&TriSpec::seed)},
    {"threads", whole, {0, 256, closed}, "", "OpenMP threads (results do not depend on it)", to_spec<Tri>(&TriSpec::threads)},
    {"materials", text, {}, "", "material file (paper Table 1), relative to the config file", to_text(&Tri::materials)},
    {"rock_material", text, {}, "", "rock section of the material file", to_text(&Tri::rock_material)},
    {"sample.radius_mm", number, {1e-3, 100, closed}, "mm", "BCC particle radius R", to_spec<Tri>(&TriSpec::particle_radius, 1e-3)},
    {"sample.diameter_mm", number, {1e-3, 1e4, closed}, "mm", "sample diameter D", to_spec<Tri>(&TriSpec::diameter, 1e-3)},
    {"sample.height_mm", number, {1e-3, 1e4, closed}, "mm", "sample height H", to_spec<Tri>(&TriSpec::height, 1e-3)},
    {"sample.radius_jitter", number, {0, 0.49, closed}, "", "relative radius jitter of the lattice", to_spec<Tri>(&TriSpec::radius_jitter)},
    {"rock.contact_modulus_GPa", number, {1e-6, 1e4, closed}, "GPa", "contact modulus E_c (bond modulus scaled alike)", to_spec<Tri>(&TriSpec::contact_modulus, 1e9)},
    {"loading.confining_MPa", number, {0, 1e4, closed}, "MPa", "confining stress sigma_3 (0 = unconfined)", to_spec<Tri>(&TriSpec::confining_stress, 1e6)},
    {"loading.strain_rate_per_s", number, {1e-9, 1e6, closed}, "1/s", "platen strain rate", to_spec<Tri>(&TriSpec::strain_rate)},
    {"loading.max_strain", number, {1e-6, 0.49, closed}, "", "stop at this axial strain", to_spec<Tri>(&TriSpec::max_strain)},
    {"loading.stop_fraction", number, {0.01, 0.99, closed}, "", "stop once q < fraction x peak after the peak", to_spec<Tri>(&TriSpec::stop_fraction)},
    {"loading.platen_friction", number, {0, 10, closed}, "", "platen friction coefficient", to_spec<Tri>(&TriSpec::platen_friction)},
    {"loading.lateral_walls", whole, {8, 360, closed}, "", "sides of the confining polygon", to_spec<Tri>(&TriSpec::lateral_walls)},
    {"loading.sample_interval", whole, {1, 1e9, closed}, "", "steps between curve points", to_spec<Tri>(&TriSpec::sample_interval)},
    {"loading.max_consolidation_steps", whole, {1, 1e12, closed}, "", "steps of the confining stage at most", to_spec<Tri>(&TriSpec::max_consolidation_steps)},
    {"loading.damping", number, {0, 0.99, closed}, "", "local non-viscous damping coefficient", to_spec<Tri>(&TriSpec::damping)},
    {"loading.timestep_safety", number, {1e-3, 1, closed}, "", "time step over the critical step", to_spec<Tri>(&TriSpec::timestep_safety)},
    {"fit.window_lo", number, {0, 1, closed}, "", "E fit window start, fraction of the peak deviator", to_spec<Tri>(&TriSpec::e_window_lo)},
    {"fit.window_hi", number, {0, 1, closed}, "", "E fit window end, fraction of the peak deviator", to_spec<Tri>(&TriSpec::e_window_hi)},
  };
  return keys;
}

const std::vector<ConfigKey<PillarConfig>>& pillar_keys() {
  static const std::vector<ConfigKey<Pil>> keys = {
    // name, kind, range, unit, doc, setter
    {"seed", whole, {0, 1.8e19, closed}, "", "random seed of the pack", to_spec<Pil>(&PilSpec::seed)},
    {"threads", whole, {0, 256, closed}, "", "OpenMP threads (results do not depend on it)", to_spec<Pil>(&PilSpec::threads)},
    {"materials", text, {}, "", "material file (paper Table 2), relative to the config file", to_text(&Pil::materials)},
    {"proppant_material", text, {}, "", "proppant section of the material file", to_text(&Pil::proppant_material)},
    {"pillar.radius_mm", number, {1e-3, 1e3, closed}, "mm", "pillar radius r", to_spec<Pil>(&PilSpec::pillar_radius, 1e-3)},
    {"pillar.height_mm", number, {1e-3, 1e3, closed}, "mm", "pillar height h0", to_spec<Pil>(&PilSpec::pillar_height, 1e-3)},
    {"proppant.mesh", text, {}, "", "proppant mesh (40/70, 30/50, 20/40): radii from the catalogue", to_text(&Pil::mesh)},
    {"proppant.grain_size", text, {}, "", "the mesh's DEM grain sizes: paper-radius or sieve-diameter", to_text(&Pil::grain_size)},
    {"proppant.radius_min_mm", number, {1e-4, 100, closed}, "mm", "smallest proppant radius (over the mesh's)", to_mm(&Pil::r_min)},
    {"proppant.radius_max_mm", number, {1e-4, 100, closed}, "mm", "largest proppant radius (over the mesh's)", to_mm(&Pil::r_max)},
    {"proppant.concentration_kg_m2", number, {1e-3, 1e3, closed}, "kg/m2", "areal proppant mass over the pillar footprint", to_spec<Pil>(&PilSpec::concentration)},
    {"proppant.bond_gap_ratio", number, {0, 1, closed}, "", "bond where gap <= ratio x mean radius", to_spec<Pil>(&PilSpec::bond_gap_ratio)},
    {"loading.max_stress_MPa", number, {1e-3, 1e4, closed}, "MPa", "stop at this top-platen stress", to_spec<Pil>(&PilSpec::max_stress, 1e6)},
    {"loading.max_strain", number, {1e-4, 0.94, closed}, "", "or at this strain", to_spec<Pil>(&PilSpec::max_strain)},
    {"loading.strain_rate_per_s", number, {1e-6, 1e6, closed}, "1/s", "platen strain rate", to_spec<Pil>(&PilSpec::strain_rate)},
    {"loading.platen_friction", number, {0, 10, closed}, "", "platen friction coefficient", to_spec<Pil>(&PilSpec::platen_friction)},
    {"loading.sample_interval", whole, {1, 1e9, closed}, "", "steps between curve points", to_spec<Pil>(&PilSpec::sample_interval)},
    {"loading.damping", number, {0, 0.99, closed}, "", "local non-viscous damping coefficient", to_spec<Pil>(&PilSpec::damping)},
    {"loading.timestep_safety", number, {1e-3, 1, closed}, "", "time step over the critical step", to_spec<Pil>(&PilSpec::timestep_safety)},
    {"loading.porosity_every_MPa", number, {1e-3, 1e4, closed}, "MPa", "porosity milestones every this stress", [](Pil& c, const ConfigValue& v) { c.porosity_every_MPa = std::get<double>(v); }},
    {"pack.growth_stages", whole, {1, 1e4, closed}, "", "radius-expansion stages", to_spec<Pil>(&PilSpec::pack_growth_stages)},
    {"pack.relax_ratio", number, {1e-12, 1, closed}, "", "pack relaxation criterion", to_spec<Pil>(&PilSpec::pack_relax_ratio)},
    {"pack.max_steps_per_stage", whole, {1, 1e12, closed}, "", "pack steps per growth stage", to_spec<Pil>(&PilSpec::pack_max_steps_per_stage)},
    {"pack.max_final_steps", whole, {1, 1e12, closed}, "", "pack relaxation steps at the end", to_spec<Pil>(&PilSpec::pack_max_final_steps)},
  };
  return keys;
}
// clang-format on

void apply_triaxial_key(TriaxialConfig& config, std::string_view name, const ConfigValue& value) {
  apply_config_key(triaxial_keys(), config, name, value);
}

void apply_pillar_key(PillarConfig& config, std::string_view name, const ConfigValue& value) {
  apply_config_key(pillar_keys(), config, name, value);
}

std::vector<double> porosity_milestones(double every_MPa, double max_stress) {
  std::vector<double> out;
  for (int k = 1; k * every_MPa <= max_stress * 1e-6 * (1.0 + 1e-12); ++k) out.push_back(k * every_MPa * 1e6);
  return out;
}

}  // namespace chanfrac::dem
