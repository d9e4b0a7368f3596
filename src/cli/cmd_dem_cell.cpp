// `chanfrac dem cell CONFIG [--out DIR] [--vtk] [--threads N]`: one channel-cell DEM run (paper Fig. 3,
// dem_engine/scenario_channel_cell.hpp) from a TOML config (data/dem/cell-*.toml documents the keys).
// Prints the cell, its cost and one line per stress stage; --out writes stages.csv, profile.csv and
// cell.json; --vtk also writes particle and bond snapshots per stage (ParaView) into DIR.
#include <fmt/core.h>
#include <fmt/os.h>
#include <toml++/toml.h>
#include <CLI/CLI.hpp>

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

#include "cli/json.hpp"
#include "commands.hpp"
#include "dem_engine/material_file.hpp"
#include "dem_engine/resource_estimate.hpp"
#include "dem_engine/scenario_channel_cell.hpp"
#include "dem_engine/vtk.hpp"
#include "toml_reader.hpp"

namespace chanfrac::cli {
namespace {

struct DemCellOptions {
  std::string config;
  std::string out;
  bool vtk = false;
  int threads = -1;  ///< -1 = from the config
  double max_memory_GB = dem::ResourceLimits{}.max_memory_bytes / (1ULL << 30);
};

/// The shared checked reader (ranges (lo, hi]) plus the stress-stage list of the cell config.
class Config : public TomlReader {
 public:
  Config(const toml::table& root, std::string source)
      : TomlReader(root, std::move(source), TomlReader::Bounds::open_low) {}

  /// Stress stages: an array of MPa values or a table {start, step, max} [MPa]; returned in Pa.
  [[nodiscard]] std::vector<double> stages(const toml::table* t) const {
    const std::string key = "loading.stress_MPa";
    const toml::node* n = t == nullptr ? nullptr : t->get("stress_MPa");
    if (n == nullptr) throw UserError{fmt::format("{}: required key {} is missing", source(), key)};
    std::vector<double> out;
    if (n->is_array()) {
      for (const toml::node& e : *n->as_array()) {
        if (!e.is_number()) fail(e, key, "entries must be numbers");
        out.push_back(*e.value<double>() * 1e6);
      }
    } else if (n->is_table()) {
      const toml::table& r = *n->as_table();
      only_keys(r, key + ".", {"start", "step", "max"});
      const auto start = number(&r, key + ".", "start", 0.0, 1e4);
      const auto step = number(&r, key + ".", "step", 0.0, 1e4);
      const auto max = number(&r, key + ".", "max", 0.0, 1e4);
      if (!start || !step || !max) fail(*n, key, "needs start, step and max");
      for (int k = 0;; ++k) {
        const double v = *start + k * *step;
        if (v > *max * (1.0 + 1e-12)) break;
        out.push_back(v * 1e6);
      }
    } else {
      fail(*n, key, "must be an array of MPa values or a table {start, step, max}");
    }
    return out;
  }
};

dem::ChannelCellSpec read_config(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw UserError{fmt::format("{}:{}: {}", path, e.source().begin.line, e.description())};
  }
  const Config c(root, path);
  c.only_keys(root, "",
              {"seed", "threads", "materials", "rock_material", "proppant_material", "cell", "proppant",
               "rock", "loading", "pack"});
  dem::ChannelCellSpec s;
  const toml::table* top = &root;
  if (const auto v = c.whole_number(top, "", "seed", 0.0, 1.8e19)) s.seed = static_cast<std::uint64_t>(*v);
  if (const auto v = c.whole_number(top, "", "threads", 0.0, 256.0)) s.threads = static_cast<int>(*v);

  // Materials: a material file (paper Tables 1 and 2), path relative to the config file.
  const auto set = dem::load_materials(c.material_file());
  s.rock = dem::find_material(set, c.string(top, "rock_material").value_or("rock"));
  s.proppant = dem::find_material(set, c.string(top, "proppant_material").value_or("proppant"));

  const toml::table* cell = c.section("cell");
  if (cell != nullptr) c.only_keys(*cell, "cell.", {"tau", "pillar_radius_mm", "pillar_height_mm"});
  if (const auto v = c.number(cell, "cell.", "tau", 0.0, 3.67)) s.tau = *v;
  if (const auto v = c.number(cell, "cell.", "pillar_radius_mm", 0.0, 1000.0)) s.pillar_radius = *v * 1e-3;
  if (const auto v = c.number(cell, "cell.", "pillar_height_mm", 0.0, 1000.0)) s.pillar_height = *v * 1e-3;

