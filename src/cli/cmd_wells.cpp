// `chanfrac wells template [--units si|field]`: write a starter well file to standard output (or --out).
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <fstream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "wells/field_units.hpp"

namespace chanfrac::cli {

namespace {

struct TemplateOptions {
  std::string units = "si";
  std::string out;  ///< empty: standard output
};

void run_template(const TemplateOptions& o) {
  if (o.units != "si" && o.units != "field") {
    throw UserError{fmt::format("--units {} is not one of: si, field", o.units)};
  }
  const std::string text = wells::well_template(o.units == "field");
  if (o.out.empty()) {
    fmt::print("{}", text);
    return;
  }
  std::ofstream f(o.out, std::ios::binary);
  f << text;
  if (!f.good()) throw UserError{fmt::format("{}: cannot write the well template", o.out), 3};
  fmt::print(stderr, "wrote {}\n", o.out);
}

}  // namespace

void setup_wells(CLI::App& app) {
  auto* wells = app.add_subcommand("wells", "well files: a starter template");
  wells->footer("Example:\n  chanfrac wells template --units field > wells.csv");
  wells->require_subcommand(1);
  auto opt = std::make_shared<TemplateOptions>();
  auto* t =
      wells->add_subcommand("template", "write a starter well file (one example well) to standard output");
  t->add_option("--units", opt->units,
                "si (MPa, GPa, kg/m^2, m3/min, m, mm) or field (psi, Mpsi, lb/ft^2, bbl/min, ft, in)")
      ->default_val("si");
  t->add_option("--out", opt->out, "write to FILE instead of standard output");
  t->footer("Example:\n  chanfrac wells template --units field > wells.csv && chanfrac design wells.csv");
  t->callback([opt] { run_template(*opt); });
}

}  // namespace chanfrac::cli
