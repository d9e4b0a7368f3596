#pragma once
// Figures drawn by gnuplot: a Plot (panels of line series, shaded bands, vertical markers, horizontal bar
// groups) becomes a self-contained gnuplot script <stem>.gp (data inline as datablocks) which is run once
// to write <stem>.png (terminal pngcairo) and <stem>.svg (terminal svg). Nothing is drawn by hand.
// Axis values are plotted as given: the caller converts to display units (MPa, mm, µm²·cm) and names
// them in the axis labels.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace chanfrac::report {

/// A line through (x[i], y[i]); x and y have the same length (≥ 1).
struct Series {
  std::string title;
  std::vector<double> x;
  std::vector<double> y;
  bool points = true;   ///< draw point symbols
  bool dashed = false;  ///< dashed line (used to single out a reference line, e.g. λ = 275)
  bool line = true;     ///< false: symbols only (e.g. the τ* of each curve)
  std::string colour;   ///< "#rrggbb" (e.g. the paper's pink and blue bond failures); empty: by series index
  /// Error bars (each empty, or of the length of x): y_lo/y_hi vertical, x_lo/x_hi horizontal, drawn in
  /// the series' colour without a legend entry (e.g. the seed spread of a node, an interval on τ*).
  std::vector<double> y_lo, y_hi, x_lo, x_hi;
  bool has_y_errors() const { return !y_lo.empty(); }
  bool has_x_errors() const { return !x_lo.empty(); }
};

/// A shaded interval x ∈ [lo, hi] across the whole panel height (e.g. a τ band).
struct Band {
  double lo;
  double hi;
  std::string label;
};

/// A vertical line at x (e.g. τ* or a pumped τ), labelled near the top.
struct Marker {
  double x;
  std::string label;
};

/// One row of a horizontal bar chart: one bar per entry of values, each from 0 to the value.
struct BarRow {
  std::string label;
  std::vector<double> values;
};

struct Panel {
  std::string title;
  std::string x_label;  ///< with the unit, e.g. "Closure stress σ [MPa]"
  std::string y_label;
  std::vector<Series> series;  ///< line plot (ignored when bars is non-empty)
  std::vector<Band> bands;
  std::vector<Marker> markers;
  std::vector<std::string> bar_titles;  ///< legend of the bars within a row (size = values per row)
  std::vector<BarRow> bars;             ///< horizontal bar chart, rows top to bottom
  /// Logarithmic y axis: non-positive values (e.g. K = 0 of a closed fracture) are left out of the
  /// drawing (written as NaN), and so is a lower error bar ≤ 0; the caller says so in the caption.
  bool log_y = false;
};

/// True if the panel's positive y values (error bars included) span a factor ≥ `factor`: the rule the
/// report uses for a log K axis (two decades or more by default).
bool spans_decades(const Panel& p, double factor = 100.0);

/// True if the panel has a y value ≤ 0 (which a log axis leaves out).
bool has_non_positive(const Panel& p);

struct Plot {
  std::string title;
  std::vector<Panel> panels;
  int columns = 2;           ///< panels per row (the layout has ceil(panels / columns) rows)
  int panel_width_px = 620;  ///< size of one panel in the PNG; the SVG uses the same size
  int panel_height_px = 440;
};

/// gnuplot failed (missing program, bad script); the message holds gnuplot's stderr.
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The gnuplot script that draws `plot` to <stem>.png and <stem>.svg (file names relative to the
/// script's folder, so the script can be re-run from there). Throws std::invalid_argument for an empty
/// plot, a panel without data or series with mismatched x/y lengths (or error-bar lengths) or non-finite
/// values.
std::string gnuplot_script(const Plot& plot, const std::string& stem);

/// Write <dir>/<stem>.gp and run `gnuplot_exe` on it in `dir`, producing <dir>/<stem>.png and .svg.
/// Throws PlotError if gnuplot exits non-zero or an image is missing afterwards.
void render(const Plot& plot, const std::filesystem::path& dir, const std::string& stem,
            const std::string& gnuplot_exe = "gnuplot");

}  // namespace chanfrac::report
