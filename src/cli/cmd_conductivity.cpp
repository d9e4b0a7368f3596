// `chanfrac conductivity`: the what-if calculator of the analytical model (paper Eqs. 5–7, 11, 12).
// Given pillar porosity, channel aperture, proppant size and the cell geometry (τ or r/l), print
// k_p, k_f, k_0 and K = k_0 w_f in the paper's and the field's units.
#include <fmt/core.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "json/document.hpp"
#include "model/conductivity.hpp"
#include "model/mesh.hpp"
#include "model/units.hpp"

namespace chanfrac::cli {

namespace {

struct ConductivityOptions {
  double porosity = 0;
  double aperture_mm = 0;
  std::optional<std::string> mesh;  ///< exactly one of mesh / d_ave_mm
  std::optional<double> d_ave_mm;
  std::optional<double> tau;  ///< exactly one of tau / r_over_l
  std::optional<double> r_over_l;
  std::string format = "text";
};

std::string num(double v) { return fmt::format("{}", v); }

[[noreturn]] void reject(const char* option, double value, const std::string& allowed) {
  throw UserError{fmt::format("{} {} is outside the allowed range {}", option, num(value), allowed)};
}

void require_open(const char* option, double v, double lo, double hi) {
  if (!(v > lo && v < hi)) reject(option, v, fmt::format("({}, {})", num(lo), num(hi)));
}

void require_positive(const char* option, double v) {
  if (!(v > 0.0 && std::isfinite(v))) reject(option, v, "(0, inf)");
}

void run_conductivity(const ConductivityOptions& o) {
  // Every value is checked here, against the option's name, before the model sees it.
  require_open("--porosity", o.porosity, 0.0, 1.0);
  require_positive("--aperture-mm", o.aperture_mm);
  if (o.format != "text" && o.format != "json") {
    throw UserError{fmt::format("--format {} is not one of: text, json", o.format)};
  }
  double d_ave_m = 0.0;
  if (o.mesh) {
    if (!model::is_proppant_mesh(*o.mesh)) {
      throw UserError{fmt::format("--mesh {} is not one of: {}", *o.mesh, model::proppant_mesh_labels())};
    }
    d_ave_m = model::d_ave_m(*o.mesh);  // the sieve d_ave (DESIGN.md §3)
  } else {
    require_positive("--d-ave-mm", *o.d_ave_mm);
    d_ave_m = units::m_from_mm(*o.d_ave_mm);
  }
  double r_over_l = 0.0;
  double tau = 0.0;
  if (o.tau) {
    if (!(*o.tau > 0.0 && *o.tau < model::tau_max)) {
      reject("--tau", *o.tau, fmt::format("(0, {:.6f}) (tau_max = pi/(4 - pi), r/l -> 1/2)", model::tau_max));
    }
    tau = *o.tau;
    r_over_l = model::r_over_l_from_tau(tau);
  } else {
    require_open("--r-over-l", *o.r_over_l, 0.0, 0.5);
    r_over_l = *o.r_over_l;
    tau = model::tau_from_r_over_l(r_over_l);
  }

  const double aperture_m = units::m_from_mm(o.aperture_mm);
  const model::Conductivity c = model::evaluate(o.porosity, aperture_m, d_ave_m, r_over_l);

  if (o.format == "json") {
    // Schema of this document (json/document.hpp): 1 = 2026-12-17, the first versioned form.
    nlohmann::ordered_json doc = json::document(1);
    const auto field = [&doc](const char* key, nlohmann::ordered_json value) { doc[key] = std::move(value); };
    field("porosity", json::number(o.porosity));
    field("aperture_mm", json::number(o.aperture_mm));
    field("mesh", o.mesh ? nlohmann::ordered_json(*o.mesh) : nlohmann::ordered_json(nullptr));
    field("d_ave_mm", json::number(units::mm_from_m(d_ave_m)));
    field("r_over_l", json::number(r_over_l));
    field("tau", json::number(tau));
    field("k_p_um2", json::number(units::um2_from_m2(c.k_p)));
    field("k_p_D", json::number(units::darcy_from_m2(c.k_p)));
    field("k_f_um2", json::number(units::um2_from_m2(c.k_f)));
    field("k_f_D", json::number(units::darcy_from_m2(c.k_f)));
    field("k_0_um2", json::number(units::um2_from_m2(c.k_0)));
    field("k_0_D", json::number(units::darcy_from_m2(c.k_0)));
    field("K_um2_cm", json::number(units::um2_cm_from_m3(c.K)));
    field("K_mD_ft", json::number(units::mD_ft_from_m3(c.K)));
    fmt::print("{}", json::dump(doc));
    return;
  }

  const std::string size = o.mesh ? fmt::format(" (mesh {})", *o.mesh) : std::string();
  const auto row = [](const char* label, const std::string& value) {
    fmt::print("  {:<28} {}\n", label, value);
  };
  const auto perm = [](double k) {
    return fmt::format("{:.6g} µm²  ({:.6g} D)", units::um2_from_m2(k), units::darcy_from_m2(k));
  };
  fmt::print("chanfrac conductivity (analytical model, paper Eqs. 5-7, 11, 12)\n");
  row("pillar porosity phi", fmt::format("{:.6g}", o.porosity));
  row("channel aperture w_f", fmt::format("{:.6g} mm", o.aperture_mm));
  row("proppant d_ave", fmt::format("{:.6g} mm{}", units::mm_from_m(d_ave_m), size));
  row("r/l", fmt::format("{:.6g}", r_over_l));
  row("tau = t_p/t_f", fmt::format("{:.6g}", tau));
  row("pillar permeability k_p", perm(c.k_p));
  row("channel permeability k_f", perm(c.k_f));
  row("fracture permeability k_0", perm(c.k_0));
  row("conductivity K = k_0 w_f",
      fmt::format("{:.6g} µm²·cm  ({:.6g} mD·ft)", units::um2_cm_from_m3(c.K), units::mD_ft_from_m3(c.K)));
}

}  // namespace

void setup_conductivity(CLI::App& app) {
  auto opts = std::make_shared<ConductivityOptions>();
  CLI::App* sub = app.add_subcommand(
      "conductivity",
      "What-if calculator: fracture permeability and conductivity of a channel fracture (paper Eqs. 5-7, "
      "11, 12) from pillar porosity, channel aperture, proppant size and tau or r/l");
  sub->add_option("--porosity", opts->porosity, "pillar porosity phi, in (0, 1)")->required();
  sub->add_option("--aperture-mm", opts->aperture_mm, "channel aperture w_f [mm], > 0")->required();

  CLI::Option_group* size = sub->add_option_group("proppant size", "d_ave of Eq. 6 (Kozeny-Carman)");
  size->add_option("--mesh", opts->mesh,
                   "proppant mesh: 40/70, 30/50 or 20/40 (sieve d_ave from the catalogue, model/mesh.hpp)");
  size->add_option("--d-ave-mm", opts->d_ave_mm, "average proppant diameter d_ave [mm], > 0");
  size->require_option(1);

  CLI::Option_group* geometry = sub->add_option_group("cell geometry", "r/l of Eq. 11, tied to tau by Eq. 5");
  geometry->add_option("--tau", opts->tau, "time ratio tau = t_p/t_f, in (0, 3.6598)");
  geometry->add_option("--r-over-l", opts->r_over_l, "pillar radius over pillar spacing r/l, in (0, 0.5)");
  geometry->require_option(1);

  sub->add_option("--format", opts->format, "output format: text or json")->capture_default_str();
  sub->footer(
      "Examples:\n  chanfrac conductivity --porosity 0.35 --aperture-mm 4 --mesh 20/40 --tau 0.75\n  "
      "chanfrac conductivity --porosity 0.3 --aperture-mm 2.5 --d-ave-mm 0.45 --r-over-l 0.3 --format json");
  sub->callback([opts] { run_conductivity(*opts); });
}

}  // namespace chanfrac::cli
