// The report's HTML page: table provenance and axes, base case, every figure with its caption and files,
// tornado and Sobol tables, skipped figures.
#include <fmt/format.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/units.hpp"
#include "report/figure.hpp"
#include "report/html_text.hpp"

namespace chanfrac::report::detail {

namespace fs = std::filesystem;
using surrogate::Surrogate;

// ---------------------------------------------------------------------------------------------------
// HTML.

namespace {

std::string axis_values(const std::vector<double>& v, double scale) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + g(v[i] * scale);
  return out;
}

std::string table_and_base_html(const Surrogate& s, const Summary& sum, const design::OutUnits& u) {
  std::string h;
  const auto& t = s.table();
  const auto& ax = t.axes;
  h += "<h2>Table (provenance)</h2>\n<ul>\n";
  const auto& p = t.provenance;
  h += fmt::format("<li>generator {}, commit {}, created {}</li>\n", esc(p.generator_version),
                   esc(p.git_commit), esc(p.created_utc));
  h += fmt::format("<li>rock model: {}; geometry: {}</li>\n", esc(p.rock_model), esc(p.geometry));
  h += fmt::format("<li>DEM grain size: {}; initial pillar height {} mm ({})</li>\n", esc(p.grain_size),
                   g(units::mm_from_m(p.initial_pillar_height_m)), esc(p.initial_pillar_height_source));
  std::string meshes;
  for (std::size_t i = 0; i < ax.mesh.size(); ++i) {
    meshes += fmt::format("{}{} (sieve d_ave {} mm, DEM grains d_ave {} mm)", i ? ", " : "", ax.mesh[i].label,
                          g(units::mm_from_m(design::analytic_d_ave_m(s, ax.mesh[i].label))),
                          g(units::mm_from_m(ax.mesh[i].d_ave_m)));
  }
  h += fmt::format("<li>mesh: {}</li>\n", esc(meshes));
  // The table's own units (SI with the paper's), and with --units field the axes again in field units.
  h += fmt::format("<li>concentration [kg/m²]: {}</li>\n", axis_values(ax.concentration_kg_m2, 1.0));
  h += fmt::format("<li>rock modulus E [GPa]: {}</li>\n", axis_values(ax.modulus_Pa, 1e-9));
  h += fmt::format("<li>time ratio τ [-]: {}</li>\n", axis_values(ax.tau, 1.0));
  h += fmt::format("<li>closure stress σ [MPa]: {}</li>\n", axis_values(ax.stress_Pa, 1e-6));
  if (u.field) {
    h += fmt::format("<li>in field units: concentration [lb/ft²] {}; E [Mpsi] {}; σ [psi] {}</li>\n",
                     axis_values(ax.concentration_kg_m2, u.conc(1.0)),
                     axis_values(ax.modulus_Pa, u.modulus(1.0)), axis_values(ax.stress_Pa, u.stress(1.0)));
  }
  h += "</ul>\n";
  const auto& b = sum.base;
  h += "<h2>Base case</h2>\n<p>";
  h += esc(fmt::format(
      "{} mesh (d_ave {}), {}, {}, {}, {}. The paper fixes 20/40 mesh, {}, {} and (for "
      "Figs. 17–18) {}; it does not state τ for its stress and λ figures, so the base τ is the "
      "table value nearest its optimum τ = 0.75, with the channel cell's {} pillar.",
      b.mesh, u.small_text(b.d_ave_m), conc_text(u, b.concentration_kg_m2), mod_text(u, b.modulus_Pa),
      tau_text(b.tau), stress_text(u, b.stress_Pa), conc_text(u, paper_concentration),
      mod_text(u, paper_modulus_Pa), stress_text(u, paper_stress_Pa), u.small_text(10e-3, 2)));
  for (const auto& n : b.notes) {
    h += ' ';
    h += esc(n);
  }
  h += "</p>\n";
  return h;
}

std::string figures_html(const Summary& sum) {
  std::string h;
  if (!sum.notes.empty()) {
    h += "<h2 id=\"notes\">Notes</h2>\n<ul>\n";
    for (const auto& n : sum.notes) h += "<li>" + esc(n) + "</li>\n";
    h += "</ul>\n";
  }
  h += "<h2 id=\"figures\">Figures</h2>\n";
  for (const auto& f : sum.figures) {
    h += fmt::format(
        "<figure id=\"{0}\">\n<h3>{1}</h3>\n<a href=\"{0}.svg\"><img src=\"{0}.png\" alt=\"{1}\"></a>\n"
        "<figcaption>{2}</figcaption>\n{4}<p class=\"files\">Files: <a href=\"{0}.png\">PNG</a> · "
        "<a href=\"{0}.svg\">SVG</a> · <a href=\"{0}.csv\">data (CSV, {3} rows)</a> · "
        "<a href=\"{0}.gp\">gnuplot script</a></p>\n</figure>\n",
        f.id, esc(f.title), esc(f.caption), f.rows, f.html);
  }
  return h;
}

std::string tornado_html(const Summary& sum, const design::OutUnits& u) {
  std::string h;
  if (!sum.tornado.empty()) {
    h += fmt::format(
        "<h2 id=\"tornado-values\">Tornado values around the base point (sorted by the change of K*, largest "
        "first)</h2>\n<table><tr><th>factor</th><th>step</th><th>low</th><th>high</th><th>K* low [{0}]</th>"
        "<th>K* high [{0}]</th><th>τ* low</th><th>τ* high</th><th>note</th></tr>\n",
        K_unit(u));
    for (const auto& r : sum.tornado) {
      const auto value = [&](double v) {
        if (r.factor == "σ") return u.stress_text(v);
        if (r.factor == "E") return u.modulus_text(v);
        if (r.factor == "d_ave") return u.small_text(v);
        return g(u.conc(v)) + (u.field ? " lb/ft²" : " kg/m²");
      };
      h += fmt::format(
          "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
          "<td>{}</td></tr>\n",
          esc(r.factor), esc(r.step), esc(value(r.low_value)), esc(value(r.high_value)),
          g(K_shown(u, r.K_star_low_m3)), g(K_shown(u, r.K_star_high_m3)), g(r.tau_star_low),
          g(r.tau_star_high), esc(r.note));
    }
    h += "</table>\n";
  }
  return h;
}

std::string sobol_html(const Summary& sum, const design::OutUnits& u) {
  std::string h;
  for (const auto& sr : sum.sobol) {
    const auto& r = sr.result;
    h += fmt::format("<h2{}>Sobol indices of {}</h2>\n",
                     &sr == &sum.sobol.front() ? " id=\"sobol-values\"" : "", esc(sr.output));
    h += fmt::format(
        "<p>N = {} and 2N = {} rows of the sample matrices, {} model runs in all; rows dropped for table "
        "holes: "
        "{} (N), {} (2N). Largest change of any index from N to 2N: {:.4f}; tolerance {}: {}.</p>\n",
        r.at_n.samples, r.at_2n.samples, r.evaluations, r.at_n.dropped, r.at_2n.dropped, r.max_change,
        g(r.tolerance), r.converged ? "converged" : "NOT converged (raise --sobol-samples)");
    h += "<table><tr><th>input</th><th>S_i (N)</th><th>S_i (2N)</th><th>ST_i (N)</th><th>ST_i "
         "(2N)</th></tr>\n";
    for (std::size_t i = 0; i < sr.inputs.size(); ++i) {
      h += fmt::format("<tr><td>{}</td><td>{:.4f}</td><td>{:.4f}</td><td>{:.4f}</td><td>{:.4f}</td></tr>\n",
                       esc(sr.inputs[i]), r.at_n.first_order[i], r.at_2n.first_order[i], r.at_n.total[i],
                       r.at_2n.total[i]);
    }
    h += fmt::format("</table>\n<p>Mean {} = {:.4g} {}, variance {:.4g} ({})² over the 2N sample.</p>\n",
                     esc(sr.output), r.at_2n.mean, K_unit(u), r.at_2n.variance, K_unit(u));
  }
  return h;
}

std::string toc_html(const Summary& sum) {
  std::string h =
      "<nav><h2>Contents</h2><ol>\n<li><a href=\"#summary\">Design summary per well</a></li>\n"
      "<li><a href=\"#schedule\">Pump schedule per well</a></li>\n"
      "<li><a href=\"#paper\">Where this model differs from the paper</a></li>\n";
  if (!sum.notes.empty()) h += "<li><a href=\"#notes\">Notes</a></li>\n";
  h += "<li><a href=\"#figures\">Figures</a><ol>\n";
  for (const auto& f : sum.figures) h += fmt::format("<li><a href=\"#{}\">{}</a></li>\n", f.id, esc(f.title));
  h += "</ol></li>\n";
  if (!sum.tornado.empty()) h += "<li><a href=\"#tornado-values\">Tornado values</a></li>\n";
  if (!sum.sobol.empty()) h += "<li><a href=\"#sobol-values\">Sobol indices</a></li>\n";
  h += "<li><a href=\"#skipped\">Skipped figures</a></li>\n<li><a href=\"#method\">Method</a></li>\n"
       "<li><a href=\"#provenance\">Table and base case (provenance)</a></li>\n</ol></nav>\n";
  return h;
}

std::string units_text(const design::OutUnits& u) {
  return u.field
             ? "field units (stress psi, modulus Mpsi, concentration lb/ft², aperture in; K in mD·ft in the "
               "figures, both units in the tables)"
             : "SI with the paper's units (stress MPa, modulus GPa, concentration kg/m², aperture mm; K in "
               "µm²·cm in the figures, both units in the tables)";
}

}  // namespace

