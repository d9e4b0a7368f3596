// `chanfrac dem triaxial CONFIG` and `chanfrac dem calibrate-rock [CONFIG] --target-E-GPa E`: the rock
// triaxial / unconfined compression test (dem_engine/scenario_triaxial.hpp) and the calibration of the
// rock contact modulus E_c to a target Young's modulus, written as a material file.
// Config keys: data/dem/triaxial-ci.toml documents them.
#include <fmt/core.h>
#include <fmt/os.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "campaign/cell_config.hpp"
#include "commands.hpp"
#include "dem_engine/material_file.hpp"
#include "dem_engine/scenario_triaxial.hpp"
#include "dem_output.hpp"
#include "json/document.hpp"
#include "text/utc_time.hpp"

namespace chanfrac::cli {
namespace {

struct LoadedTriaxial {
  dem::TriaxialSpec spec;
  std::vector<dem::Material> materials;  ///< the whole material set (copied into calibrated files)
  std::string material_path;
  std::string rock_name;
};

LoadedTriaxial read_triaxial_config(const std::string& path) {
  LoadedTriaxial out;
  dem::TriaxialConfig config;
  try {
    config = campaign::load_triaxial_config(path);
  } catch (const std::invalid_argument& e) {
    throw UserError{e.what()};
  }
  out.spec = config.spec;
  out.material_path = config.materials;
  out.materials = dem::load_materials(out.material_path);
  out.rock_name = config.rock_material;
  out.spec.rock = dem::find_material(out.materials, out.rock_name);
  try {
    dem::validate(out.spec);
  } catch (const std::invalid_argument& e) {
    throw UserError{fmt::format("{}: {}", path, e.what())};
  }
  return out;
}

void write_curve(const std::filesystem::path& file, const dem::TriaxialResult& r) {
  auto f = fmt::output_file(file.string());
  f.print(
      "step,axial_strain,axial_strain_platen,radial_strain,axial_stress_MPa,lateral_stress_MPa,deviator_MPa,"
      "tensile_failures,shear_failures,unbalanced_ratio\n");
  for (const auto& s : r.curve) {
    f.print("{},{},{},{},{},{},{},{},{},{}\n", s.step, s.axial_strain, s.axial_strain_platen, s.radial_strain,
            mpa(s.axial_stress), mpa(s.lateral_stress), mpa(s.deviator), s.tensile_failures, s.shear_failures,
            s.unbalanced_ratio);
  }
}

/// The fields of one triaxial run (triaxial.json, and each iterate of calibration.json).
nlohmann::ordered_json result_json(const dem::TriaxialSpec& s, const dem::TriaxialResult& r) {
  using json::number;
  nlohmann::ordered_json o = nlohmann::ordered_json::object();
  o["particle_radius_mm"] = number(s.particle_radius * 1e3);
  o["diameter_mm"] = number(s.diameter * 1e3);
  o["height_mm"] = number(s.height * 1e3);
  o["confining_MPa"] = number(mpa(s.confining_stress));
  o["strain_rate_per_s"] = number(s.strain_rate);
  o["strain_per_step"] = number(r.strain_per_step);
  o["particles"] = r.particles;
  o["bonds"] = r.bonds;
  o["bond_coordination"] = number(r.coordination);
  o["contact_modulus_GPa"] = number(gpa(r.contact_modulus));
  o["bond_modulus_GPa"] = number(gpa(r.bond_modulus));
  o["timestep_s"] = number(r.timestep);
  o["consolidated"] = r.consolidated;
  o["young_modulus_GPa"] = number(gpa(r.young_modulus));
  o["young_modulus_platen_GPa"] = number(gpa(r.young_modulus_platen));
  o["E_per_Ec"] = number(r.young_modulus / r.contact_modulus);
  o["poisson_ratio"] = number(r.poisson_ratio);
  o["fit_points"] = r.fit_points;
  o["peak_deviator_MPa"] = number(mpa(r.peak_deviator));
  o["peak_axial_stress_MPa"] = number(mpa(r.peak_axial_stress));
  o["peak_strain"] = number(r.peak_strain);
  o["peak_reached"] = r.peak_reached;
  o["steps"] = r.steps;
  o["wall_seconds"] = number(r.wall_seconds);
  return o;
}

void print_summary(const dem::TriaxialSpec& s, const dem::TriaxialResult& r) {
  fmt::print("sample: R = {} mm, D = {} mm, H = {} mm: {} particles, {} bonds (coordination {:.2f})\n",
             s.particle_radius * 1e3, s.diameter * 1e3, s.height * 1e3, r.particles, r.bonds, r.coordination);
  fmt::print(
      "E_c = {:.4g} GPa (bond {:.4g} GPa), sigma3 = {} MPa, strain rate {} /s = {:.3e} per step (dt {:.3e} "
      "s)\n",
      gpa(r.contact_modulus), gpa(r.bond_modulus), mpa(s.confining_stress), s.strain_rate, r.strain_per_step,
      r.timestep);
  fmt::print("E = {:.4g} GPa (E/E_c = {:.4f}; platen strain: {:.4g} GPa), nu = {:.4f}, fit points {}\n",
             gpa(r.young_modulus), r.young_modulus / r.contact_modulus, gpa(r.young_modulus_platen),
             r.poisson_ratio, r.fit_points);
  fmt::print(
      "peak: deviator {:.4g} MPa, axial stress {:.4g} MPa at strain {:.5f} ({}); bond failures {} tensile, "
      "{} shear\n",
      mpa(r.peak_deviator), mpa(r.peak_axial_stress), r.peak_strain,
      r.peak_reached ? "post-peak reached" : "max strain reached before the post-peak drop",
      r.curve.empty() ? 0 : r.curve.back().tensile_failures,
      r.curve.empty() ? 0 : r.curve.back().shear_failures);
  fmt::print("cost: {} steps, {:.1f} s\n", r.steps, r.wall_seconds);
  std::fflush(stdout);
}

// ---- dem triaxial -------------------------------------------------------------------------------

struct TriaxialOptions {
  std::string config;
  std::string out;
  int threads = -1;
  double rate_factor = 1.0;
  double contact_modulus_gpa = 0.0;
  bool quiet = false;
};

void run_dem_triaxial(const TriaxialOptions& o) {
  LoadedTriaxial cfg = read_triaxial_config(o.config);
  dem::TriaxialSpec& s = cfg.spec;
  if (o.threads >= 0) s.threads = o.threads;
  s.strain_rate *= o.rate_factor;
  if (o.contact_modulus_gpa > 0.0) s.contact_modulus = o.contact_modulus_gpa * 1e9;
  std::size_t shown = 0;
  const auto progress = [&](const dem::TriaxialProgress& p) {
    if (o.quiet) return;
    if (p.sample == nullptr) {
      fmt::print("sample ready ({} particles); curve every 20th point: strain, q MPa, failures\n",
                 p.particles);
    } else if (shown++ % 20 == 0) {
      fmt::print("  {:9.6f} {:9.3f} {:6d} {:6d}\n", p.sample->axial_strain, mpa(p.sample->deviator),
                 p.sample->tensile_failures, p.sample->shear_failures);
    }
    std::fflush(stdout);
  };
  const dem::TriaxialResult r = dem::run_triaxial(s, progress);
  print_summary(s, r);
  if (!o.out.empty()) {
    const std::filesystem::path dir = o.out;
    std::filesystem::create_directories(dir);
    write_curve(dir / "curve.csv", r);
    // triaxial.json (json/document.hpp); schema 1 = 2026-12-17, the first versioned form.
    nlohmann::ordered_json doc = json::document(1);
    doc.update(result_json(s, r));
    write_json_file(dir / "triaxial.json", doc);
    fmt::print("wrote {}/curve.csv, triaxial.json\n", dir.string());
  }
}

// ---- dem calibrate-rock -------------------------------------------------------------------------

struct CalibrateOptions {
  std::string config = "data/dem/triaxial-calibrate.toml";
  double target_gpa = 0.0;
  double tolerance = 0.02;
  std::string material_out;
  std::string out;
  int threads = -1;
};

void run_dem_calibrate(const CalibrateOptions& o) {
  LoadedTriaxial cfg = read_triaxial_config(o.config);
  if (o.threads >= 0) cfg.spec.threads = o.threads;
  dem::CalibrationSpec cs;
  cs.test = cfg.spec;
  cs.target_modulus = o.target_gpa * 1e9;
  cs.tolerance = o.tolerance;
  const double ec0 =
      cfg.spec.contact_modulus > 0.0 ? cfg.spec.contact_modulus : cfg.spec.rock.contact_modulus;
  fmt::print("calibrate-rock: target E = {} GPa within {:.1f} %, start E_c = {:.4g} GPa, test {}\n",
             o.target_gpa, 100.0 * o.tolerance, gpa(ec0), o.config);
  std::fflush(stdout);
  int k = 0;
  const auto progress = [&](const dem::CalibrationIterate& it) {
    const auto& r = it.result;
    fmt::print(
        "  iterate {}: E_c = {:.5g} GPa -> E = {:.5g} GPa (E/E_c {:.4f}), nu {:.4f}, peak {:.4g} MPa, {} "
        "steps, "
        "{:.1f} s\n",
        k++, gpa(it.contact_modulus), gpa(r.young_modulus), r.young_modulus / it.contact_modulus,
        r.poisson_ratio, mpa(r.peak_axial_stress), r.steps, r.wall_seconds);
    std::fflush(stdout);
  };
  const auto t0 = std::chrono::steady_clock::now();
  const dem::CalibrationResult res = dem::calibrate_rock(cs, progress);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print(
      "{}: E_c = {:.5g} GPa, bond modulus {:.5g} GPa -> E = {:.5g} GPa ({:+.2f} % of target), nu = {:.4f}, "
      "peak {:.4g} MPa; {} iterates, {:.1f} s\n",
      res.converged ? "converged" : "NOT converged (closest iterate kept)", gpa(res.contact_modulus),
      gpa(res.bond_modulus), gpa(res.young_modulus), 100.0 * (res.young_modulus / cs.target_modulus - 1.0),
      res.poisson_ratio, mpa(res.peak_axial_stress), res.iterates.size(), secs);
  std::vector<dem::Material> set = cfg.materials;
  for (dem::Material& m : set) {
    if (m.name == cfg.rock_name) {
      m.contact_modulus = res.contact_modulus;
      m.bond_modulus = res.bond_modulus;
    }
  }
  const dem::TriaxialSpec& t = cfg.spec;
  const std::string header = fmt::format(
      "# Calibrated by `chanfrac dem calibrate-rock {} --target-E-GPa {} --tolerance {}` on {}\n"
      "# from {} (material [{}]): only contact_modulus and bond_modulus of [{}] changed (same factor).\n"
      "# Test: BCC cylinder R = {} mm, D = {} mm, H = {} mm, sigma3 = {} MPa, strain rate {} /s, E fit over\n"
      "# {}-{} % of the peak deviator against the gauge (particle-fit) axial strain.\n"
      "# Result: E = {:.5g} GPa ({:+.2f} % of the target), E/E_c = {:.4f}, nu = {:.4f}, peak axial stress "
      "{:.4g} MPa,\n"
      "# {} iterates, {}.\n"
      "# promise: young_modulus_GPa = {:.6g}\n"
      "# promise: poisson_ratio = {:.6g}\n"
      "# promise: test_config = {}\n",
      o.config, o.target_gpa, o.tolerance, text::utc_now(), cfg.material_path, cfg.rock_name, cfg.rock_name,
      t.particle_radius * 1e3, t.diameter * 1e3, t.height * 1e3, mpa(t.confining_stress), t.strain_rate,
      100.0 * t.e_window_lo, 100.0 * t.e_window_hi, gpa(res.young_modulus),
      100.0 * (res.young_modulus / cs.target_modulus - 1.0), res.modulus_per_contact_modulus,
      res.poisson_ratio, mpa(res.peak_axial_stress), res.iterates.size(),
      res.converged ? "converged" : "NOT converged", gpa(res.young_modulus), res.poisson_ratio, o.config);
  const std::string mat_out =
      o.material_out.empty() ? fmt::format("calibrated-E{}.mat", o.target_gpa) : o.material_out;
  dem::save_materials(mat_out, set, header);
  fmt::print("wrote {}\n", mat_out);
  if (!o.out.empty()) {
    const std::filesystem::path dir = o.out;
    std::filesystem::create_directories(dir);
    // calibration.json (json/document.hpp); schema 1 = 2026-12-17, the first versioned form.
    nlohmann::ordered_json doc = json::document(1);
    doc["target_E_GPa"] = json::number(o.target_gpa);
    doc["tolerance"] = json::number(o.tolerance);
    doc["converged"] = res.converged;
    doc["iterates"] = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < res.iterates.size(); ++i) {
      doc["iterates"].push_back(result_json(t, res.iterates[i].result));
      write_curve(dir / fmt::format("curve_{}.csv", i), res.iterates[i].result);
    }
    write_json_file(dir / "calibration.json", doc);
    fmt::print("wrote {}/calibration.json, curve_*.csv\n", dir.string());
  }
  if (!res.converged)
    throw UserError{"calibrate-rock did not reach the tolerance (see the iterates above)", 1};
}

}  // namespace