  const toml::table* prop = c.section("proppant");
  if (prop != nullptr) {
    c.only_keys(*prop, "proppant.",
                {"radius_min_mm", "radius_max_mm", "concentration_kg_m2", "bond_gap_ratio"});
  }
  if (const auto v = c.number(prop, "proppant.", "radius_min_mm", 0.0, 100.0)) s.proppant_r_min = *v * 1e-3;
  if (const auto v = c.number(prop, "proppant.", "radius_max_mm", 0.0, 100.0)) s.proppant_r_max = *v * 1e-3;
  if (const auto v = c.number(prop, "proppant.", "concentration_kg_m2", 0.0, 1e3)) s.concentration = *v;
  if (const auto v = c.number(prop, "proppant.", "bond_gap_ratio", -1e-300, 1.0)) s.bond_gap_ratio = *v;

  const toml::table* rock = c.section("rock");
  if (rock != nullptr) {
    c.only_keys(
        *rock, "rock.",
        {"radius_mm", "plate_layers", "fit_to_cell", "contact_modulus_GPa", "modulus_GPa", "E_per_Ec"});
  }
  if (const auto v = c.number(rock, "rock.", "radius_mm", 0.0, 100.0)) s.rock_radius = *v * 1e-3;
  if (const auto v = c.whole_number(rock, "rock.", "plate_layers", 1.0, 100.0))
    s.plate_layers = static_cast<int>(*v);
  if (const auto v = c.boolean(rock, "rock.", "fit_to_cell")) s.fit_rock_to_cell = *v;
  const auto ec = c.number(rock, "rock.", "contact_modulus_GPa", 0.0, 1e4);
  const auto e = c.number(rock, "rock.", "modulus_GPa", 0.0, 1e4);
  const auto ratio = c.number(rock, "rock.", "E_per_Ec", 0.0, 1e3);
  if (ec && (e || ratio)) {
    throw UserError{
        fmt::format("{}: give either rock.contact_modulus_GPa or rock.modulus_GPa with rock.E_per_Ec", path)};
  }
  if (e.has_value() != ratio.has_value()) {
    throw UserError{
        fmt::format("{}: rock.modulus_GPa and rock.E_per_Ec go together (E_c = E / E_per_Ec)", path)};
  }
  if (ec) s.rock_contact_modulus = *ec * 1e9;
  if (e) s.rock_contact_modulus = *e * 1e9 / *ratio;

  const toml::table* load = c.section("loading");
  if (load != nullptr) {
    c.only_keys(
        *load, "loading.",
        {"stress_MPa", "servo_tolerance", "unbalanced_threshold", "max_steps_per_stage", "check_interval",
         "servo_relaxation", "platen_max_speed_m_s", "damping", "density_scaling", "timestep_safety"});
  }
  s.stages = c.stages(load);
  if (const auto v = c.number(load, "loading.", "servo_tolerance", 0.0, 0.5)) s.servo_tolerance = *v;
  if (const auto v = c.number(load, "loading.", "unbalanced_threshold", 0.0, 1.0))
    s.unbalanced_threshold = *v;
  if (const auto v = c.whole_number(load, "loading.", "max_steps_per_stage", 0.0, 1e12)) {
    s.max_steps_per_stage = static_cast<std::size_t>(*v);
  }
  if (const auto v = c.whole_number(load, "loading.", "check_interval", 0.0, 1e9))
    s.check_interval = static_cast<std::size_t>(*v);
  if (const auto v = c.number(load, "loading.", "servo_relaxation", 0.0, 1.0)) s.servo_relaxation = *v;
  if (const auto v = c.number(load, "loading.", "platen_max_speed_m_s", 0.0, 1e3)) s.platen_max_speed = *v;
  if (const auto v = c.number(load, "loading.", "damping", -1e-300, 0.99)) s.damping = *v;
  if (const auto v = c.boolean(load, "loading.", "density_scaling")) s.density_scaling = *v;
  if (const auto v = c.number(load, "loading.", "timestep_safety", 0.0, 1.0)) s.timestep_safety = *v;

