// The sensitivity report: figure data from surrogate + model + design, CSV beside each figure, gnuplot
// images, Sobol and tornado sensitivity, one HTML page. See report.hpp for the file layout.
#include "report/report.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "design/design.hpp"
#include "model/conductivity.hpp"
#include "model/units.hpp"
#include "report/plot.hpp"

namespace chanfrac::report {

namespace fs = std::filesystem;
using surrogate::Field;
using surrogate::Query;
using surrogate::Surrogate;

namespace {

// ---------------------------------------------------------------------------------------------------
// The paper's conditions (§4): 20/40 mesh (sieve 0.42–0.84 mm, d_ave 0.63 mm), 8 kg/m², E = 32 GPa,
// σ = 41.4 MPa for the λ figures; τ = 0.75 is the paper's optimum (§4.3), used as the base τ.
constexpr double paper_d_ave_m = 0.63e-3;
constexpr const char* paper_mesh = "20/40";
constexpr double paper_concentration = 8.0;
constexpr double paper_modulus_Pa = 32e9;
constexpr double paper_tau = 0.75;
constexpr double paper_stress_Pa = 41.4e6;
constexpr double lambda_screen = 275.0;  // Schlumberger (2012), paper §5.2

constexpr std::size_t max_series = 6;  // curves per panel
constexpr std::size_t tau_curve_points = 41;

struct Pick {
  std::size_t index;
  double value;
  bool exact;
};

Pick nearest(const std::vector<double>& axis, double want) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < axis.size(); ++i) {
    if (std::abs(axis[i] - want) < std::abs(axis[best] - want)) best = i;
  }
  return {best, axis[best], std::abs(axis[best] - want) <= 1e-9 * std::abs(want)};
}

/// Up to m indices of [0, n) spread evenly, first and last included.
std::vector<std::size_t> spread(std::size_t n, std::size_t m) {
  std::vector<std::size_t> out;
  if (n <= m) {
    for (std::size_t i = 0; i < n; ++i) out.push_back(i);
    return out;
  }
  for (std::size_t k = 0; k < m; ++k) {
    out.push_back(static_cast<std::size_t>(
        std::lround(static_cast<double>(k) * static_cast<double>(n - 1) / static_cast<double>(m - 1))));
  }
  return out;
}

std::string g(double v) { return fmt::format("{:.4g}", v); }
double MPa(double Pa) { return units::MPa_from_Pa(Pa); }
double GPa(double Pa) { return units::GPa_from_Pa(Pa); }

// ---------------------------------------------------------------------------------------------------
// Points and plotted quantities.

/// Full conditions of one value. mesh empty ⇒ the point is given by d_ave alone.
struct At {
  std::string mesh;
  double d_ave_m;
  double c;
  double E;
  double tau;
  double sigma;
};

Query query(const At& a) {
  Query q;
  if (a.mesh.empty())
    q.mesh = a.d_ave_m;
  else
    q.mesh = a.mesh;
  q.concentration_kg_m2 = a.c;
  q.modulus_Pa = a.E;
  q.tau = a.tau;
  q.stress_Pa = a.sigma;
  return q;
}

enum class Quantity { porosity, aperture, conductivity, failures };

const char* csv_name(Quantity q) {
  switch (q) {
    case Quantity::porosity:
      return "porosity";
    case Quantity::aperture:
      return "aperture_mm";
    case Quantity::conductivity:
      return "conductivity_um2_cm";
    case Quantity::failures:
      return "bond_failures";
  }
  return "";
}

const char* axis_label(Quantity q) {
  switch (q) {
    case Quantity::porosity:
      return "Pillar porosity φ [-]";
    case Quantity::aperture:
      return "Channel aperture w_f [mm]";
    case Quantity::conductivity:
      return "Conductivity K [µm²·cm]";
    case Quantity::failures:
      return "Cumulative bond failures (tensile + shear) [-]";
  }
  return "";
}

const char* short_name(Quantity q) {
  switch (q) {
    case Quantity::porosity:
      return "Porosity";
    case Quantity::aperture:
      return "Channel aperture";
    case Quantity::conductivity:
      return "Conductivity";
    case Quantity::failures:
      return "Bond failures";
  }
  return "";
}

/// The quantity at a point, in display units.
double evaluate(const Surrogate& s, const At& a, Quantity q) {
  const Query qq = query(a);
  switch (q) {
    case Quantity::porosity:
      return s.evaluate(Field::porosity, qq).value;
    case Quantity::aperture:
      return units::mm_from_m(s.evaluate(Field::channel_aperture, qq).value);
    case Quantity::conductivity:
      return units::um2_cm_from_m3(conductivity_m3(s, qq));
    case Quantity::failures:
      return s.evaluate(Field::tensile_failures, qq).value + s.evaluate(Field::shear_failures, qq).value;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// ---------------------------------------------------------------------------------------------------
// Figure data: the plot and the CSV rows built together, so every plotted value has its row.

struct Row {
  std::string panel;
  std::string series;
  std::optional<At> at;
  std::string quantity;
  double value;
};

struct FigureData {
  std::string id;
  std::string title;
  std::string caption;
  Plot plot;
  std::vector<Row> rows;
};

void add_point(FigureData& f, Series& ser, const std::string& panel, const At& at, double x,
               const std::string& q, double value) {
  ser.x.push_back(x);
  ser.y.push_back(value);
  f.rows.push_back({panel, ser.title, at, q, value});
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"')
      out += "\"\"";
    else
      out += ch;
  }
  return out + "\"";
}

void write_csv(const fs::path& file, const std::vector<Row>& rows) {
  std::string out =
      "panel,series,mesh,d_ave_mm,concentration_kg_m2,modulus_GPa,tau,closure_stress_MPa,lambda,quantity,"
      "value\n";
  for (const auto& r : rows) {
    out += csv_field(r.panel) + "," + csv_field(r.series) + ",";
    if (r.at) {
      const At& a = *r.at;
      out += fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},", csv_field(a.mesh),
                         units::mm_from_m(a.d_ave_m), a.c, GPa(a.E), a.tau, MPa(a.sigma), a.E / a.sigma);
    } else {
      out += ",,,,,,,";
    }
    out += fmt::format("{},{:.15g}\n", r.quantity, r.value);
  }
  std::ofstream f(file, std::ios::binary);
  f << out;
  if (!f) throw std::runtime_error(fmt::format("report: cannot write {}", file.string()));
}

enum class Axis : int { mesh, concentration, modulus, tau, stress };

/// Base-case notes per axis: a figure quotes the notes of the axes it holds at the base value.
using AxisNotes = std::array<std::string, 5>;

struct Context {
  const Surrogate& s;
  const surrogate::Axes& ax;
  const Options& o;
  fs::path dir;
  Summary& summary;
  design::Options design_options;
  AxisNotes axis_notes;
};

void emit(Context& cx, FigureData f) {
  write_csv(cx.dir / (f.id + ".csv"), f.rows);
  f.plot.title = f.title;
  render(f.plot, cx.dir, f.id, cx.o.gnuplot);
  cx.summary.figures.push_back({f.id, f.title, f.caption, f.rows.size()});
}