void setup_dem_triaxial(CLI::App& dem) {
  {
    auto opt = std::make_shared<TriaxialOptions>();
    CLI::App* sub =
        dem.add_subcommand("triaxial", "Rock triaxial / unconfined compression test (E, nu, peak)");
    sub->add_option("config", opt->config, "TOML config (see data/dem/triaxial-ci.toml)")
        ->required()
        ->check(CLI::ExistingFile);
    sub->add_option("--out", opt->out, "Directory for curve.csv and triaxial.json");
    sub->add_option("--threads", opt->threads, "OpenMP threads (overrides the config)")
        ->check(CLI::Range(0, 256));
    sub->add_option("--rate-factor", opt->rate_factor,
                    "Multiply the config's strain rate (0.5 = the halving check)")
        ->check(CLI::Range(1e-6, 1e6));
    sub->add_option("--contact-modulus-GPa", opt->contact_modulus_gpa,
                    "Override E_c (bond modulus scaled alike)")
        ->check(CLI::Range(1e-6, 1e4));
    sub->add_flag("--quiet", opt->quiet, "Only the summary");
    sub->footer("Example:\n  chanfrac dem triaxial data/dem/triaxial-ci.toml --out /tmp/triaxial");
    sub->callback([opt]() { run_dem_triaxial(*opt); });
  }
  {
    auto opt = std::make_shared<CalibrateOptions>();
    CLI::App* sub = dem.add_subcommand("calibrate-rock",
                                       "Find the rock E_c that gives a target E; write a material file");
    sub->add_option("config", opt->config, "Triaxial TOML config (default data/dem/triaxial-calibrate.toml)")
        ->check(CLI::ExistingFile);
    sub->add_option("--target-E-GPa", opt->target_gpa, "Target Young's modulus [GPa]")
        ->required()
        ->check(CLI::Range(1e-3, 1e4));
    sub->add_option("--tolerance", opt->tolerance, "Relative tolerance on E (default 0.02)")
        ->check(CLI::Range(1e-4, 0.5));
    sub->add_option("--material-out", opt->material_out,
                    "Material file to write (default calibrated-E<target>.mat)");
    sub->add_option("--out", opt->out, "Directory for calibration.json and the curves of every iterate");
    sub->add_option("--threads", opt->threads, "OpenMP threads (overrides the config)")
        ->check(CLI::Range(0, 256));
    sub->footer("Example:\n  chanfrac dem calibrate-rock --target-E-GPa 32 --material-out rock-32GPa.mat");
    sub->callback([opt]() { run_dem_calibrate(*opt); });
  }
}

}  // namespace chanfrac::cli
