// `chanfrac dem pillar CONFIG [--out DIR] [--mesh M] [--concentration C]`: unconfined compression of a
// bonded proppant pillar between rigid platens (dem_engine/scenario_pillar.hpp, paper Fig. 6).
// Writes curve.csv (stress–strain, failures), states.csv (porosity at stress milestones), pillar.json.
// Config keys: data/dem/pillar-ci.toml documents them.
#include <fmt/core.h>
#include <fmt/os.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "campaign/cell_config.hpp"
#include "cmd_dem_pillar.hpp"
#include "commands.hpp"
#include "dem_engine/material_file.hpp"
#include "dem_engine/scenario_pillar.hpp"
#include "dem_engine/vtk.hpp"
#include "dem_output.hpp"
#include "dem_profile.hpp"
#include "json/document.hpp"
#include "model/mesh.hpp"

namespace chanfrac::cli {

LoadedPillar read_pillar_config(const std::string& path, const PillarOverrides& o) {
  dem::PillarConfig config;
  try {
    config = campaign::load_pillar_config(path);
  } catch (const std::invalid_argument& e) {
    throw UserError{e.what()};
  }
  LoadedPillar out;
  out.material_path = config.materials;
  out.proppant_name = config.proppant_material;
  out.materials = dem::load_materials(config.materials);
  dem::PillarSpec& s = out.spec;
  s = config.spec;
  s.proppant = dem::find_material(out.materials, config.proppant_material);
  if (!o.pack_materials.empty()) {
    s.pack_proppant = dem::find_material(dem::load_materials(o.pack_materials), config.proppant_material);
  }
  const std::string mesh = o.mesh.empty() ? config.mesh : o.mesh;
  const std::string grain = o.grain_size.empty() ? config.grain_size : o.grain_size;
  if (!mesh.empty()) {  // DEM grain sizes from the catalogue under the reading (model/mesh.hpp)
    // Each message names the key (or option) that carried the bad value.
    const auto named = [&path](const std::string& key, const auto& f) {
      try {
        return f();
      } catch (const std::invalid_argument& e) {
        throw UserError{fmt::format("{}: {}: {}", path, key, e.what())};
      }
    };
    const auto g = named(o.grain_size.empty() ? "proppant.grain_size" : "--grain-size",
                         [&] { return model::grain_size_from_name(grain.empty() ? "paper-radius" : grain); });
    const auto d = named(o.mesh.empty() ? "proppant.mesh" : "--mesh",
                         [&] { return model::dem_grain_diameters(model::proppant_mesh(mesh), g); });
    s.r_min = 0.5 * d.d_min_m;
    s.r_max = 0.5 * d.d_max_m;
  }
  if (config.r_min) s.r_min = *config.r_min;
  if (config.r_max) s.r_max = *config.r_max;
  if (o.concentration > 0.0) s.concentration = o.concentration;
  s.porosity_stresses = dem::porosity_milestones(config.porosity_every_MPa, s.max_stress);
  s.strain_rate *= o.rate_factor;
  if (o.threads >= 0) s.threads = o.threads;
  try {
    dem::validate(s);
  } catch (const std::invalid_argument& e) {
    throw UserError{fmt::format("{}: {}", path, e.what())};
  }
  return out;
}

namespace {

struct PillarOptions : PillarOverrides {
  std::string config;
  std::string out;
  bool quiet = false;
  bool vtk = false;
  bool profile_csv = false;  ///< grains and failed bonds per porosity state (dem_profile.hpp)
};

void run_dem_pillar(const PillarOptions& o) {
  const dem::PillarSpec s = read_pillar_config(o.config, o).spec;
  fmt::print(
      "pillar: r = {:.4g} mm, h0 = {:.4g} mm, radii {:.4g}-{:.4g} mm, c = {} kg/m2 (solid fraction {:.3f}), "
      "seed {}\n",
      mm(s.pillar_radius), mm(s.pillar_height), mm(s.r_min), mm(s.r_max), s.concentration,
      s.concentration / (s.proppant.density * s.pillar_height), s.seed);
  std::fflush(stdout);
  if ((o.vtk || o.profile_csv) && o.out.empty())
    throw UserError{"--vtk and --profile-csv need --out DIR (the snapshots are written there)"};
  if (o.vtk || o.profile_csv) std::filesystem::create_directories(o.out);
  std::size_t snapshot = 0;
  const auto progress = [&](const dem::PillarProgress& p) {
    if (p.state == nullptr) return;
    if (o.profile_csv) write_profile_csv(*p.world, o.out, snapshot);
    if (o.vtk) write_vtk_snapshot(*p.world, o.out, snapshot);
    ++snapshot;
    if (o.quiet) return;
    const auto& st = *p.state;
    fmt::print(
        "  stress {:7.2f} MPa strain {:6.4f} porosity {:6.4f} (lens {:7.4f}) height {:6.3f} mm radius "
        "{:6.3f} mm "
        "failures {} tensile {} shear, max bond sigma {:.3g} tau {:.3g} MPa\n",
        mpa(st.stress), st.strain, st.porosity, st.porosity_lens, mm(st.height), mm(st.mean_radius),
        st.tensile_failures, st.shear_failures, mpa(st.max_bond_sigma), mpa(st.max_bond_tau));
    std::fflush(stdout);
  };
  const dem::PillarResult r = dem::run_pillar(s, progress);
  const auto& last = r.curve.back();
  fmt::print(
      "pack: solid fraction {:.4f} (target {:.4f}), converged {}, max overlap {:.4f} r_mean; {} particles, "
      "{} "
      "bonds (coordination {:.2f})\n",
      r.pack_solid_fraction, r.target_solid_fraction, r.pack_converged ? "yes" : "no", r.pack_max_overlap,
      r.particles, r.bonds, r.bond_coordination);
  fmt::print(
      "end: stress {:.2f} MPa at strain {:.4f} ({}), failures {} tensile {} shear; first failure at {:.2f} "
      "MPa\n",
      mpa(last.stress), last.strain, r.reached_max_stress ? "max stress reached" : "max strain reached",
      last.tensile_failures, last.shear_failures,
      r.first_failure_index < r.curve.size() ? mpa(r.curve[r.first_failure_index].stress) : -1.0);
  fmt::print("cost: dt {:.3e} s (density scaling max {:.3g}), {} steps, setup {:.1f} s, total {:.1f} s\n",
             r.timestep, r.max_density_scale, r.steps, r.setup_seconds, r.wall_seconds);
  if (o.out.empty()) return;
  const std::filesystem::path dir = o.out;
  std::filesystem::create_directories(dir);
  {
    auto f = fmt::output_file((dir / "curve.csv").string());
    f.print("step,strain,stress_MPa,bottom_stress_MPa,tensile_failures,shear_failures,unbalanced_ratio\n");
    for (const auto& c : r.curve) {
      f.print("{},{},{},{},{},{},{}\n", c.step, c.strain, mpa(c.stress), mpa(c.bottom_stress),
              c.tensile_failures, c.shear_failures, c.unbalanced_ratio);
    }
  }
  {
    auto f = fmt::output_file((dir / "states.csv").string());
    f.print(
        "target_stress_MPa,stress_MPa,strain,porosity,porosity_stddev,porosity_lens,measurement_radius_mm,"
        "height_mm,"
        "mean_radius_mm,tensile_failures,shear_failures,max_bond_sigma_MPa,max_bond_tau_MPa\n");
    for (const auto& st : r.states) {
      f.print("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", mpa(st.target_stress), mpa(st.stress), st.strain,
              st.porosity, st.porosity_stddev, st.porosity_lens, mm(st.measurement_radius), mm(st.height),
              mm(st.mean_radius), st.tensile_failures, st.shear_failures, mpa(st.max_bond_sigma),
              mpa(st.max_bond_tau));
    }
  }
  // pillar.json (json/document.hpp); schema 1 = 2026-12-17, the first versioned form.
  using json::number;
  nlohmann::ordered_json doc = json::document(1);
  doc["radius_min_mm"] = number(mm(s.r_min));
  doc["radius_max_mm"] = number(mm(s.r_max));
  doc["concentration_kg_m2"] = number(s.concentration);
  put_pack(doc, r.target_solid_fraction, r.pack_solid_fraction, r.pack_converged);
  doc["particles"] = r.particles;
  doc["bonds"] = r.bonds;
  doc["bond_coordination"] = number(r.bond_coordination);
  doc["strain_rate_per_s"] = number(s.strain_rate);
  put_timestep(doc, r.timestep, r.max_density_scale);
  doc["final_stress_MPa"] = number(mpa(last.stress));
  doc["final_strain"] = number(last.strain);
  doc["tensile_failures"] = last.tensile_failures;
  doc["shear_failures"] = last.shear_failures;
  doc["first_failure_stress_MPa"] = r.first_failure_index < r.curve.size()
                                        ? number(mpa(r.curve[r.first_failure_index].stress))
                                        : nlohmann::ordered_json(nullptr);
  doc["final_porosity"] = number(r.states.back().porosity);
  doc["initial_porosity"] = number(r.states.front().porosity);
  doc["final_max_bond_sigma_MPa"] = number(mpa(r.states.back().max_bond_sigma));
  doc["final_max_bond_tau_MPa"] = number(mpa(r.states.back().max_bond_tau));
  doc["steps"] = r.steps;
  doc["wall_seconds"] = number(r.wall_seconds);
  write_json_file(dir / "pillar.json", doc);
  fmt::print("wrote {}/curve.csv, states.csv, pillar.json\n", dir.string());
}

}  // namespace

void setup_dem_pillar(CLI::App& dem) {
  auto opt = std::make_shared<PillarOptions>();
  CLI::App* sub = dem.add_subcommand(
      "pillar", "Unconfined compression of a bonded proppant pillar (stress-strain, porosity)");
  sub->add_option("config", opt->config, "TOML config (see data/dem/pillar-ci.toml)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", opt->out, "Directory for curve.csv, states.csv, pillar.json");
  sub->add_option("--mesh", opt->mesh, "Override the mesh: 40/70, 30/50 or 20/40");
  sub->add_option("--grain-size", opt->grain_size,
                  "DEM grain size of the mesh: paper-radius (default; Table 2's numbers as radii) or "
                  "sieve-diameter");
  sub->add_option("--concentration", opt->concentration, "Override the areal concentration [kg/m2]")
      ->check(CLI::Range(1e-3, 1e3));
  sub->add_option("--rate-factor", opt->rate_factor, "Multiply the config's strain rate")
      ->check(CLI::Range(1e-6, 1e6));
  sub->add_option("--threads", opt->threads, "OpenMP threads (overrides the config)")
      ->check(CLI::Range(0, 256));
  sub->add_option("--pack-materials", opt->pack_materials,
                  "Build the pack with this material file's proppant (the pack of dem calibrate-proppant, "
                  "which packs with its start material), load with the config's")
      ->check(CLI::ExistingFile);
  sub->add_flag("--quiet", opt->quiet, "Only the summary");
  sub->add_flag("--vtk", opt->vtk,
                "Also write particle/bond VTK snapshots at every porosity state into --out");
  sub->add_flag(
      "--profile-csv", opt->profile_csv,
      "Also write grains_NNN.csv and failed_bonds_NNN.csv at every porosity state (dem profile-figure)");
  sub->footer("Example:\n  chanfrac dem pillar data/dem/pillar-ci.toml --out /tmp/pillar");
  sub->callback([opt]() { run_dem_pillar(*opt); });
}

}  // namespace chanfrac::cli