void skip(Context& cx, const std::string& id, const std::string& title, const std::string& reason) {
  cx.summary.skipped.push_back({id, title, reason});
}

/// Runs a figure builder; a table hole (OutOfTable) skips the figure with the surrogate's message.
void build(Context& cx, const std::string& id, const std::string& title,
           const std::function<std::optional<std::string>(FigureData&)>& fill) {
  FigureData f;
  f.id = id;
  f.title = title;
  try {
    if (auto reason = fill(f)) {
      skip(cx, id, title, *reason);
      return;
    }
  } catch (const surrogate::OutOfTable& e) {
    skip(cx, id, title, fmt::format("the table cannot answer a point of this figure: {}", e.what()));
    return;
  }
  emit(cx, std::move(f));
}

std::string needs(const char* axis, std::size_t have) {
  return fmt::format("needs ≥ 2 values of the {} axis; the table has {}", axis, have);
}

// ---------------------------------------------------------------------------------------------------
// Captions.

std::string mesh_text(const BaseCase& b) { return fmt::format("{} mesh", b.mesh); }
std::string conc_text(double c) { return fmt::format("c = {} kg/m²", g(c)); }
std::string mod_text(double E) { return fmt::format("E = {} GPa", g(GPa(E))); }
std::string tau_text(double t) { return fmt::format("τ = {}", g(t)); }
std::string stress_text(double s) { return fmt::format("σ = {} MPa", g(MPa(s))); }

/// The table-nearest notes of the axes a figure holds fixed, as a caption sentence (empty if none).
std::string notes_text(const Context& cx, std::initializer_list<Axis> fixed) {
  std::string out;
  for (const Axis a : fixed) {
    const std::string& n = cx.axis_notes[static_cast<std::size_t>(a)];
    if (!n.empty()) out += " " + n;
  }
  return out.empty() ? out : " Table-nearest values:" + out;
}

At base_at(const BaseCase& b) {
  return {b.mesh, b.d_ave_m, b.concentration_kg_m2, b.modulus_Pa, b.tau, b.stress_Pa};
}

// ---------------------------------------------------------------------------------------------------
// Figs. 10–15: quantities vs closure stress, one curve per value of a grouping axis.

struct Group {
  std::string title;
  At at;  ///< σ is replaced by each stress node
};

std::optional<std::string> vs_stress(Context& cx, FigureData& f, const std::vector<Group>& groups,
                                     const std::vector<Quantity>& quantities) {
  const auto& sig = cx.ax.stress_Pa;
  for (const Quantity q : quantities) {
    Panel p;
    p.title = fmt::format("{} vs closure stress", short_name(q));
    p.x_label = "Closure stress σ [MPa]";
    p.y_label = axis_label(q);
    for (const auto& gr : groups) {
      Series ser;
      ser.title = gr.title;
      for (const double sigma : sig) {
        At a = gr.at;
        a.sigma = sigma;
        add_point(f, ser, p.title, a, MPa(sigma), csv_name(q), evaluate(cx.s, a, q));
      }
      p.series.push_back(std::move(ser));
    }
    f.plot.panels.push_back(std::move(p));
  }
  return std::nullopt;
}

void figures_vs_stress(Context& cx) {
  const auto& ax = cx.ax;
  const BaseCase& b = cx.summary.base;
  const At base = base_at(b);
  const std::string fixed_tau = fmt::format("{}, {} (10 mm pillar)", mod_text(b.modulus_Pa), tau_text(b.tau));

  // By mesh (Figs. 10, 11).
  std::vector<Group> by_mesh;
  for (const auto& m : ax.mesh) {
    At a = base;
    a.mesh = m.label;
    a.d_ave_m = m.d_ave_m;
    by_mesh.push_back({fmt::format("{} (d_ave {} mm)", m.label, g(units::mm_from_m(m.d_ave_m))), a});
  }
  const std::string mesh_cond = fmt::format("{}, {}.", conc_text(b.concentration_kg_m2), fixed_tau);
  for (const bool conductivity : {false, true}) {
    const std::string id = conductivity ? "fig11_conductivity_by_mesh" : "fig10_porosity_aperture_by_mesh";
    const std::string title = conductivity
                                  ? "Fig. 11: fracture conductivity vs closure stress by proppant mesh"
                                  : "Fig. 10: pillar porosity and channel aperture vs closure stress by mesh";
    build(cx, id, title, [&](FigureData& f) -> std::optional<std::string> {
      if (ax.mesh.size() < 2) return needs("mesh", ax.mesh.size());
      if (ax.stress_Pa.size() < 2) return needs("closure stress", ax.stress_Pa.size());
      f.caption = fmt::format("One curve per proppant mesh; {}{}", mesh_cond,
                              notes_text(cx, {Axis::concentration, Axis::modulus, Axis::tau}));
      f.caption +=
          conductivity
              ? " K = k_0 w_f (Eqs. 6–12) in µm²·cm; stress in MPa."
              : " Porosity [-] and channel aperture w_f (midway between pillars) in mm; stress in MPa.";
      return vs_stress(cx, f, by_mesh,
                       conductivity ? std::vector{Quantity::conductivity}
                                    : std::vector{Quantity::porosity, Quantity::aperture});
    });
  }

  // By concentration (Figs. 12, 13).
  std::vector<Group> by_conc;
  for (const auto ic : spread(ax.concentration_kg_m2.size(), max_series)) {
    At a = base;
    a.c = ax.concentration_kg_m2[ic];
    by_conc.push_back({conc_text(a.c), a});
  }
  const std::string conc_cond = fmt::format("{}, {}.", mesh_text(b), fixed_tau);
  for (const bool conductivity : {false, true}) {
    const std::string id =
        conductivity ? "fig13_conductivity_by_concentration" : "fig12_porosity_aperture_by_concentration";
    const std::string title =
        conductivity ? "Fig. 13: fracture conductivity vs closure stress by proppant concentration"
                     : "Fig. 12: pillar porosity and channel aperture vs closure stress by concentration";
    build(cx, id, title, [&](FigureData& f) -> std::optional<std::string> {
      if (ax.concentration_kg_m2.size() < 2) return needs("concentration", ax.concentration_kg_m2.size());
      if (ax.stress_Pa.size() < 2) return needs("closure stress", ax.stress_Pa.size());
      f.caption =
          fmt::format("One curve per areal proppant concentration (kg/m² over the pillar footprint); {}{}",
                      conc_cond, notes_text(cx, {Axis::mesh, Axis::modulus, Axis::tau}));
      f.caption += conductivity ? " K in µm²·cm; stress in MPa." : " Aperture in mm; stress in MPa.";
      return vs_stress(cx, f, by_conc,
                       conductivity ? std::vector{Quantity::conductivity}
                                    : std::vector{Quantity::porosity, Quantity::aperture});
    });
  }

  // By τ (Figs. 14, 15).
  std::vector<Group> by_tau;
  for (const auto it : spread(ax.tau.size(), max_series)) {
    At a = base;
    a.tau = ax.tau[it];
    by_tau.push_back({tau_text(a.tau), a});
  }
  const std::string tau_cond =
      fmt::format("{}, {}, {}.", mesh_text(b), conc_text(b.concentration_kg_m2), mod_text(b.modulus_Pa));
  for (const bool aperture : {false, true}) {
    const std::string id = aperture ? "fig15_aperture_by_tau" : "fig14_porosity_failures_by_tau";
    const std::string title = aperture ? "Fig. 15: channel aperture vs closure stress by time ratio τ"
                                       : "Fig. 14: pillar porosity and cumulative bond failures vs closure "
                                         "stress by time ratio τ";
    build(cx, id, title, [&](FigureData& f) -> std::optional<std::string> {
      if (ax.tau.size() < 2) return needs("τ", ax.tau.size());
      if (ax.stress_Pa.size() < 2) return needs("closure stress", ax.stress_Pa.size());
      f.caption = fmt::format("One curve per table τ (pillar radius 5 mm, cell side from Eq. 5); {}{}",
                              tau_cond, notes_text(cx, {Axis::mesh, Axis::concentration, Axis::modulus}));
      f.caption +=
          aperture ? " Aperture in mm; stress in MPa."
                   : " Bond failures are tensile + shear parallel-bond breaks in the pillar; stress in MPa.";
      return vs_stress(
          cx, f, by_tau,
          aperture ? std::vector{Quantity::aperture} : std::vector{Quantity::porosity, Quantity::failures});
    });
  }
}

