// `chanfrac dem calibrate-proppant [CONFIG] --curve LAB.csv`: fit the proppant's grain modulus and bond
// strength to a pillar-compression curve (src/calibration/calibrate_proppant.hpp, paper Fig. 6) and write
// the material file with them. CONFIG is a pillar config (data/dem/pillar-calibrate.toml documents it):
// the pillar of the lab test, and the start values in its material file.
#include <fmt/core.h>
#include <fmt/os.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "calibration/calibrate_proppant.hpp"
#include "calibration/pillar_curve.hpp"
#include "cmd_dem_pillar.hpp"
#include "commands.hpp"
#include "dem_engine/material_file.hpp"
#include "dem_output.hpp"
#include "json/document.hpp"
#include "text/utc_time.hpp"

namespace chanfrac::cli {
namespace {

struct CalibrateProppantOptions : PillarOverrides {
  std::string config = "data/dem/pillar-calibrate.toml";
  std::string curve;
  std::vector<double> modulus_GPa;   ///< bounds lo, hi (default start ÷ 4, × 4)
  std::vector<double> strength_MPa;  ///< bounds lo, hi (default start ÷ 10, × 4)
  double xtol = 1e-3;
  int max_evaluations = 40;
  std::string material_out = "calibrated-proppant.mat";
  std::string out;
};

calibration::ProppantFitSpec fit_spec(const CalibrateProppantOptions& o, const LoadedPillar& cfg) {
  calibration::ProppantFitSpec spec;
  spec.test = cfg.spec;
  try {
    spec.lab = calibration::load_pillar_curve(o.curve);
  } catch (const std::invalid_argument& e) {
    throw UserError{e.what()};
  }
  const double m0 = calibration::grain_modulus(cfg.spec.proppant);
  const double s0 = cfg.spec.proppant.bond_tensile_strength;
  spec.modulus_lo = o.modulus_GPa.empty() ? m0 / 4.0 : o.modulus_GPa[0] * 1e9;
  spec.modulus_hi = o.modulus_GPa.empty() ? m0 * 4.0 : o.modulus_GPa[1] * 1e9;
  spec.strength_lo = o.strength_MPa.empty() ? s0 / 10.0 : o.strength_MPa[0] * 1e6;
  spec.strength_hi = o.strength_MPa.empty() ? s0 * 4.0 : o.strength_MPa[1] * 1e6;
  spec.xtol = o.xtol;
  spec.max_evaluations = o.max_evaluations;
  try {
    calibration::validate(spec);
  } catch (const std::invalid_argument& e) {
    throw UserError{fmt::format("{}: {}", o.config, e.what())};
  }
  return spec;
}

std::string provenance(const CalibrateProppantOptions& o, const LoadedPillar& cfg,
                       const calibration::ProppantFitSpec& spec, const calibration::ProppantFit& fit) {
  const auto& b = fit.iterates[fit.best];
  const dem::PillarSpec& t = spec.test;
  const std::string strength =
      fit.strength_identified
          ? fmt::format("bond strength {:.5g} MPa (fitted)", mpa(fit.proppant.bond_tensile_strength))
          : fmt::format(
                "bond strength NOT identified (no bond failed; it must exceed {:.4g} MPa), kept at {:.5g} "
                "MPa",
                mpa(fit.strength_lower_bound), mpa(fit.proppant.bond_tensile_strength));
  return fmt::format(
      "# Calibrated by `chanfrac dem calibrate-proppant {} --curve {}` on {}\n"
      "# from {} (material [{}]): only the grain modulus (contact_modulus, youngs_modulus if hertz-mindlin,\n"
      "# bond_modulus by one factor) and the bond strengths (one factor) of [{}] changed.\n"
      "# Test: pillar r = {} mm, h0 = {} mm, radii {}-{} mm, c = {} kg/m2, strain rate {} /s, seed {}, {} "
      "grains,\n"
      "# to strain {:.5g}; bounds M [{:.4g}, {:.4g}] GPa, S [{:.4g}, {:.4g}] MPa; {} DEM runs.\n"
      "# Result: grain modulus {:.5g} GPa, {}; misfit {:.4g} (RMS of the running-maximum stress\n"
      "# difference up to the curve's peak, over the peak stress).\n"
      "# promise: curve = {}\n"
      "# promise: misfit = {:.6g}\n",
      o.config, o.curve, text::utc_now(), cfg.material_path, cfg.proppant_name, cfg.proppant_name,
      mm(t.pillar_radius), mm(t.pillar_height), mm(t.r_min), mm(t.r_max), t.concentration, t.strain_rate,
      t.seed, fit.pack_particles, spec.lab.strain.back(), gpa(spec.modulus_lo), gpa(spec.modulus_hi),
      mpa(spec.strength_lo), mpa(spec.strength_hi), fit.iterates.size(),
      gpa(calibration::grain_modulus(fit.proppant)), strength, b.misfit, o.curve, b.misfit);
}

void write_runs(const std::filesystem::path& dir, const calibration::ProppantFit& fit) {
  std::filesystem::create_directories(dir);
  // calibration.json (json/document.hpp); schema 1 = 2026-12-18, the first versioned form.
  nlohmann::ordered_json doc = json::document(1);
  doc["best"] = fit.best;
  doc["strength_identified"] = fit.strength_identified;
  doc["iterates"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < fit.iterates.size(); ++i) {
    const auto& it = fit.iterates[i];
    const auto& last = it.result.curve.back();
    doc["iterates"].push_back({{"stage", it.stage},
                               {"grain_modulus_GPa", json::number(gpa(it.modulus))},
                               {"bond_strength_MPa", json::number(mpa(it.strength))},
                               {"misfit", json::number(it.misfit)},
                               {"tensile_failures", last.tensile_failures},
                               {"shear_failures", last.shear_failures},
                               {"steps", it.result.steps}});
  }
  write_json_file(dir / "calibration.json", doc);
  auto f = fmt::output_file((dir / "best_curve.csv").string());
  f.print("step,strain,stress_MPa,tensile_failures,shear_failures\n");
  for (const auto& c : fit.iterates[fit.best].result.curve) {
    f.print("{},{},{},{},{}\n", c.step, c.strain, mpa(c.stress), c.tensile_failures, c.shear_failures);
  }
  fmt::print("wrote {}/calibration.json, best_curve.csv\n", dir.string());
}

void run_calibrate_proppant(const CalibrateProppantOptions& o) {
  const LoadedPillar cfg = read_pillar_config(o.config, o);
  const calibration::ProppantFitSpec spec = fit_spec(o, cfg);
  fmt::print(
      "calibrate-proppant: {} lab points to strain {:.4g}, start M = {:.4g} GPa, S = {:.4g} MPa ({})\n",
      spec.lab.strain.size(), spec.lab.strain.back(), gpa(calibration::grain_modulus(spec.test.proppant)),
      mpa(spec.test.proppant.bond_tensile_strength), o.config);
  const double s0 = spec.test.proppant.bond_tensile_strength;
  if (s0 < spec.strength_lo || s0 > spec.strength_hi) {
    fmt::print(
        "  (the start strength lies outside [{:.4g}, {:.4g}] MPa: the fit starts at the nearest bound)\n",
        mpa(spec.strength_lo), mpa(spec.strength_hi));
  }
  std::fflush(stdout);
  const auto t0 = std::chrono::steady_clock::now();
  const calibration::ProppantFit fit = calibration::calibrate_proppant(spec, [](const auto& it) {
    const auto& last = it.result.curve.back();
    fmt::print("  stage {}: M = {:.5g} GPa, S = {:.5g} MPa -> misfit {:.5f} ({} + {} failures, {} steps)\n",
               it.stage, gpa(it.modulus), mpa(it.strength), it.misfit, last.tensile_failures,
               last.shear_failures, it.result.steps);
    std::fflush(stdout);
  });
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& b = fit.iterates[fit.best];
  fmt::print(
      "fit: M = {:.5g} GPa, S = {:.5g} MPa{}, misfit {:.5f}; {} DEM runs on a pack of {} grains, {:.1f} s\n",
      gpa(calibration::grain_modulus(fit.proppant)), mpa(fit.proppant.bond_tensile_strength),
      fit.strength_identified ? ""
                              : fmt::format(" (not identified: > {:.4g} MPa)", mpa(fit.strength_lower_bound)),
      b.misfit, fit.iterates.size(), fit.pack_particles, secs);
  std::vector<dem::Material> set = cfg.materials;
  for (dem::Material& m : set) {
    if (m.name == cfg.proppant_name) m = fit.proppant;
  }
  dem::save_materials(o.material_out, set, provenance(o, cfg, spec, fit));
  fmt::print("wrote {}\n", o.material_out);
  if (!o.out.empty()) write_runs(o.out, fit);
}

}  // namespace

void setup_dem_calibrate_proppant(CLI::App& dem) {
  auto opt = std::make_shared<CalibrateProppantOptions>();
  CLI::App* sub = dem.add_subcommand(
      "calibrate-proppant",
      "Fit the proppant's grain modulus and bond strength to a pillar curve; write a material file");
  sub->add_option("config", opt->config, "Pillar TOML config (default data/dem/pillar-calibrate.toml)")
      ->check(CLI::ExistingFile);
  sub->add_option("--curve", opt->curve,
                  "Stress-strain CSV: a strain column (strain or strain_percent) and a stress column "
                  "(stress_MPa, stress_kPa, stress_Pa or stress_psi)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--modulus-GPa", opt->modulus_GPa,
                  "Bounds LO HI of the grain modulus (default start /4, x4)")
      ->expected(2)
      ->check(CLI::Range(1e-6, 1e5));
  sub->add_option("--strength-MPa", opt->strength_MPa,
                  "Bounds LO HI of the bond strength (default start /10, x4)")
      ->expected(2)
      ->check(CLI::Range(1e-9, 1e6));
  sub->add_option("--xtol", opt->xtol, "Stop when a step changes ln M or ln S by less (default 1e-3)")
      ->check(CLI::Range(1e-6, 0.5));
  sub->add_option("--max-evaluations", opt->max_evaluations, "DEM runs per stage at most (default 40)")
      ->check(CLI::Range(4, 10000));
  sub->add_option("--mesh", opt->mesh, "Override the config's mesh: 40/70, 30/50 or 20/40");
  sub->add_option("--grain-size", opt->grain_size, "paper-radius or sieve-diameter (overrides the config)");
  sub->add_option("--threads", opt->threads, "OpenMP threads (overrides the config)")
      ->check(CLI::Range(0, 256));
  sub->add_option("--material-out", opt->material_out,
                  "Material file to write (default calibrated-proppant.mat)");
  sub->add_option("--out", opt->out, "Directory for calibration.json (every run) and best_curve.csv");
  sub->footer(
      "Example: a curve the DEM made on the same pack with M 100 GPa, S 40 MPa (docs/model-identification.md "
      "§9)\n  chanfrac dem pillar data/dem/pillar-calibrate-truth.toml "
      "--pack-materials data/materials/reading-d-bond50.mat --out /tmp/lab\n"
      "  chanfrac dem calibrate-proppant --curve /tmp/lab/curve.csv --material-out /tmp/fit.mat");
  sub->callback([opt]() { run_calibrate_proppant(*opt); });
}

}  // namespace chanfrac::cli
