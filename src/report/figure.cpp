// Shared pieces of the figure builders (see figure.hpp): nearest table values, points, quantities, the
// CSV beside each figure, captions.
#include "report/figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <utility>

#include "model/conductivity.hpp"
#include "model/units.hpp"
#include "report/sobol.hpp"

namespace chanfrac::report::detail {

namespace fs = std::filesystem;
using surrogate::Field;
using surrogate::Query;
using surrogate::Surrogate;

namespace {

/// The sieve d_ave the analytical model used at the point (design::analytic_d_ave_m).
double sieve_d_ave_m(const Surrogate& s, const At& a) {
  if (a.mesh.empty()) return design::analytic_d_ave_m(s, a.d_ave_m);
  return design::analytic_d_ave_m(s, a.mesh);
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

void write_csv(const fs::path& file, const Surrogate& s, const std::vector<Row>& rows) {
  std::string out =
      "panel,series,mesh,d_ave_mm,table_d_ave_mm,concentration_kg_m2,modulus_GPa,tau,closure_stress_MPa,"
      "lambda,"
      "quantity,value\n";
  for (const auto& r : rows) {
    out += csv_field(r.panel) + "," + csv_field(r.series) + ",";
    if (r.at) {
      const At& a = *r.at;
      out += fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},", csv_field(a.mesh),
                         units::mm_from_m(sieve_d_ave_m(s, a)), units::mm_from_m(a.d_ave_m), a.c, GPa(a.E),
                         a.tau, MPa(a.sigma), a.E / a.sigma);
    } else {
      out += ",,,,,,,,";
    }
    out += fmt::format("{},{:.15g}\n", r.quantity, r.value);
  }
  std::ofstream f(file, std::ios::binary);
  f << out;
  if (!f) throw std::runtime_error(fmt::format("report: cannot write {}", file.string()));
}

void skip(Context& cx, const std::string& id, const std::string& title, const std::string& reason) {
  cx.summary.skipped.push_back({id, title, reason});
}

/// Leave out the series left empty by closed cells, then the panels left empty; false if none is left.
bool drop_empty(Plot& plot) {
  for (auto& p : plot.panels) {
    std::erase_if(p.series, [](const Series& s) { return s.x.empty(); });
  }
  std::erase_if(plot.panels, [](const Panel& p) { return p.series.empty() && p.bars.empty(); });
  return !plot.panels.empty();
}

void emit(Context& cx, FigureData f) {
  write_csv(cx.dir / (f.id + ".csv"), cx.s, f.rows);
  f.plot.title = f.title;
  if (!drop_empty(f.plot)) {
    skip(cx, f.id, f.title,
         "every value of this figure lies in a closed cell of the table (no open channel)");
    return;
  }
  if (f.not_drawn > 0) {
    f.caption += fmt::format(
        " {} value{} in closed cells of the table (the fracture closed: φ and w_f undefined) not drawn; the "
        "CSV lists them as NaN.",
        f.not_drawn, f.not_drawn > 1 ? "s" : "");
  }
  render(f.plot, cx.dir, f.id, cx.o.gnuplot);
  cx.summary.figures.push_back({f.id, f.title, f.caption, f.rows.size(), f.html});
}

}  // namespace

Pick nearest(const std::vector<double>& axis, double want) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < axis.size(); ++i) {
    if (std::abs(axis[i] - want) < std::abs(axis[best] - want)) best = i;
  }
  return {best, axis[best], std::abs(axis[best] - want) <= 1e-9 * std::abs(want)};
}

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

const char* K_unit(const design::OutUnits& u) { return u.field ? "mD·ft" : "µm²·cm"; }
std::string K_key(const design::OutUnits& u) { return u.field ? "mD_ft" : "um2_cm"; }
double K_shown(const design::OutUnits& u, double K_m3) {
  return u.field ? units::mD_ft_from_m3(K_m3) : units::um2_cm_from_m3(K_m3);
}
const char* stress_unit(const design::OutUnits& u) { return u.field ? "psi" : "MPa"; }
const char* small_unit(const design::OutUnits& u) { return u.field ? "in" : "mm"; }