// ---------------------------------------------------------------------------------------------------
// Fig. 16: K(τ) by closure stress with τ* and the band (design::design).

void figure_16(Context& cx) {
  const auto& ax = cx.ax;
  const BaseCase& b = cx.summary.base;
  const std::string title = "Fig. 16: fracture conductivity vs time ratio τ by closure stress";
  build(cx, "fig16_conductivity_vs_tau_by_stress", title, [&](FigureData& f) -> std::optional<std::string> {
    if (ax.tau.size() < 2) return needs("τ", ax.tau.size());
    Panel p;
    p.title = "Conductivity vs τ";
    p.x_label = "Time ratio τ = t_p/t_f [-]";
    p.y_label = axis_label(Quantity::conductivity);
    Series stars;
    stars.title = "τ* (each σ)";
    stars.line = false;
    std::vector<std::size_t> picks = spread(ax.stress_Pa.size(), 5);
    const std::size_t ibase = nearest(ax.stress_Pa, b.stress_Pa).index;
    if (std::find(picks.begin(), picks.end(), ibase) == picks.end()) {
      picks.push_back(ibase);
      std::sort(picks.begin(), picks.end());
    }
    std::string band_text;
    for (const auto is : picks) {
      const double sigma = ax.stress_Pa[is];
      const design::Conditions c{b.mesh, b.concentration_kg_m2, b.modulus_Pa, sigma};
      const design::Result r = design::design(cx.s, c, cx.design_options);
      Series ser;
      ser.title = stress_text(sigma);
      ser.points = false;
      for (const auto& pt : r.curve) {
        const At a{b.mesh, b.d_ave_m, b.concentration_kg_m2, b.modulus_Pa, pt.tau, sigma};
        add_point(f, ser, p.title, a, pt.tau, "conductivity_um2_cm", units::um2_cm_from_m3(pt.k.K));
      }
      p.series.push_back(std::move(ser));
      const At a{b.mesh, b.d_ave_m, b.concentration_kg_m2, b.modulus_Pa, r.tau_star, sigma};
      const std::string name = stress_text(sigma);
      stars.x.push_back(r.tau_star);
      stars.y.push_back(units::um2_cm_from_m3(r.K_star_m3));
      f.rows.push_back({p.title, name, a, "tau_star", r.tau_star});
      f.rows.push_back({p.title, name, a, "K_star_um2_cm", units::um2_cm_from_m3(r.K_star_m3)});
      f.rows.push_back({p.title, name, a, "band_lo", r.band_lo});
      f.rows.push_back({p.title, name, a, "band_hi", r.band_hi});
      if (is == ibase) {
        p.bands.push_back({r.band_lo, r.band_hi, fmt::format("band at {}", stress_text(sigma))});
        p.markers.push_back({r.tau_star, fmt::format("τ* = {} at {}", g(r.tau_star), stress_text(sigma))});
        band_text =
            fmt::format("At {} the shaded band [{}, {}] is where K ≥ {} K(τ*), τ* = {} (dashed line){}{}.",
                        stress_text(sigma), g(r.band_lo), g(r.band_hi), g(cx.o.band_fraction), g(r.tau_star),
                        r.band_lo_at_table_edge ? "; the lower edge is the table's τ edge" : "",
                        r.band_hi_at_table_edge ? "; the upper edge is the table's τ edge" : "");
      }
    }
    p.series.push_back(std::move(stars));
    f.plot.panels.push_back(std::move(p));
    f.plot.columns = 1;
    f.plot.panel_width_px = 820;
    f.plot.panel_height_px = 520;
    f.caption = fmt::format(
        "K(τ) from the surrogate's φ and w_f through Eqs. 5–12, τ* = argmax K by design::design "
        "(NLopt); {}, {}, {}. {} K in µm²·cm.{}",
        mesh_text(b), conc_text(b.concentration_kg_m2), mod_text(b.modulus_Pa), band_text,
        notes_text(cx, {Axis::mesh, Axis::concentration, Axis::modulus, Axis::stress}));
    return std::nullopt;
  });
}

// ---------------------------------------------------------------------------------------------------
// Figs. 17–20: aperture and conductivity vs λ = E/σ, by rock modulus (σ varies) and by stress (E varies).