void write_html(const fs::path& file, const Surrogate& s, const Summary& sum, const Options& o) {
  std::string h = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>chanfrac design report</title>
<style>body{font-family:sans-serif;max-width:1500px;margin:1.5em auto;line-height:1.4;padding:0 1em}img{max-width:100%;border:1px solid #ccc}
table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;padding:2px 6px;text-align:right;vertical-align:top}th{background:#eee}
table.summary td:first-child,table.paper td,table.paper th{text-align:left}table.summary{font-size:0.9em}table.summary td{white-space:nowrap}
td.flags{text-align:left;color:#8a4b00;font-size:0.9em;white-space:normal!important;min-width:11em}
small{color:#555}figure{margin:2em 0}figcaption{font-size:0.95em}.files{font-size:0.9em}.warn{color:#8a4b00}
.wide{overflow-x:auto}nav ol{columns:2;font-size:0.92em}.rule,.reasons{font-size:0.92em}
table.stages{max-width:70em;font-size:0.92em}table.stages td.assume{text-align:left;white-space:normal}</style></head><body>
<h1>Channel-fracturing design report</h1>
)";
  h += fmt::format(
      "<p>From the DEM response table through the surrogate and the paper's analytical model "
      "(<code>chanfrac report</code>; the method and the table's provenance are at the end). Units: "
      "{}.</p>\n",
      units_text(o.units));
  h += "<h2 id=\"summary\">Design summary per well</h2>\n<div class=\"wide\">" + wells_summary_html(sum, o) +
       "</div>\n";
  h += "<h3 id=\"schedule\">Pump schedule per well (stage rows: each cycle's proppant and clean "
       "pulse)</h3>\n" +
       pump_schedule_html(sum);
  h += toc_html(sum);
  h += "<h2 id=\"paper\">Where this model differs from the paper</h2>\n" + paper_html(sum);
  h += figures_html(sum);
  h += tornado_html(sum, o.units);
  h += sobol_html(sum, o.units);
  h += "<h2 id=\"skipped\">Skipped figures</h2>\n";
  if (sum.skipped.empty()) {
    h += "<p>None: the table has every axis each figure needs.</p>\n";
  } else {
    h += "<ul>\n";
    for (const auto& sk : sum.skipped) {
      h += fmt::format("<li id=\"{}\"><b>{}</b>: skipped, {}</li>\n", sk.id, esc(sk.title), esc(sk.reason));
    }
    h += "</ul>\n";
  }
  h += "<h2 id=\"method\">Method</h2>\n<p>The surrogate interpolates (monotone) the pillar porosity φ and "
       "channel aperture w_f of the table; the analytical model gives k_p = d_ave² φ³ / (180 (1 − φ)²) (Eq. "
       "6), "
       "k_f = w_f²/12 (Eq. 7), r/l = √(τ/(π(1+τ))) (Eq. 5), k_0 from Eq. 11, K = k_0 w_f (Eq. 12), λ = E/σ "
       "(Eq. 13); τ*, the band, τ_rec, intervals and production are the design's (<code>chanfrac "
       "design</code>, "
       "docs/design.md). 1 µm²·cm = 33.24 mD·ft.</p>\n";
  h += "<div id=\"provenance\">" + table_and_base_html(s, sum, o.units) + "</div>\n";
  h += fmt::format("<p>Band fraction f = {}. Figures drawn by gnuplot (pngcairo, svg).</p>\n</body></html>\n",
                   g(o.band_fraction));
  std::ofstream f(file, std::ios::binary);
  f << h;
  if (!f) throw std::runtime_error(fmt::format("report: cannot write {}", file.string()));
}

}  // namespace chanfrac::report::detail
