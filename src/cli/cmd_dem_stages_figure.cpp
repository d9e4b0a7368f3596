// `chanfrac dem stages-figure`: porosity, channel aperture, conductivity K, bond failures by mode and
// pillar radius against closure stress for stored campaign points, mean over the seeds with the seed
// spread (report/figures_stages.hpp), drawn by gnuplot through the report library. K comes from the
// analytical model (model/conductivity.hpp, Eqs. 6–12) with the sieve d_ave of the point's mesh and the
// point's nominal τ, as `chanfrac conductivity --mesh M --tau T` and tools/identification/score.py.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "campaign/store.hpp"
#include "commands.hpp"
#include "model/conductivity.hpp"
#include "model/mesh.hpp"
#include "model/units.hpp"
#include "report/figures_stages.hpp"
#include "report/plot.hpp"

namespace chanfrac::cli {

namespace {

struct StagesFigureOptions {
  std::vector<std::string> curves;  ///< LABEL STORE KEY, repeated
  std::string title = "DEM stage response";
  std::string out = ".";
  std::string stem = "stages";
  std::string gnuplot = "gnuplot";
};

/// Mesh label and nominal τ of a point key without its seed ("m20-40_c8_E32_t0.75"; campaign/point.hpp).
struct KeyCoordinates {
  std::string mesh;
  double tau = 0;
};

KeyCoordinates parse_key(const std::string& key) {
  const auto bad = [&key](const std::string& why) {
    return UserError{
        fmt::format("--curve key '{}': {} (expected m<mesh>_c<c>_E<E>_t<tau> as in the store's "
                    "file names, without the _s<seed>; conventional 'u' points are not drawn)",
                    key, why)};
  };
  if (key.empty() || key[0] != 'm') throw bad("does not start with 'm'");
  const std::size_t c = key.find("_c");
  const std::size_t t = key.rfind("_t");
  if (c == std::string::npos || t == std::string::npos || t < c) throw bad("has no _c and _t fields");
  KeyCoordinates k;
  k.mesh = key.substr(1, c - 1);
  for (char& ch : k.mesh) ch = ch == '-' ? '/' : ch;
  if (!model::is_proppant_mesh(k.mesh)) {
    throw bad(fmt::format("mesh {} is not one of: {}", k.mesh, model::proppant_mesh_labels()));
  }
  const std::string tau = key.substr(t + 2);
  const auto [end, ec] = std::from_chars(tau.data(), tau.data() + tau.size(), k.tau);
  if (ec != std::errc() || end != tau.data() + tau.size() || !(k.tau > 0.0 && k.tau < model::tau_max)) {
    throw bad(fmt::format("tau '{}' is not a number in (0, {:.6f})", tau, model::tau_max));
  }
  return k;
}

/// K [µm²·cm] of one stage by the analytical model; NaN where it is not defined (φ outside (0, 1) or a
/// closed channel), as score.py.
double conductivity_um2_cm(const campaign::StageRecord& s, const KeyCoordinates& k) {
  if (!(s.porosity > 0.0 && s.porosity < 1.0) || !(s.channel_aperture_m > 0.0)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const model::Conductivity c = model::evaluate(s.porosity, s.channel_aperture_m, model::d_ave_m(k.mesh),
                                                model::r_over_l_from_tau(k.tau));
  return units::um2_cm_from_m3(c.K);
}

std::vector<report::StageSample> samples(const campaign::StoredPoint& p, const KeyCoordinates& k) {
  std::vector<report::StageSample> out;
  for (const campaign::StageRecord& s : p.result.stages) {
    out.push_back({.stress_MPa = s.stress_Pa * 1e-6,
                   .porosity = s.porosity,
                   .aperture_mm = units::mm_from_m(s.channel_aperture_m),
                   .k_um2_cm = conductivity_um2_cm(s, k),
                   .tensile_failures = s.tensile_failures,
                   .shear_failures = s.shear_failures,
                   .pillar_radius_mm = units::mm_from_m(s.pillar_radius_m)});
  }
  return out;
}

/// Every finished ok point STORE/KEY_s<n>.point, one seed each; failed points are reported and skipped.
report::StageCurve read_curve(const std::string& label, const std::filesystem::path& store,
                              const std::string& key) {
  const KeyCoordinates k = parse_key(key);
  if (!std::filesystem::is_directory(store)) {
    throw UserError{fmt::format("--curve store '{}' is not a directory", store.string())};
  }
  std::vector<std::filesystem::path> files;
  const std::string prefix = key + "_s";
  for (const auto& e : std::filesystem::directory_iterator(store)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with(prefix) && e.path().extension() == ".point") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  report::StageCurve curve{.label = label, .seeds = {}};
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    campaign::StoredPoint p;
    try {
      p = campaign::parse_point(text.str());
    } catch (const std::runtime_error& e) {
      throw UserError{fmt::format("{}: not a point file: {}", f.string(), e.what())};
    }
    if (p.status != campaign::PointStatus::ok) {
      fmt::print("skipped {} (failed point: {})\n", f.string(), p.message);
      continue;
    }
    curve.seeds.push_back(samples(p, k));
  }
  if (curve.seeds.empty()) {
    throw UserError{
        fmt::format("--curve '{}': no finished point {}*.point in {}", label, prefix, store.string())};
  }
  return curve;
}

void run_stages_figure(const StagesFigureOptions& o) {
  if (o.curves.empty() || o.curves.size() % 3 != 0)
    throw UserError{"--curve takes LABEL STORE KEY (three values), at least once"};
  std::vector<report::StageCurve> curves;
  for (std::size_t i = 0; i < o.curves.size(); i += 3) {
    curves.push_back(read_curve(o.curves[i], o.curves[i + 1], o.curves[i + 2]));
    fmt::print("{}: {} seed(s)\n", o.curves[i], curves.back().seeds.size());
  }
  std::filesystem::create_directories(o.out);
  try {
    report::render(report::stage_response_plot(o.title, curves), o.out, o.stem, o.gnuplot);
  } catch (const report::PlotError& e) {
    throw UserError{e.what()};
  } catch (const std::invalid_argument& e) {
    throw UserError{e.what()};
  }
  fmt::print("wrote {0}/{1}.png, {0}/{1}.svg, {0}/{1}.gp\n", o.out, o.stem);
}

}  // namespace

void setup_dem_stages_figure(CLI::App& dem) {
  auto opt = std::make_shared<StagesFigureOptions>();
  CLI::App* sub = dem.add_subcommand("stages-figure",
                                     "Draw porosity, aperture, K, bond failures and pillar radius against "
                                     "closure stress for stored campaign "
                                     "points (mean over seeds with the seed spread)");
  sub->add_option("--curve", opt->curves,
                  "LABEL STORE KEY: one curve from every STORE/KEY_s<seed>.point (KEY without the seed, e.g. "
                  "m20-40_c8_E32_t0.75; repeat)")
      ->expected(3)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->required();
  sub->add_option("--title", opt->title, "Figure title");
  sub->add_option("--out", opt->out, "Directory for STEM.png, STEM.svg and the gnuplot script STEM.gp");
  sub->add_option("--stem", opt->stem, "File name stem (default stages)");
  sub->add_option("--gnuplot", opt->gnuplot, "gnuplot executable (default gnuplot)");
  sub->footer(
      "Example: the identification pictures (tools/identification/stage_figures.sh)\n"
      "  chanfrac dem stages-figure --curve 'tau 0.1' data/campaign/ident/d m20-40_c8_E32_t0.1 \\\n"
      "    --curve 'tau 0.75' data/campaign/ident/d m20-40_c8_E32_t0.75 --out /tmp/fig --stem d-tau");
  sub->callback([opt]() { run_stages_figure(*opt); });
}

}  // namespace chanfrac::cli