void figures_lambda(Context& cx) {
  const auto& ax = cx.ax;
  const BaseCase& b = cx.summary.base;
  const std::string cond = fmt::format("{}, {}, {} (table value nearest the paper's 0.75).", mesh_text(b),
                                       conc_text(b.concentration_kg_m2), tau_text(b.tau));
  for (const Quantity q : {Quantity::aperture, Quantity::conductivity}) {
    const bool ap = q == Quantity::aperture;
    const std::string id =
        ap ? "fig17_aperture_vs_lambda_by_modulus" : "fig18_conductivity_vs_lambda_by_modulus";
    const std::string title = fmt::format("Fig. {}: {} vs λ = E/σ by rock modulus", ap ? 17 : 18,
                                          ap ? "channel aperture" : "fracture conductivity");
    build(cx, id, title, [&](FigureData& f) -> std::optional<std::string> {
      if (ax.modulus_Pa.size() < 2) return needs("rock modulus", ax.modulus_Pa.size());
      if (ax.stress_Pa.size() < 2) return needs("closure stress", ax.stress_Pa.size());
      Panel p;
      p.title = fmt::format("{} vs λ by E", short_name(q));
      p.x_label = "λ = E/σ [-]";
      p.y_label = axis_label(q);
      for (const auto ie : spread(ax.modulus_Pa.size(), max_series)) {
        Series ser;
        ser.title = mod_text(ax.modulus_Pa[ie]);
        for (std::size_t k = ax.stress_Pa.size(); k-- > 0;) {  // increasing λ
          At a = base_at(b);
          a.E = ax.modulus_Pa[ie];
          a.sigma = ax.stress_Pa[k];
          add_point(f, ser, p.title, a, a.E / a.sigma, csv_name(q), evaluate(cx.s, a, q));
        }
        p.series.push_back(std::move(ser));
      }
      f.plot.panels.push_back(std::move(p));
      f.plot.columns = 1;
      f.caption = fmt::format(
          "Each curve keeps E fixed and runs over the table's closure stresses "
          "({}–{} MPa), so λ = E/σ rises as σ falls (the paper quotes σ = 41.4 MPa for this figure, which "
          "cannot vary λ at fixed E). {} {}{}",
          g(MPa(ax.stress_Pa.front())), g(MPa(ax.stress_Pa.back())), cond,
          ap ? "Aperture in mm." : "K in µm²·cm.",
          notes_text(cx, {Axis::mesh, Axis::concentration, Axis::tau}));
      return std::nullopt;
    });
  }
  for (const Quantity q : {Quantity::aperture, Quantity::conductivity}) {
    const bool ap = q == Quantity::aperture;
    const std::string id =
        ap ? "fig19_aperture_vs_lambda_by_stress" : "fig20_conductivity_vs_lambda_by_stress";
    const std::string title = fmt::format("Fig. {}: {} vs λ = E/σ by closure stress", ap ? 19 : 20,
                                          ap ? "channel aperture" : "fracture conductivity");
    build(cx, id, title, [&](FigureData& f) -> std::optional<std::string> {
      if (ax.modulus_Pa.size() < 2) return needs("rock modulus", ax.modulus_Pa.size());
      if (ax.stress_Pa.size() < 2) return needs("closure stress", ax.stress_Pa.size());
      Panel p;
      p.title = fmt::format("{} vs λ by σ", short_name(q));
      p.x_label = "λ = E/σ [-]";
      p.y_label = axis_label(q);
      for (const auto is : spread(ax.stress_Pa.size(), 5)) {
        Series ser;
        ser.title = stress_text(ax.stress_Pa[is]);
        for (const double E : ax.modulus_Pa) {
          At a = base_at(b);
          a.E = E;
          a.sigma = ax.stress_Pa[is];
          add_point(f, ser, p.title, a, a.E / a.sigma, csv_name(q), evaluate(cx.s, a, q));
        }
        p.series.push_back(std::move(ser));
      }
      f.plot.panels.push_back(std::move(p));
      f.plot.columns = 1;
      f.caption =
          fmt::format("Each curve keeps σ fixed and runs over the table's rock moduli ({}–{} GPa). {} {}{}",
                      g(GPa(ax.modulus_Pa.front())), g(GPa(ax.modulus_Pa.back())), cond,
                      ap ? "Aperture in mm." : "K in µm²·cm.",
                      notes_text(cx, {Axis::mesh, Axis::concentration, Axis::tau}));
      return std::nullopt;
    });
  }
}

// ---------------------------------------------------------------------------------------------------
// Fig. 23: K(τ) for several λ, one panel per rock modulus.

std::vector<double> tau_grid(const surrogate::Axes& ax) {
  std::vector<double> t;
  const double lo = ax.tau.front(), hi = ax.tau.back();
  for (std::size_t i = 0; i < tau_curve_points; ++i) {
    t.push_back(lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(tau_curve_points - 1));
  }
  t.back() = hi;
  return t;
}

void figure_23(Context& cx) {
  const auto& ax = cx.ax;
  const BaseCase& b = cx.summary.base;
  const std::string title = "Fig. 23: fracture conductivity vs τ for several λ, one panel per rock modulus";
  build(cx, "fig23_conductivity_vs_tau_by_lambda", title, [&](FigureData& f) -> std::optional<std::string> {
    if (ax.tau.size() < 2) return needs("τ", ax.tau.size());
    if (ax.stress_Pa.size() < 2) return needs("closure stress", ax.stress_Pa.size());
    const std::vector<double> candidates{50, 100, 150, 200, 275, 400, 600, 800, 1000, 1500, 2000, 3000, 5000};
    const auto taus = tau_grid(ax);
    std::string screen;
    for (const auto ie : spread(ax.modulus_Pa.size(), 4)) {
      const double E = ax.modulus_Pa[ie];
      const double lam_lo = E / ax.stress_Pa.back(), lam_hi = E / ax.stress_Pa.front();
      std::vector<double> in;
      for (const double l : candidates)
        if (l >= lam_lo && l <= lam_hi) in.push_back(l);
      std::vector<double> lams;
      for (const auto k : spread(in.size(), max_series)) lams.push_back(in[k]);
      const bool has_screen = std::find(in.begin(), in.end(), lambda_screen) != in.end();
      if (has_screen && std::find(lams.begin(), lams.end(), lambda_screen) == lams.end()) {
        lams.push_back(lambda_screen);
        std::sort(lams.begin(), lams.end());
      }
      if (lams.empty()) lams = {lam_lo, lam_hi};  // no round λ in range: use the range's ends
      Panel p;
      p.title = fmt::format("{} (λ {}–{})", mod_text(E), g(lam_lo), g(lam_hi));
      p.x_label = "Time ratio τ = t_p/t_f [-]";
      p.y_label = axis_label(Quantity::conductivity);
      for (const double lam : lams) {
        Series ser;
        ser.title = lam == lambda_screen ? "λ = 275 (screen)" : fmt::format("λ = {}", g(lam));
        ser.points = false;
        ser.dashed = lam == lambda_screen;
        for (const double t : taus) {
          const double sigma = std::clamp(E / lam, ax.stress_Pa.front(), ax.stress_Pa.back());
          const At a{b.mesh, b.d_ave_m, b.concentration_kg_m2, E, t, sigma};
          add_point(f, ser, p.title, a, t, "conductivity_um2_cm", evaluate(cx.s, a, Quantity::conductivity));
        }
        p.series.push_back(std::move(ser));
      }
      f.plot.panels.push_back(std::move(p));
      screen +=
          fmt::format(" {}: {}.", mod_text(E),
                      has_screen ? "λ = 275 drawn dashed" : "λ = 275 lies outside this panel's λ range");
    }
    f.caption = fmt::format(
        "σ = E/λ for each curve; {}, {}. The λ = 275 line is Schlumberger's (2012) screen below which "
        "channel fracturing is deemed unsuitable (paper §5.2).{} K in µm²·cm.{}",
        mesh_text(b), conc_text(b.concentration_kg_m2), screen,
        notes_text(cx, {Axis::mesh, Axis::concentration}));
    return std::nullopt;
  });
}

// ---------------------------------------------------------------------------------------------------
// Per-well K(τ) panels.