  const toml::table* pack = c.section("pack");
  if (pack != nullptr) {
    c.only_keys(*pack, "pack.", {"growth_stages", "relax_ratio", "max_steps_per_stage", "max_final_steps"});
  }
  if (const auto v = c.whole_number(pack, "pack.", "growth_stages", 0.0, 1e4))
    s.pack_growth_stages = static_cast<int>(*v);
  if (const auto v = c.number(pack, "pack.", "relax_ratio", 0.0, 1.0)) s.pack_relax_ratio = *v;
  if (const auto v = c.whole_number(pack, "pack.", "max_steps_per_stage", 0.0, 1e12)) {
    s.pack_max_steps_per_stage = static_cast<std::size_t>(*v);
  }
  if (const auto v = c.whole_number(pack, "pack.", "max_final_steps", 0.0, 1e12)) {
    s.pack_max_final_steps = static_cast<std::size_t>(*v);
  }
  return s;
}

double mm(double m) { return m * 1e3; }
double mpa(double pa) { return pa * 1e-6; }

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
        "wall_seconds\n");
    const auto row = [&f](std::size_t k, const dem::ChannelCellStage& st) {
      f.print("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", k, mpa(st.target_stress),
              mpa(st.platen_stress), mpa(st.bottom_platen_stress), st.porosity, st.porosity_stddev,
              st.porosity_lens, mm(st.measurement_radius), mm(st.channel_aperture), mm(st.pillar_aperture),
              mm(st.pillar_height), mm(st.pillar_radius), st.tensile_failures, st.shear_failures,
              st.rock_tensile_failures, st.rock_shear_failures, st.unbalanced_ratio, st.steps,
              st.converged ? 1 : 0, st.wall_seconds);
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
  auto f = fmt::output_file((dir / "cell.json").string());
  f.print("{{\n");
  f.print("  \"tau_nominal\": {},\n  \"tau_actual\": {},\n  \"cell_side_mm\": {},\n", json_num(s.tau),
          json_num(r.tau_actual), json_num(mm(r.cell_side)));
  f.print("  \"pillar_radius_mm\": {},\n  \"pillar_height_mm\": {},\n", json_num(mm(s.pillar_radius)),
          json_num(mm(s.pillar_height)));
  f.print("  \"rock_radius_mm\": {},\n  \"plate_layers\": {},\n  \"plate_thickness_mm\": {},\n",
          json_num(mm(r.rock_radius)), s.plate_layers, json_num(mm(r.plate_thickness)));
  f.print("  \"rock_contact_modulus_GPa\": {},\n  \"rock_bond_modulus_GPa\": {},\n",
          json_num(r.rock_contact_modulus * 1e-9), json_num(r.rock_bond_modulus * 1e-9));
  f.print("  \"target_solid_fraction\": {},\n  \"pack_solid_fraction\": {},\n  \"pack_converged\": {},\n",
          json_num(r.target_solid_fraction), json_num(r.pack_solid_fraction),
          r.pack_converged ? "true" : "false");
  f.print(
      "  \"rock_particles\": {},\n  \"proppant_particles\": {},\n  \"initial_bonds\": {},\n  \"rock_bonds\": "
      "{},\n",
      r.rock_particles, r.proppant_particles, r.initial_bonds, r.rock_bonds);
  f.print(
      "  \"timestep_s\": {},\n  \"max_density_scale\": {},\n  \"density_scaling\": {},\n  \"damping\": {},\n",
      json_num(r.timestep), json_num(r.max_density_scale), s.density_scaling ? "true" : "false",
      json_num(s.damping));
  f.print("  \"seed\": {},\n  \"total_steps\": {},\n  \"setup_seconds\": {},\n  \"wall_seconds\": {}\n}}\n",
          s.seed, r.total_steps, json_num(r.setup_seconds), json_num(r.wall_seconds));
}

void run_dem_cell(const DemCellOptions& o) {
  dem::ChannelCellSpec spec = read_config(o.config);
  if (o.threads >= 0) spec.threads = o.threads;
  std::filesystem::path dir;
  if (!o.out.empty()) {
    dir = o.out;
    std::filesystem::create_directories(dir);
  } else if (o.vtk) {
    throw UserError{"--vtk needs --out DIR (the snapshots are written there)"};
  }
  fmt::print("channel cell: tau {} (nominal), r = {} mm, h0 = {} mm, seed {}\n", spec.tau,
             mm(spec.pillar_radius), mm(spec.pillar_height), spec.seed);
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
    if (o.vtk) {
      dem::write_vtk_particles(*p.world, (dir / fmt::format("particles_{:03d}.vtk", snapshot)).string());
      dem::write_vtk_bonds(*p.world, (dir / fmt::format("bonds_{:03d}.vtk", snapshot)).string());
    }
    ++snapshot;
  };
  dem::check_resources(spec, {.max_memory_bytes = o.max_memory_GB * (1ULL << 30)}, "--max-memory-GB");
  const dem::ChannelCellResult r = dem::run_channel_cell(spec, progress);
  fmt::print("cell side l = {:.4f} mm (lattice a = {:.4f} mm, rock R = {:.4f} mm{}), tau actual = {:.4f}\n",
             mm(r.cell_side), mm(r.lattice_constant), mm(r.rock_radius),
             spec.fit_rock_to_cell ? ", fitted to l" : "", r.tau_actual);
  fmt::print(
      "particles: {} rock ({} layers, plate {:.3f} mm), {} proppant; bonds: {} rock, {} proppant "
      "(coordination {:.2f})\n",
      r.rock_particles, spec.plate_layers, mm(r.plate_thickness), r.proppant_particles, r.rock_bonds,
      r.initial_bonds, r.bond_coordination);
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