std::string csv_name(Quantity q, const design::OutUnits& u) {
  switch (q) {
    case Quantity::porosity:
      return "porosity";
    case Quantity::aperture:
      return u.small_key("aperture");
    case Quantity::conductivity:
      return "conductivity_" + K_key(u);
    case Quantity::failures:
      return "bond_failures";
  }
  return "";
}

std::string axis_label(Quantity q, const design::OutUnits& u) {
  switch (q) {
    case Quantity::porosity:
      return "Pillar porosity φ [-]";
    case Quantity::aperture:
      return fmt::format("Channel aperture w_f [{}]", small_unit(u));
    case Quantity::conductivity:
      return fmt::format("Conductivity K [{}]", K_unit(u));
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

double evaluate(const Surrogate& s, const At& a, Quantity q, const design::OutUnits& u) {
  const Query qq = query(a);
  switch (q) {
    case Quantity::porosity:
      return s.evaluate(Field::porosity, qq).value;
    case Quantity::aperture:
      return u.small(s.evaluate(Field::channel_aperture, qq).value);
    case Quantity::conductivity:
      return K_shown(u, design::conductivity_m3(s, qq));
    case Quantity::failures:
      return s.evaluate(Field::tensile_failures, qq).value + s.evaluate(Field::shear_failures, qq).value;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

namespace {

/// The flat index of the table node at `a` (every coordinate a node value, the mesh by label or by its
/// coordinate), or std::nullopt.
std::optional<std::size_t> node_at(const surrogate::Table& t, const At& a) {
  const auto& ax = t.axes;
  std::optional<std::size_t> im;
  for (std::size_t i = 0; i < ax.mesh.size(); ++i) {
    if (a.mesh.empty() ? ax.mesh[i].d_ave_m == a.d_ave_m : ax.mesh[i].label == a.mesh) im = i;
  }
  const Pick c = nearest(ax.concentration_kg_m2, a.c), e = nearest(ax.modulus_Pa, a.E),
             ta = nearest(ax.tau, a.tau), st = nearest(ax.stress_Pa, a.sigma);
  if (!im || !c.exact || !e.exact || !ta.exact || !st.exact) return std::nullopt;
  const std::size_t flat = ax.index(*im, c.index, e.index, ta.index, st.index);
  if (!t.valid[flat] || t.seeds[flat] < 2) return std::nullopt;
  return flat;
}

}  // namespace

std::optional<std::pair<double, double>> seed_range(const Surrogate& s, const At& a, Quantity q,
                                                    const design::OutUnits& u) {
  const surrogate::Table& t = s.table();
  const auto flat = node_at(t, a);
  if (!flat) return std::nullopt;
  const auto mean = [&](Field f) { return t.values[static_cast<int>(f)][*flat]; };
  const auto sd = [&](Field f) { return t.spread[static_cast<int>(f)][*flat]; };
  switch (q) {
    case Quantity::porosity:
      return std::pair{mean(Field::porosity) - sd(Field::porosity),
                       mean(Field::porosity) + sd(Field::porosity)};
    case Quantity::aperture:
      return std::pair{u.small(mean(Field::channel_aperture) - sd(Field::channel_aperture)),
                       u.small(mean(Field::channel_aperture) + sd(Field::channel_aperture))};
    case Quantity::failures: {
      const double m = mean(Field::tensile_failures) + mean(Field::shear_failures);
      const double d = sd(Field::tensile_failures) + sd(Field::shear_failures);
      return std::pair{m - d, m + d};
    }
    case Quantity::conductivity: {
      const double d = sieve_d_ave_m(s, a), rl = model::r_over_l_from_tau(a.tau);
      const auto K = [&](double sign) {
        const double phi = std::clamp(mean(Field::porosity) + sign * sd(Field::porosity), 1e-6, 1.0 - 1e-6);
        const double w = std::max(mean(Field::channel_aperture) + sign * sd(Field::channel_aperture), 0.0);
        return K_shown(u, model::evaluate(phi, w, d, rl).K);
      };
      return std::pair{K(-1.0), K(1.0)};
    }
  }
  return std::nullopt;
}

bool add_quantity(Context& cx, FigureData& f, Series& ser, const std::string& panel, const At& a, double x,
                  Quantity q) {
  const double v = evaluate(cx.s, a, q, cx.u);
  add_point(f, ser, panel, a, x, csv_name(q, cx.u), v);
  if (!std::isfinite(v)) return false;
  auto r = seed_range(cx.s, a, q, cx.u);
  if (r && !(std::isfinite(r->first) && std::isfinite(r->second))) r.reset();
  // Error bars for every point of the series or none (plot.hpp): a point without a range gets a
  // zero-length bar, and the first point with one fills the earlier points' bars.
  const std::size_t n = ser.x.size();
  if (r && ser.y_lo.size() + 1 < n) {
    ser.y_lo.assign(ser.y.begin(), ser.y.end() - 1);
    ser.y_hi.assign(ser.y.begin(), ser.y.end() - 1);
  }
  if (r || !ser.y_lo.empty()) {
    ser.y_lo.push_back(r ? r->first : ser.y.back());
    ser.y_hi.push_back(r ? r->second : ser.y.back());
    if (r) {
      f.rows.push_back({panel, ser.title, a, csv_name(q, cx.u) + "_seed_lo", r->first});
      f.rows.push_back({panel, ser.title, a, csv_name(q, cx.u) + "_seed_hi", r->second});
    }
  }
  return r.has_value();
}

std::string log_K_axis(Panel& p) {
  if (!spans_decades(p)) return "";
  p.log_y = true;
  return has_non_positive(p) ? " K axis logarithmic (K spans two decades or more); K = 0 (closed fracture) "
                               "is not drawn on it."
                             : " K axis logarithmic (K spans two decades or more).";
}

void add_point(FigureData& f, Series& ser, const std::string& panel, const At& at, double x,
               const std::string& q, double value) {
  f.rows.push_back({panel, ser.title, at, q, value});
  if (!std::isfinite(value)) {  // a closed cell (NaN φ, w_f): in the CSV, not drawn
    ++f.not_drawn;
    return;
  }
  ser.x.push_back(x);
  ser.y.push_back(value);
}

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
  } catch (const TooFewFiniteRows& e) {
    skip(cx, id, title, fmt::format("the table's valid nodes are too few for this estimate: {}", e.what()));
    return;
  } catch (const std::invalid_argument& e) {  // the model refused a value (e.g. φ of a closed cell)
    skip(cx, id, title, fmt::format("the model cannot evaluate a point of this figure: {}", e.what()));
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
std::string conc_text(const design::OutUnits& u, double c) {
  return fmt::format("c = {} {}", g(u.conc(c)), u.field ? "lb/ft²" : "kg/m²");
}
std::string mod_text(const design::OutUnits& u, double E) {
  return fmt::format("E = {} {}", g(u.modulus(E)), u.field ? "Mpsi" : "GPa");
}
std::string tau_text(double t) { return fmt::format("τ = {}", g(t)); }
std::string stress_text(const design::OutUnits& u, double s) {
  return fmt::format("σ = {} {}", g(u.stress(s)), stress_unit(u));
}

std::string notes_text(const Context& cx, std::initializer_list<Axis> fixed) {
  std::string out;
  for (const Axis a : fixed) {
    const std::string& n = cx.axis_notes[static_cast<std::size_t>(a)];
    if (!n.empty()) out += " " + n;
  }
  return out.empty() ? out : " Table-nearest values:" + out;
}

At base_at(const BaseCase& b) {
  return {b.mesh, b.mesh_coordinate_m, b.concentration_kg_m2, b.modulus_Pa, b.tau, b.stress_Pa};
}

}  // namespace chanfrac::report::detail