void figure_wells(Context& cx, std::span<const wells::Well> wells) {
  if (wells.empty()) return;
  const std::string title = "Wells: conductivity vs τ per well with band and pumped τ";
  build(cx, "wells_conductivity_vs_tau", title, [&](FigureData& f) -> std::optional<std::string> {
    if (cx.ax.tau.size() < 2) return needs("τ", cx.ax.tau.size());
    std::string details;
    for (const auto& w : wells) {
      design::Result r;
      try {
        r = design::design_well(cx.s, w, cx.design_options);
      } catch (const surrogate::OutOfTable& e) {
        cx.summary.notes.push_back(fmt::format("Well {} left out of the wells figure: {}", w.id, e.what()));
        continue;
      } catch (const std::invalid_argument& e) {
        cx.summary.notes.push_back(fmt::format("Well {} left out of the wells figure: {}", w.id, e.what()));
        continue;
      }
      const auto& c = r.conditions;
      Panel p;
      p.title = fmt::format("{} ({}, {}, {}, {})", w.id, c.mesh, stress_text(c.stress_Pa),
                            mod_text(c.modulus_Pa), conc_text(c.concentration_kg_m2));
      p.x_label = "Time ratio τ = t_p/t_f [-]";
      p.y_label = axis_label(Quantity::conductivity);
      const double d_ave =
          cx.s.d_ave_m(Query{c.mesh, c.concentration_kg_m2, c.modulus_Pa, std::nullopt, 1.0, c.stress_Pa});
      Series ser;
      ser.title = "K(τ)";
      ser.points = false;
      for (const auto& pt : r.curve) {
        const At a{c.mesh, d_ave, c.concentration_kg_m2, c.modulus_Pa, pt.tau, c.stress_Pa};
        add_point(f, ser, p.title, a, pt.tau, "conductivity_um2_cm", units::um2_cm_from_m3(pt.k.K));
      }
      p.series.push_back(std::move(ser));
      p.bands.push_back({r.band_lo, r.band_hi, fmt::format("K ≥ {} K*", g(cx.o.band_fraction))});
      p.markers.push_back({r.tau_star, fmt::format("τ* = {}", g(r.tau_star))});
      const At a{c.mesh, d_ave, c.concentration_kg_m2, c.modulus_Pa, r.tau_star, c.stress_Pa};
      f.rows.push_back({p.title, w.id, a, "tau_star", r.tau_star});
      f.rows.push_back({p.title, w.id, a, "K_star_um2_cm", units::um2_cm_from_m3(r.K_star_m3)});
      f.rows.push_back({p.title, w.id, a, "band_lo", r.band_lo});
      f.rows.push_back({p.title, w.id, a, "band_hi", r.band_hi});
      details += fmt::format(" {}: τ* = {}, band [{}, {}]", w.id, g(r.tau_star), g(r.band_lo), g(r.band_hi));
      if (r.tau_pumped) {
        p.markers.push_back({*r.tau_pumped, fmt::format("pumped τ = {}", g(*r.tau_pumped))});
        f.rows.push_back({p.title, w.id, a, "tau_pumped", *r.tau_pumped});
        details += fmt::format(", pumped τ = {} ({} the band)", g(*r.tau_pumped),
                               r.pumped_in_band.value_or(false) ? "inside" : "outside");
      }
      details += ".";
      if (!w.concentration_kg_m2) details += fmt::format(" ({}: no concentration given, 8 kg/m² used)", w.id);
      f.plot.panels.push_back(std::move(p));
    }
    if (f.plot.panels.empty()) return std::string("no well lies inside the table (see the notes)");
    f.caption = fmt::format(
        "Each panel: K(τ) at the well's closure stress, rock modulus, mesh and concentration from the "
        "surrogate and Eqs. 5–12; shaded: the τ band where K ≥ {} K(τ*) (design::design_well); dashed lines: "
        "τ* and the pumped τ = t_p/t_f where the well file gives them. K in µm²·cm.{}",
        g(cx.o.band_fraction), details);
    return std::nullopt;
  });
}

// ---------------------------------------------------------------------------------------------------
// Sensitivity: tornado and Sobol.

struct Factor {
  std::string name;
  std::string unit;
  double scale;              // SI → display
  std::vector<double> axis;  // table values (SI)
  double base;
  std::function<void(At&, double)> set;
};

std::vector<Factor> factors(const surrogate::Axes& ax, const BaseCase& b) {
  std::vector<double> d;
  for (const auto& m : ax.mesh) d.push_back(m.d_ave_m);
  return {
      {"σ", "MPa", 1e-6, ax.stress_Pa, b.stress_Pa, [](At& a, double v) { a.sigma = v; }},
      {"E", "GPa", 1e-9, ax.modulus_Pa, b.modulus_Pa, [](At& a, double v) { a.E = v; }},
      {"d_ave", "mm", 1e3, d, b.d_ave_m, [](At& a, double v) { a.d_ave_m = v; }},
      {"c", "kg/m²", 1.0, ax.concentration_kg_m2, b.concentration_kg_m2, [](At& a, double v) { a.c = v; }},
  };
}

