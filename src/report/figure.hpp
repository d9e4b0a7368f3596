#pragma once
// Internal to the report library: what the figure builders share. A figure is built as its plot and its
// CSV rows together (add_point), so every plotted value has a row with its full conditions; `build` runs a
// builder and turns a table hole into a skipped figure. The builders live by role in figures_stress.cpp
// (Figs. 10–15, 17–20), figures_tau.cpp (Figs. 16, 23, wells), sensitivity.cpp (tornado, Sobol) and
// html.cpp (the page); every K, τ* and band comes from design (design/design.hpp).
#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "design/design.hpp"
#include "report/plot.hpp"
#include "report/report.hpp"

namespace chanfrac::report::detail {

// The paper's conditions (§4): 20/40 mesh, 8 kg/m², E = 32 GPa, σ = 41.4 MPa for the λ figures; τ = 0.75
// is the paper's optimum (§4.3), used as the base τ.
inline constexpr const char* paper_mesh = "20/40";
inline constexpr double paper_concentration = 8.0;
inline constexpr double paper_modulus_Pa = 32e9;
inline constexpr double paper_tau = 0.75;
inline constexpr double paper_stress_Pa = 41.4e6;

inline constexpr std::size_t max_series = 6;  // curves per panel
inline constexpr std::size_t tau_curve_points = 41;

struct Pick {
  std::size_t index;
  double value;
  bool exact;
};

/// The axis value nearest `want`.
Pick nearest(const std::vector<double>& axis, double want);

/// Up to m indices of [0, n) spread evenly, first and last included.
std::vector<std::size_t> spread(std::size_t n, std::size_t m);

std::string g(double v);  ///< "{:.4g}"
double MPa(double Pa);
double GPa(double Pa);

/// Full conditions of one value. mesh empty ⇒ the point is given by its mesh coordinate alone.
struct At {
  std::string mesh;
  double d_ave_m;  ///< the table's mesh coordinate (its mesh_d_ave); the CSV prints the sieve d_ave
  double c;
  double E;
  double tau;
  double sigma;
};

surrogate::Query query(const At& a);

// Display units (Options::units, design's OutUnits): K in µm²·cm (SI) or mD·ft (field), stress in MPa or
// psi, modulus in GPa or Mpsi, concentration in kg/m² or lb/ft², aperture in mm or in.
const char* K_unit(const design::OutUnits& u);  ///< "µm²·cm" or "mD·ft"
std::string K_key(const design::OutUnits& u);   ///< "um2_cm" or "mD_ft" (CSV quantity names)
double K_shown(const design::OutUnits& u, double K_m3);
const char* stress_unit(const design::OutUnits& u);  ///< "MPa" or "psi"
const char* small_unit(const design::OutUnits& u);   ///< "mm" or "in"

enum class Quantity { porosity, aperture, conductivity, failures };
std::string csv_name(Quantity q, const design::OutUnits& u);
std::string axis_label(Quantity q, const design::OutUnits& u);
const char* short_name(Quantity q);

/// The quantity at a point, in display units (K by design::conductivity_m3).
double evaluate(const surrogate::Surrogate& s, const At& a, Quantity q, const design::OutUnits& u);

/// ± one standard deviation over the packing seeds of the quantity at a point that is a table node with
/// more than one seed (display units), as [lo, hi]; std::nullopt off the nodes or with one seed. K's range
/// is K at (φ − s_φ, w_f − s_w) and (φ + s_φ, w_f + s_w) through the model (K rises with both), bond
/// failures' the sum of the tensile and shear spreads.
std::optional<std::pair<double, double>> seed_range(const surrogate::Surrogate& s, const At& a, Quantity q,
                                                    const design::OutUnits& u);

struct Row {
  std::string panel;
  std::string series;
  std::optional<At> at;
  std::string quantity;
  double value;
};

struct Context;

struct FigureData {
  std::string id;
  std::string title;
  std::string caption;
  Plot plot;
  std::vector<Row> rows;
  std::string html;           ///< an HTML table of the figure's key values shown under it (may be empty)
  std::size_t not_drawn = 0;  ///< CSV rows with a non-finite value (closed cells), left out of the plot
};

/// One plotted value and its CSV row; a non-finite value (a closed cell's φ or w_f) gets its row but is
/// not drawn (FigureData::not_drawn; the caption says so).
void add_point(FigureData& f, Series& ser, const std::string& panel, const At& at, double x,
               const std::string& q, double value);

/// add_point of the quantity at `a` with its seed range as an error bar where the table stores one
/// (seed_range); returns whether it had one.
bool add_quantity(Context& cx, FigureData& f, Series& ser, const std::string& panel, const At& a, double x,
                  Quantity q);

/// A K panel on a log axis when its values span a decade or more (plot.hpp spans_decades); returns the
/// caption sentence that says so (empty for a linear axis).
std::string log_K_axis(Panel& p);

enum class Axis : int { mesh, concentration, modulus, tau, stress };

/// Base-case notes per axis: a figure quotes the notes of the axes it holds at the base value.
using AxisNotes = std::array<std::string, 5>;

struct Context {
  const surrogate::Surrogate& s;
  const surrogate::Axes& ax;
  const Options& o;
  const design::OutUnits& u;
  std::filesystem::path dir;
  Summary& summary;
  design::Options design_options;
  AxisNotes axis_notes;
  /// The sensitivity figures' optimiser settings: the design's, on a coarser τ grid (16 even points plus
  /// the table's τ nodes) and DIRECT-L budget (30): the BOBYQA polish still reaches each optimum, and the
  /// tornado and Sobol runs call design::optimum thousands of times.
  design::Options sensitivity_options = coarse(design_options);
  static design::Options coarse(design::Options o) {
    o.samples = 16;
    o.global_evaluations = 30;
    return o;
  }
};

/// The two steps a tornado moves a factor by around `base` on its table axis: "±10 %" (clamped to the
/// axis' range) and "± one table step" (the nodes either side of the node nearest `base`; at an axis
/// edge that side stays at the node), each with its note.
struct FactorStep {
  std::string label;
  double lo, hi;
  std::string note;
};
std::vector<FactorStep> factor_steps(const std::vector<double>& axis, double base);

/// Tornado order: largest |value| of a row on top (rows are drawn top to bottom in order).
void sort_by_effect(std::vector<BarRow>& rows);

/// Runs a figure builder (a reason ⇒ skipped), writes its CSV and images; a table hole (OutOfTable)
/// skips the figure with the surrogate's message.
void build(Context& cx, const std::string& id, const std::string& title,
           const std::function<std::optional<std::string>(FigureData&)>& fill);

std::string needs(const char* axis, std::size_t have);

// Captions.
std::string mesh_text(const BaseCase& b);
std::string conc_text(const design::OutUnits& u, double c);
std::string mod_text(const design::OutUnits& u, double E);
std::string tau_text(double t);
std::string stress_text(const design::OutUnits& u, double s);
/// The table-nearest notes of the axes a figure holds fixed, as a caption sentence (empty if none).
std::string notes_text(const Context& cx, std::initializer_list<Axis> fixed);

At base_at(const BaseCase& b);

// The builders, one group of figures each.
void figures_vs_stress(Context& cx);                                 ///< Figs. 10–15
void figures_lambda(Context& cx);                                    ///< Figs. 17–20
void figure_16(Context& cx);                                         ///< K(τ) by σ with τ* and band
void figure_23(Context& cx);                                         ///< K(τ) for several λ
void design_wells(Context& cx, std::span<const wells::Well> wells);  ///< Summary::wells (design_well)
void figure_wells(Context& cx);                                      ///< per-well K(τ) from Summary::wells
void figure_wells_tornado(Context& cx);  ///< Summary::well_tornado: τ, mesh, c around each well's τ_rec
void figure_api_steps(Context& cx);      ///< K at the API 2,000-psi steps
void paper_comparison(Context& cx);      ///< Summary::paper
void sensitivity_tornado(Context& cx);
void sensitivity_sobol(Context& cx);
void write_html(const std::filesystem::path& file, const surrogate::Surrogate& s, const Summary& sum,
                const Options& o);

// Sections of the page (html.cpp puts them in order).
std::string wells_summary_html(const Summary& sum, const Options& o);          ///< wells_summary.cpp
std::string paper_html(const Summary& sum);                                    ///< paper_diff.cpp
std::string well_tornado_html(const Summary& sum, const design::OutUnits& u);  ///< tornado_wells.cpp
std::string pump_schedule_html(const Summary& sum);                            ///< wells_summary.cpp

}  // namespace chanfrac::report::detail
