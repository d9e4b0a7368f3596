// `chanfrac dem cell CONFIG [--out DIR] [--vtk] [--threads N]`: one channel-cell DEM run (paper Fig. 3,
// dem_engine/scenario_channel_cell.hpp) from a TOML config (campaign/cell_config.hpp reads it;
// data/dem/cell-ci.toml documents the keys). Prints the cell, its cost and one line per stress stage; --out
// writes stages.csv, profile.csv and cell.json; --vtk also writes particle and bond snapshots per stage
// (ParaView) into DIR, and with the half-space rock the deformed faces (faces_NNN.vtk: u and pressure on
// a surface mesh).
#include <fmt/core.h>
#include <fmt/os.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "campaign/cell_config.hpp"
#include "commands.hpp"
#include "dem_engine/resource_estimate.hpp"
#include "dem_engine/scenario_channel_cell.hpp"
#include "dem_engine/vtk.hpp"
#include "dem_output.hpp"
#include "dem_profile.hpp"
#include "json/document.hpp"

namespace chanfrac::cli {
namespace {

struct DemCellOptions {
  std::string config;
  std::string out;
  bool vtk = false;
  bool profile_csv = false;  ///< grains and failed bonds per stage (dem_profile.hpp)
  int threads = -1;          ///< -1 = from the config
  double max_memory_GB = dem::ResourceLimits{}.max_memory_bytes / (1ULL << 30);
};

dem::ChannelCellSpec read_config(const std::string& path) {
  try {
    return campaign::load_cell_config(path);
  } catch (const std::invalid_argument& e) {
    throw UserError{e.what()};
  }
}

void print_stage(const dem::ChannelCellStage& st) {
  fmt::print(
      "{:8.2f} {:8.3f} {:8.3f} {:8.4f} {:8.4f} {:8.4f} {:8.4f} {:7.4f} {:6d} {:6d} {:9.2e} {:8d} {:>4} "
      "{:7.1f}\n",
      mpa(st.target_stress), mpa(st.platen_stress), mpa(st.bottom_platen_stress), st.porosity,
      mm(st.channel_aperture), mm(st.pillar_aperture), mm(st.pillar_height), mm(st.pillar_radius),
      st.tensile_failures, st.shear_failures, st.unbalanced_ratio, st.steps, st.converged ? "yes" : "no",
      st.wall_seconds);
  std::fflush(stdout);
}

void write_outputs(const std::filesystem::path& dir, const dem::ChannelCellSpec& s,
                   const dem::ChannelCellResult& r) {
  {
    auto f = fmt::output_file((dir / "stages.csv").string());
    f.print(
        "stage,target_stress_MPa,platen_stress_MPa,bottom_platen_stress_MPa,porosity,porosity_stddev,"
        "porosity_lens,"
        "measurement_radius_mm,channel_aperture_mm,pillar_aperture_mm,pillar_height_mm,pillar_radius_mm,"
        "tensile_failures,shear_failures,rock_tensile_failures,rock_shear_failures,unbalanced_ratio,steps,"
        "converged,"
        "wall_seconds,face_residual_mm,overlap_p99\n");
    const auto row = [&f](std::size_t k, const dem::ChannelCellStage& st) {
      f.print("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", k, mpa(st.target_stress),
              mpa(st.platen_stress), mpa(st.bottom_platen_stress), st.porosity, st.porosity_stddev,
              st.porosity_lens, mm(st.measurement_radius), mm(st.channel_aperture), mm(st.pillar_aperture),
              mm(st.pillar_height), mm(st.pillar_radius), st.tensile_failures, st.shear_failures,
              st.rock_tensile_failures, st.rock_shear_failures, st.unbalanced_ratio, st.steps,
              st.converged ? 1 : 0, st.wall_seconds, mm(st.face_residual), st.overlap_p99);
    };
    row(0, r.initial);
    for (std::size_t k = 0; k < r.stages.size(); ++k) row(k + 1, r.stages[k]);
  }
  {
    auto f = fmt::output_file((dir / "profile.csv").string());
    f.print("stage,target_stress_MPa,distance_mm,gap_mm,samples\n");
    const auto rows = [&f](std::size_t k, const dem::ChannelCellStage& st) {
      for (const auto& p : st.profile) {
        f.print("{},{},{},{},{}\n", k, mpa(st.target_stress), mm(p.distance), mm(p.gap), p.samples);
      }
    };
    rows(0, r.initial);
    for (std::size_t k = 0; k < r.stages.size(); ++k) rows(k + 1, r.stages[k]);
  }
  // cell.json (json/document.hpp); schema 1 = 2026-12-17, the first versioned form.
  nlohmann::ordered_json doc = json::document(1);
  using json::number;
  doc["tau_nominal"] = number(s.tau);
  doc["tau_actual"] = number(r.tau_actual);
  doc["cell_side_mm"] = number(mm(r.cell_side));
  doc["geometry"] = s.geometry == dem::CellGeometry::kFixedSide ? "fixed-side" : "fixed-radius";
  doc["pillar_radius_mm"] = number(mm(r.pillar_radius));
  doc["pillar_height_mm"] = number(mm(s.pillar_height));
  doc["layout"] = s.layout == dem::CellLayout::kUniform ? "uniform" : "pillar";
  doc["initial_gap_mm"] = number(mm(r.initial_gap));
  doc["areal_mass_kg_m2"] = number(r.areal_mass);
  doc["rock_radius_mm"] = number(mm(r.rock_radius));
  doc["plate_layers"] = s.plate_layers;
  const bool hs = s.rock_model == dem::RockModel::kHalfSpace;
  doc["rock_model"] = hs ? "half-space" : "bonded-particles";
  if (hs) {
    doc["rock_modulus_GPa"] = number(s.half_space.modulus * 1e-9);
    doc["rock_poisson_ratio"] = number(s.half_space.poisson);
    doc["face_grid"] = s.half_space.grid;
    doc["face_update_interval"] = s.half_space.update_interval;
    doc["face_relaxation"] = number(s.half_space.relaxation);
  }
  doc["plate_thickness_mm"] = number(mm(r.plate_thickness));
  doc["rock_contact_modulus_GPa"] = number(r.rock_contact_modulus * 1e-9);
  doc["rock_bond_modulus_GPa"] = number(r.rock_bond_modulus * 1e-9);
  put_pack(doc, r.target_solid_fraction, r.pack_solid_fraction, r.pack_converged);
  doc["rock_particles"] = r.rock_particles;
  doc["proppant_particles"] = r.proppant_particles;
  doc["initial_bonds"] = r.initial_bonds;
  doc["rock_bonds"] = r.rock_bonds;
  put_timestep(doc, r.timestep, r.max_density_scale);
  doc["platen_speed_limit_m_s"] = number(r.platen_speed_limit);
  doc["density_scaling"] = s.density_scaling;
  doc["damping"] = number(s.damping);
  doc["seed"] = s.seed;
  doc["total_steps"] = r.total_steps;
  doc["setup_seconds"] = number(r.setup_seconds);
  doc["wall_seconds"] = number(r.wall_seconds);
  write_json_file(dir / "cell.json", doc);
}

void run_dem_cell(const DemCellOptions& o) {
  dem::ChannelCellSpec spec = read_config(o.config);
  if (o.threads >= 0) spec.threads = o.threads;
  std::filesystem::path dir;
  if (!o.out.empty()) {
    dir = o.out;
    std::filesystem::create_directories(dir);
  } else if (o.vtk || o.profile_csv) {
    throw UserError{"--vtk and --profile-csv need --out DIR (the snapshots are written there)"};
  }
  const dem::NominalCell nominal = dem::channel_cell_nominal(spec);
  fmt::print("channel cell: tau {} (nominal), r = {} mm, l = {} mm ({}), h0 = {} mm, seed {}\n", spec.tau,
             mm(nominal.pillar_radius), mm(nominal.side),
             spec.geometry == dem::CellGeometry::kFixedSide ? "fixed side" : "fixed radius",
             mm(spec.pillar_height), spec.seed);
  std::size_t snapshot = 0;
  const auto progress = [&](const dem::ChannelCellProgress& p) {
    if (!p.stage_done) return;
    if (p.done_stage->target_stress == 0.0) {
      fmt::print("setup done: {} particles; stages (stress MPa, porosity, apertures mm):\n", p.particles);
      fmt::print("{:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>7} {:>6} {:>6} {:>9} {:>8} {:>4} {:>7}\n",
                 "target", "top", "bottom", "poros", "w_f", "w_pill", "h_pill", "r_pill", "tens", "shear",
                 "unbal", "steps", "conv", "sec");
    }
    print_stage(*p.done_stage);
    if (o.profile_csv) write_profile_csv(*p.world, dir, snapshot);
    if (o.vtk) {
      write_vtk_snapshot(*p.world, dir, snapshot);
      if (p.faces != nullptr) {
        dem::write_vtk_faces(*p.faces, (dir / fmt::format("faces_{:03d}.vtk", snapshot)).string());
      }
    }
    ++snapshot;
  };
  dem::check_resources(spec, {.max_memory_bytes = o.max_memory_GB * (1ULL << 30)}, "--max-memory-GB");
  const dem::ChannelCellResult r = dem::run_channel_cell(spec, progress);
  if (spec.layout == dem::CellLayout::kUniform) {
    fmt::print(
        "uniform layer (conventional reference): {:.4f} kg/m2 over the cell, {:.4f} mm high at pack time\n",
        r.areal_mass, mm(r.initial_gap));
  }
  fmt::print("cell side l = {:.4f} mm (lattice a = {:.4f} mm, rock R = {:.4f} mm{}), tau actual = {:.4f}\n",
             mm(r.cell_side), mm(r.lattice_constant), mm(r.rock_radius),
             spec.fit_rock_to_cell ? ", fitted to l" : "", r.tau_actual);
  if (spec.rock_model == dem::RockModel::kHalfSpace) {
    fmt::print(
        "rock: elastic half-space, E = {} GPa, nu = {}, faces {} x {} (h = {:.4f} mm), update every {} "
        "steps\n",
        spec.half_space.modulus * 1e-9, spec.half_space.poisson, spec.half_space.grid, spec.half_space.grid,
        mm(r.cell_side) / static_cast<double>(spec.half_space.grid), spec.half_space.update_interval);
  }
  fmt::print(
      "particles: {} rock ({} layers, plate {:.3f} mm), {} proppant; bonds: {} rock, {} proppant "
      "(coordination {:.2f})\n",
      r.rock_particles, spec.rock_model == dem::RockModel::kHalfSpace ? 0 : spec.plate_layers,
      mm(r.plate_thickness), r.proppant_particles, r.rock_bonds, r.initial_bonds, r.bond_coordination);
  fmt::print("pack: solid fraction {:.4f} (target {:.4f}), {} steps, converged {}\n", r.pack_solid_fraction,
             r.target_solid_fraction, r.pack_steps, r.pack_converged ? "yes" : "no");
  fmt::print("time step {:.3e} s, density scaling {} (max factor {:.3g}), damping {}\n", r.timestep,
             spec.density_scaling ? "on" : "off", r.max_density_scale, spec.damping);
  fmt::print("cost: setup {:.2f} s, total {:.2f} s, {} steps\n", r.setup_seconds, r.wall_seconds,
             r.total_steps);
  if (!o.out.empty()) {
    write_outputs(dir, spec, r);
    fmt::print("wrote {}/stages.csv, profile.csv, cell.json\n", dir.string());
  }
}

}  // namespace

void setup_dem_cell(CLI::App& dem) {
  auto opt = std::make_shared<DemCellOptions>();
  CLI::App* sub =
      dem.add_subcommand("cell", "Run one channel-cell DEM simulation (pillar between rock plates)");
  sub->add_option("config", opt->config, "TOML config (see data/dem/cell-ci.toml)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", opt->out, "Directory for stages.csv, profile.csv, cell.json (and VTK)");
  sub->add_flag("--vtk", opt->vtk, "Also write particle/bond VTK snapshots per stage into --out");
  sub->add_flag(
      "--profile-csv", opt->profile_csv,
      "Also write grains_NNN.csv and failed_bonds_NNN.csv per stage into --out (dem profile-figure)");
  sub->add_option("--threads", opt->threads,
                  "OpenMP threads (overrides the config; results do not depend on it)")
      ->check(CLI::Range(0, 256));
  sub->add_option("--max-memory-GB", opt->max_memory_GB,
                  "Refuse a cell whose estimated memory exceeds this (dem_engine/resource_estimate.hpp)")
      ->check(CLI::PositiveNumber);
  sub->footer("Example:\n  chanfrac dem cell data/dem/cell-ci.toml --out /tmp/cell --threads 2");
  sub->callback([opt]() { run_dem_cell(*opt); });
}

}  // namespace chanfrac::cli