void sensitivity_tornado(Context& cx) {
  const BaseCase& b = cx.summary.base;
  const std::string title = "Sensitivity: tornado of K* and τ* around the base point";
  build(cx, "sensitivity_tornado", title, [&](FigureData& f) -> std::optional<std::string> {
    if (cx.ax.tau.size() < 2) return needs("τ", cx.ax.tau.size());
    At base = base_at(b);
    base.mesh.clear();  // the mesh moves through d_ave
    const Optimum o0 = optimum(cx.s, query(base));
    f.rows.push_back({"base", "base", base, "K_star_um2_cm", units::um2_cm_from_m3(o0.K_star_m3)});
    f.rows.push_back({"base", "base", base, "tau_star", o0.tau_star});
    Panel pk, pt;
    pk.title = "K* change";
    pk.x_label = "Change of K* from the base point [%]";
    pk.y_label = "";
    pt.title = "τ* change";
    pt.x_label = "Change of τ* from the base point [%]";
    pt.y_label = "";
    pk.bar_titles = pt.bar_titles = {"factor low", "factor high"};
    std::string skipped;
    for (const auto& fac : factors(cx.ax, b)) {
      if (fac.axis.size() < 2) {
        skipped += fmt::format(" {} not varied (one table value).", fac.name);
        continue;
      }
      const double lo_edge = fac.axis.front(), hi_edge = fac.axis.back();
      const std::size_t ib = nearest(fac.axis, fac.base).index;
      struct Step {
        std::string label;
        double lo, hi;
        std::string note;
      };
      std::vector<Step> steps;
      {
        Step s{"±10 %", std::max(0.9 * fac.base, lo_edge), std::min(1.1 * fac.base, hi_edge), ""};
        if (s.lo > 0.9 * fac.base || s.hi < 1.1 * fac.base) s.note = "clamped to the table's range";
        steps.push_back(s);
      }
      {
        Step s{"± one table step", fac.axis[ib == 0 ? 0 : ib - 1],
               fac.axis[std::min(ib + 1, fac.axis.size() - 1)], ""};
        if (ib == 0 || ib + 1 == fac.axis.size())
          s.note = "base at the table edge: one side stays at the base";
        steps.push_back(s);
      }
      for (const auto& st : steps) {
        At lo = base, hi = base;
        fac.set(lo, st.lo);
        fac.set(hi, st.hi);
        const Optimum ol = optimum(cx.s, query(lo)), oh = optimum(cx.s, query(hi));
        const std::string row = fmt::format("{} {}", fac.name, st.label);
        TornadoRow tr{fac.name,     st.label,    st.lo,       st.hi,  ol.K_star_m3,
                      oh.K_star_m3, ol.tau_star, oh.tau_star, st.note};
        cx.summary.tornado.push_back(tr);
        const auto pct = [](double v, double v0) { return 100.0 * (v - v0) / v0; };
        pk.bars.push_back({row, {pct(ol.K_star_m3, o0.K_star_m3), pct(oh.K_star_m3, o0.K_star_m3)}});
        pt.bars.push_back({row, {pct(ol.tau_star, o0.tau_star), pct(oh.tau_star, o0.tau_star)}});
        for (const auto& [at, o, side] : {std::tuple{lo, ol, "low"}, std::tuple{hi, oh, "high"}}) {
          const std::string series = fmt::format("{} {}", row, side);
          f.rows.push_back({"K* change", series, at, "K_star_um2_cm", units::um2_cm_from_m3(o.K_star_m3)});
          f.rows.push_back({"K* change", series, at, "K_star_change_pct", pct(o.K_star_m3, o0.K_star_m3)});
          f.rows.push_back({"τ* change", series, at, "tau_star", o.tau_star});
          f.rows.push_back({"τ* change", series, at, "tau_star_change_pct", pct(o.tau_star, o0.tau_star)});
        }
      }
    }
    if (pk.bars.empty()) return std::string("no factor has ≥ 2 table values");
    f.plot.panels.push_back(std::move(pk));
    f.plot.panels.push_back(std::move(pt));
    f.plot.panel_height_px = 480;
    f.caption = fmt::format(
        "Base point: d_ave = {} mm ({}), {}, {}, {}: K* = {} µm²·cm at τ* = {}. Each factor is moved "
        "down and up by 10 % (clamped to the table's range) and by one table step, the others held; bars "
        "are the change of K* and τ* in % of the base value; K* = max over the table's τ range of K(τ), "
        "τ* its argmax (GSL Brent refinement of a τ scan). The mesh is moved through d_ave, interpolated "
        "between the table's meshes.{}{}",
        g(units::mm_from_m(b.d_ave_m)), b.mesh, conc_text(b.concentration_kg_m2), mod_text(b.modulus_Pa),
        stress_text(b.stress_Pa), g(units::um2_cm_from_m3(o0.K_star_m3)), g(o0.tau_star), skipped,
        notes_text(cx, {Axis::mesh, Axis::concentration, Axis::modulus, Axis::stress}));
    return std::nullopt;
  });
}

void sensitivity_sobol(Context& cx) {
  const auto& ax = cx.ax;
  const BaseCase& b = cx.summary.base;
  const std::string title = "Sensitivity: Sobol first-order and total indices";
  build(cx, "sensitivity_sobol", title, [&](FigureData& f) -> std::optional<std::string> {
    if (ax.tau.size() < 2) return needs("τ", ax.tau.size());
    // Inputs: the table axes with ≥ 2 values, uniform over their range; the mesh is a discrete input
    // (each table mesh equally likely).
    struct Input {
      std::string name;
      std::function<void(At&, double)> set;  // u ∈ [0, 1)
    };
    std::vector<Input> inputs;
    if (ax.mesh.size() >= 2) {
      inputs.push_back({"mesh", [&ax](At& a, double u) {
                          const auto n = ax.mesh.size();
                          const auto i =
                              std::min(static_cast<std::size_t>(u * static_cast<double>(n)), n - 1);
                          a.mesh = ax.mesh[i].label;
                          a.d_ave_m = ax.mesh[i].d_ave_m;
                        }});
    }
    const auto uniform = [](const std::vector<double>& axis, double u) {
      return axis.front() + u * (axis.back() - axis.front());
    };
    if (ax.concentration_kg_m2.size() >= 2)
      inputs.push_back({"c", [&](At& a, double u) { a.c = uniform(ax.concentration_kg_m2, u); }});
    if (ax.modulus_Pa.size() >= 2)
      inputs.push_back({"E", [&](At& a, double u) { a.E = uniform(ax.modulus_Pa, u); }});
    if (ax.stress_Pa.size() >= 2)
      inputs.push_back({"σ", [&](At& a, double u) { a.sigma = uniform(ax.stress_Pa, u); }});
    if (inputs.empty()) return std::string("no axis other than τ has ≥ 2 values");
    std::vector<std::string> names;
    for (const auto& in : inputs) names.push_back(in.name);

    const auto point = [&](std::span<const double> u) {
      At a = base_at(b);
      for (std::size_t i = 0; i < inputs.size(); ++i) inputs[i].set(a, u[i]);
      return a;
    };
    const auto guarded = [](const std::function<double()>& fn) {
      try {
        return fn();
      } catch (const surrogate::OutOfTable&) {
        return std::numeric_limits<double>::quiet_NaN();  // a table hole: the row is dropped
      }
    };
    const UnitModel k_star = [&](std::span<const double> u) {
      return guarded([&] { return units::um2_cm_from_m3(optimum(cx.s, query(point(u))).K_star_m3); });
    };
    const UnitModel k_fixed = [&](std::span<const double> u) {
      return guarded([&] { return units::um2_cm_from_m3(conductivity_m3(cx.s, query(point(u)))); });
    };
    const std::string fixed_name = fmt::format("K at τ = {}", g(b.tau));
    const std::vector<std::pair<std::string, const UnitModel*>> outputs{{"K*", &k_star},
                                                                        {fixed_name, &k_fixed}};
    for (const auto& [name, model] : outputs) {
      SobolReport rep{name, names,
                      sobol_indices(*model, inputs.size(), cx.o.sobol_samples, cx.o.sobol_tolerance)};
      Panel p;
      p.title =
          fmt::format("{} ({} rows, change N→2N {})", name, 2 * cx.o.sobol_samples, g(rep.result.max_change));
      p.x_label = "Sobol index [-]";
      p.bar_titles = {"first order S_i", "total ST_i"};
      for (std::size_t i = 0; i < names.size(); ++i) {
        p.bars.push_back({names[i], {rep.result.at_2n.first_order[i], rep.result.at_2n.total[i]}});
        for (const auto* e : {&rep.result.at_n, &rep.result.at_2n}) {
          const std::string series = fmt::format("{} N={}", names[i], e->samples);
          f.rows.push_back({name, series, std::nullopt, "S1", e->first_order[i]});
          f.rows.push_back({name, series, std::nullopt, "ST", e->total[i]});
        }
      }
      f.rows.push_back({name, "convergence", std::nullopt, "max_change", rep.result.max_change});
      f.plot.panels.push_back(std::move(p));
      cx.summary.sobol.push_back(std::move(rep));
    }
    f.caption = fmt::format(
        "Inputs uniform over the table's domain (mesh: each table mesh equally likely; c, E, σ: uniform "
        "between the first and last axis value; an axis with one value stays at it), τ optimised for K* "
        "and held at the base τ = {} for K at fixed τ. Saltelli (2010) first-order and Jansen total "
        "estimators on GSL Sobol quasi-random sample matrices A, B (N = {} and 2N = {} rows, N(d + 2) "
        "model runs each); bars show the 2N estimate. Convergence: max |index(2N) − index(N)| compared "
        "with the tolerance {} (see the tables below). K in µm²·cm.{}",
        g(b.tau), cx.o.sobol_samples, 2 * cx.o.sobol_samples, g(cx.o.sobol_tolerance),
        notes_text(cx, {Axis::tau}));
    return std::nullopt;
  });
}

