// Shared pieces of the figure builders (see figure.hpp): nearest table values, points, quantities, the
// CSV beside each figure, captions.
#include "report/figure.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <utility>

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

void emit(Context& cx, FigureData f) {
  write_csv(cx.dir / (f.id + ".csv"), cx.s, f.rows);
  f.plot.title = f.title;
  render(f.plot, cx.dir, f.id, cx.o.gnuplot);
  cx.summary.figures.push_back({f.id, f.title, f.caption, f.rows.size()});
}

void skip(Context& cx, const std::string& id, const std::string& title, const std::string& reason) {
  cx.summary.skipped.push_back({id, title, reason});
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

double evaluate(const Surrogate& s, const At& a, Quantity q) {
  const Query qq = query(a);
  switch (q) {
    case Quantity::porosity:
      return s.evaluate(Field::porosity, qq).value;
    case Quantity::aperture:
      return units::mm_from_m(s.evaluate(Field::channel_aperture, qq).value);
    case Quantity::conductivity:
      return units::um2_cm_from_m3(design::conductivity_m3(s, qq));
    case Quantity::failures:
      return s.evaluate(Field::tensile_failures, qq).value + s.evaluate(Field::shear_failures, qq).value;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

void add_point(FigureData& f, Series& ser, const std::string& panel, const At& at, double x,
               const std::string& q, double value) {
  ser.x.push_back(x);
  ser.y.push_back(value);
  f.rows.push_back({panel, ser.title, at, q, value});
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