// ---------------------------------------------------------------------------------------------------
// HTML.

std::string esc(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string axis_values(const std::vector<double>& v, double scale) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + g(v[i] * scale);
  return out;
}

void write_html(const fs::path& file, const Surrogate& s, const Summary& sum, const Options& o) {
  const auto& t = s.table();
  const auto& ax = t.axes;
  std::string h = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>chanfrac sensitivity report</title>
<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;line-height:1.4}img{max-width:100%;border:1px solid #ccc}
table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:2px 8px;text-align:right}th{background:#eee}
figure{margin:2em 0}figcaption{font-size:0.95em}.files{font-size:0.9em}</style></head><body>
<h1>Channel-fracturing sensitivity report</h1>
)";
  h += "<p>Generated by <code>chanfrac report</code> from a DEM response table through the surrogate "
       "(monotone interpolation of pillar porosity φ and channel aperture w_f) and the analytical model: "
       "k_p = d_ave² φ³ / (180 (1 − φ)²) (Eq. 6), k_f = w_f²/12 (Eq. 7), r/l = √(τ/(π(1+τ))) (Eq. 5), "
       "k_0 from Eq. 11, K = k_0 w_f (Eq. 12), λ = E/σ (Eq. 13). Conductivity in µm²·cm "
       "(1 µm²·cm = 33.24 mD·ft).</p>\n";
  h += "<h2>Table</h2>\n<ul>\n";
  const auto& p = t.provenance;
  h += fmt::format("<li>generator {}, commit {}, created {}</li>\n", esc(p.generator_version),
                   esc(p.git_commit), esc(p.created_utc));
  h += fmt::format("<li>rock model: {}; geometry: {}</li>\n", esc(p.rock_model), esc(p.geometry));
  std::string meshes;
  for (std::size_t i = 0; i < ax.mesh.size(); ++i) {
    meshes += fmt::format("{}{} (d_ave {} mm)", i ? ", " : "", ax.mesh[i].label, g(ax.mesh[i].d_ave_m * 1e3));
  }
  h += fmt::format("<li>mesh: {}</li>\n", esc(meshes));
  h += fmt::format("<li>concentration [kg/m²]: {}</li>\n", axis_values(ax.concentration_kg_m2, 1.0));
  h += fmt::format("<li>rock modulus E [GPa]: {}</li>\n", axis_values(ax.modulus_Pa, 1e-9));
  h += fmt::format("<li>time ratio τ [-]: {}</li>\n", axis_values(ax.tau, 1.0));
  h += fmt::format("<li>closure stress σ [MPa]: {}</li>\n</ul>\n", axis_values(ax.stress_Pa, 1e-6));
  const auto& b = sum.base;
  h += "<h2>Base case</h2>\n<p>";
  h +=
      esc(fmt::format("{} mesh (d_ave {} mm), {}, {}, {}, {}. The paper fixes 20/40 mesh, 8 kg/m², "
                      "E = 32 GPa and (for Figs. 17–18) σ = 41.4 MPa; it does not state τ for its stress and "
                      "λ figures, so the base τ is the table value nearest its optimum τ = 0.75, with the "
                      "channel cell's 10 mm pillar.",
                      b.mesh, g(b.d_ave_m * 1e3), conc_text(b.concentration_kg_m2), mod_text(b.modulus_Pa),
                      tau_text(b.tau), stress_text(b.stress_Pa)));
  for (const auto& n : b.notes) h += " " + esc(n);
  h += "</p>\n";
  if (!sum.notes.empty()) {
    h += "<h2>Notes</h2>\n<ul>\n";
    for (const auto& n : sum.notes) h += "<li>" + esc(n) + "</li>\n";
    h += "</ul>\n";
  }
  h += "<h2>Figures</h2>\n";
  for (const auto& f : sum.figures) {
    h += fmt::format(
        "<figure id=\"{0}\">\n<h3>{1}</h3>\n<a href=\"{0}.svg\"><img src=\"{0}.png\" alt=\"{1}\"></a>\n"
        "<figcaption>{2}</figcaption>\n<p class=\"files\">Files: <a href=\"{0}.png\">PNG</a> · "
        "<a href=\"{0}.svg\">SVG</a> · <a href=\"{0}.csv\">data (CSV, {3} rows)</a> · "
        "<a href=\"{0}.gp\">gnuplot script</a></p>\n</figure>\n",
        f.id, esc(f.title), esc(f.caption), f.rows);
  }
  if (!sum.tornado.empty()) {
    h += "<h2>Tornado values</h2>\n<table><tr><th>factor</th><th>step</th><th>low</th><th>high</th>"
         "<th>K* low [µm²·cm]</th><th>K* high [µm²·cm]</th><th>τ* low</th><th>τ* "
         "high</th><th>note</th></tr>\n";
    for (const auto& r : sum.tornado) {
      double scale = 1.0;
      std::string unit;
      if (r.factor == "σ")
        scale = 1e-6, unit = " MPa";
      else if (r.factor == "E")
        scale = 1e-9, unit = " GPa";
      else if (r.factor == "d_ave")
        scale = 1e3, unit = " mm";
      else
        unit = " kg/m²";
      h += fmt::format(
          "<tr><td>{}</td><td>{}</td><td>{}{}</td><td>{}{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
          "<td>{}</td></tr>\n",
          esc(r.factor), esc(r.step), g(r.low_value * scale), esc(unit), g(r.high_value * scale), esc(unit),
          g(units::um2_cm_from_m3(r.K_star_low_m3)), g(units::um2_cm_from_m3(r.K_star_high_m3)),
          g(r.tau_star_low), g(r.tau_star_high), esc(r.note));
    }
    h += "</table>\n";
  }
  for (const auto& sr : sum.sobol) {
    const auto& r = sr.result;
    h += fmt::format("<h2>Sobol indices of {}</h2>\n", esc(sr.output));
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
    h += fmt::format(
        "</table>\n<p>Mean {} = {:.4g} µm²·cm, variance {:.4g} (µm²·cm)² over the 2N sample.</p>\n",
        esc(sr.output), r.at_2n.mean, r.at_2n.variance);
  }
  h += "<h2>Skipped figures</h2>\n";
  if (sum.skipped.empty()) {
    h += "<p>None: the table has every axis each figure needs.</p>\n";
  } else {
    h += "<ul>\n";
    for (const auto& sk : sum.skipped) {
      h += fmt::format("<li id=\"{}\"><b>{}</b>: skipped, {}</li>\n", sk.id, esc(sk.title), esc(sk.reason));
    }
    h += "</ul>\n";
  }
  h += fmt::format("<p>Band fraction f = {}. Figures drawn by gnuplot (pngcairo, svg).</p>\n</body></html>\n",
                   g(o.band_fraction));
  std::ofstream f(file, std::ios::binary);
  f << h;
  if (!f) throw std::runtime_error(fmt::format("report: cannot write {}", file.string()));
}

BaseCase choose_base(const surrogate::Axes& ax, AxisNotes& notes) {
  BaseCase b;
  std::size_t im = 0;
  bool found = false;
  for (std::size_t i = 0; i < ax.mesh.size(); ++i) {
    if (ax.mesh[i].label == paper_mesh) im = i, found = true;
  }
  if (!found) {
    for (std::size_t i = 1; i < ax.mesh.size(); ++i) {
      if (std::abs(ax.mesh[i].d_ave_m - paper_d_ave_m) < std::abs(ax.mesh[im].d_ave_m - paper_d_ave_m))
        im = i;
    }
    b.notes.push_back(fmt::format("No 20/40 mesh in the table: {} (d_ave {} mm) used.", ax.mesh[im].label,
                                  g(ax.mesh[im].d_ave_m * 1e3)));
    notes[static_cast<std::size_t>(Axis::mesh)] = b.notes.back();
  }
  b.mesh = ax.mesh[im].label;
  b.d_ave_m = ax.mesh[im].d_ave_m;
  const auto pick = [&b, &notes](Axis which, const std::vector<double>& axis, double want, double scale,
                                 const char* what, const char* unit) {
    const Pick p = nearest(axis, want);
    if (!p.exact) {
      b.notes.push_back(fmt::format("{} {}{} requested, table value {}{} used.", what, g(want * scale), unit,
                                    g(p.value * scale), unit));
      notes[static_cast<std::size_t>(which)] = b.notes.back();
    }
    return p.value;
  };
  b.concentration_kg_m2 =
      pick(Axis::concentration, ax.concentration_kg_m2, paper_concentration, 1.0, "c =", " kg/m²");
  b.modulus_Pa = pick(Axis::modulus, ax.modulus_Pa, paper_modulus_Pa, 1e-9, "E =", " GPa");
  b.tau = pick(Axis::tau, ax.tau, paper_tau, 1.0, "τ =", "");
  b.stress_Pa = pick(Axis::stress, ax.stress_Pa, paper_stress_Pa, 1e-6, "σ =", " MPa");
  return b;
}

// Brent maximisation of K(τ) on [a, c] around b (GSL), −K minimised.
struct BrentData {
  const Surrogate* s;
  Query q;
};

double minus_k(double tau, void* p) {
  auto* d = static_cast<BrentData*>(p);
  Query q = d->q;
  q.tau = tau;
  try {
    return -conductivity_m3(*d->s, q);
  } catch (...) {
    return std::numeric_limits<double>::infinity();  // never let an exception cross the GSL frame
  }
}

struct MinimizerDeleter {
  void operator()(gsl_min_fminimizer* m) const { gsl_min_fminimizer_free(m); }
};

}  // namespace

double conductivity_m3(const Surrogate& s, const Query& q) {
  const double phi = s.evaluate(Field::porosity, q).value;
  const double w = s.evaluate(Field::channel_aperture, q).value;
  return model::evaluate(phi, w, s.d_ave_m(q), model::r_over_l_from_tau(q.tau)).K;
}

Optimum optimum(const Surrogate& s, const Query& q0) {
  const auto& taus = s.table().axes.tau;
  if (taus.size() < 2) {
    throw std::invalid_argument(
        fmt::format("report: τ* needs ≥ 2 τ values in the table, it has {}", taus.size()));
  }
  std::vector<double> grid;
  for (std::size_t i = 0; i < taus.size(); ++i) {
    if (i) grid.push_back(0.5 * (taus[i - 1] + taus[i]));
    grid.push_back(taus[i]);
  }
  Query q = q0;
  std::vector<double> K(grid.size());
  std::size_t best = 0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    q.tau = grid[i];
    K[i] = conductivity_m3(s, q);
    if (K[i] > K[best]) best = i;
  }
  if (best == 0 || best + 1 == grid.size() || !(K[best] > K[best - 1]) || !(K[best] > K[best + 1])) {
    return {grid[best], K[best]};
  }
  BrentData data{&s, q0};
  gsl_function fn{&minus_k, &data};
  std::unique_ptr<gsl_min_fminimizer, MinimizerDeleter> m(gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent));
  if (!m) throw std::runtime_error("report: gsl_min_fminimizer_alloc failed");
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  int status = gsl_min_fminimizer_set_with_values(m.get(), &fn, grid[best], -K[best], grid[best - 1],
                                                  -K[best - 1], grid[best + 1], -K[best + 1]);
  for (int iter = 0; status == GSL_SUCCESS && iter < 100; ++iter) {
    status = gsl_min_fminimizer_iterate(m.get());
    if (status != GSL_SUCCESS) break;
    const double a = gsl_min_fminimizer_x_lower(m.get()), c = gsl_min_fminimizer_x_upper(m.get());
    if (gsl_min_test_interval(a, c, 1e-7, 0.0) == GSL_SUCCESS) break;
  }
  gsl_set_error_handler(old);
  const double t = gsl_min_fminimizer_x_minimum(m.get());
  const double k = -gsl_min_fminimizer_f_minimum(m.get());
  if (status != GSL_SUCCESS || !(k >= K[best])) return {grid[best], K[best]};
  return {t, k};
}

Summary write_report(const Surrogate& s, std::span<const wells::Well> wells, const fs::path& dir,
                     const Options& options) {
  if (!(options.band_fraction > 0.0 && options.band_fraction < 1.0)) {
    throw std::invalid_argument(
        fmt::format("report: band_fraction = {} outside (0, 1)", options.band_fraction));
  }
  if (options.sobol_samples < 8) {
    throw std::invalid_argument(fmt::format("report: sobol_samples = {} must be ≥ 8", options.sobol_samples));
  }
  if (!(options.sobol_tolerance > 0.0)) {
    throw std::invalid_argument(
        fmt::format("report: sobol_tolerance = {} must be > 0", options.sobol_tolerance));
  }
  fs::create_directories(dir);
  Summary summary;
  const auto& ax = s.table().axes;
  AxisNotes notes;
  summary.base = choose_base(ax, notes);
  design::Options dopt;
  dopt.band_fraction = options.band_fraction;
  Context cx{s, ax, options, dir, summary, dopt, notes};
  figures_vs_stress(cx);
  figure_16(cx);
  figures_lambda(cx);
  figure_23(cx);
  figure_wells(cx, wells);
  sensitivity_tornado(cx);
  sensitivity_sobol(cx);
  write_html(dir / "index.html", s, summary, options);
  return summary;
}

}  // namespace chanfrac::report
