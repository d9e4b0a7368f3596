// gnuplot driver: generate one script per figure (data inline), run gnuplot once for PNG and SVG.
#include "report/plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace chanfrac::report {

namespace {

/// A gnuplot single-quoted string literal ('' stands for a quote inside).
std::string quote(const std::string& s) {
  std::string out = "'";
  for (const char ch : s) {
    if (ch == '\'')
      out += "''";
    else if (ch == '\n')
      out += ' ';
    else
      out += ch;
  }
  return out + "'";
}

/// A POSIX shell single-quoted word.
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (const char ch : s) {
    if (ch == '\'')
      out += "'\\''";
    else
      out += ch;
  }
  return out + "'";
}

double min_positive_y(const Panel& p) {
  double lo = std::numeric_limits<double>::infinity();
  for (const auto& s : p.series) {
    for (const double y : s.y)
      if (y > 0.0) lo = std::min(lo, y);
  }
  return lo;
}

std::string num(double v) { return fmt::format("{:.12g}", v); }

void check_finite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw std::invalid_argument(fmt::format("plot: {} is not finite ({})", what, v));
}

void check_errors(const Plot& plot, const Series& s, const std::vector<double>& lo,
                  const std::vector<double>& hi, const char* axis) {
  if (lo.empty() && hi.empty()) return;
  if (lo.size() != s.x.size() || hi.size() != s.x.size()) {
    throw std::invalid_argument(fmt::format("plot '{}': series '{}' has {} points but {} {}_lo and {} {}_hi",
                                            plot.title, s.title, s.x.size(), lo.size(), axis, hi.size(),
                                            axis));
  }
  for (std::size_t i = 0; i < lo.size(); ++i) {
    check_finite(lo[i], fmt::format("series '{}' {}_lo[{}]", s.title, axis, i));
    check_finite(hi[i], fmt::format("series '{}' {}_hi[{}]", s.title, axis, i));
  }
}

void check(const Plot& plot) {
  if (plot.panels.empty()) throw std::invalid_argument(fmt::format("plot '{}': no panels", plot.title));
  if (plot.columns < 1)
    throw std::invalid_argument(fmt::format("plot: columns = {} must be ≥ 1", plot.columns));
  for (const auto& p : plot.panels) {
    if (p.bars.empty() && p.series.empty()) {
      throw std::invalid_argument(fmt::format("plot '{}': panel '{}' has no data", plot.title, p.title));
    }
    for (const auto& s : p.series) {
      if (s.x.size() != s.y.size() || s.x.empty()) {
        throw std::invalid_argument(fmt::format("plot '{}': series '{}' has {} x and {} y values", plot.title,
                                                s.title, s.x.size(), s.y.size()));
      }
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        check_finite(s.x[i], fmt::format("series '{}' x[{}]", s.title, i));
        check_finite(s.y[i], fmt::format("series '{}' y[{}]", s.title, i));
      }
      check_errors(plot, s, s.y_lo, s.y_hi, "y");
      check_errors(plot, s, s.x_lo, s.x_hi, "x");
    }
    for (const auto& r : p.bars) {
      if (r.values.size() != p.bar_titles.size()) {
        throw std::invalid_argument(fmt::format("plot '{}': bar row '{}' has {} values for {} bar titles",
                                                plot.title, r.label, r.values.size(), p.bar_titles.size()));
      }
      for (std::size_t i = 0; i < r.values.size(); ++i) check_finite(r.values[i], "bar " + r.label);
    }
    for (const auto& b : p.bands) {
      check_finite(b.lo, "band lo");
      check_finite(b.hi, "band hi");
    }
    for (const auto& m : p.markers) check_finite(m.x, "marker " + m.label);
  }
}

std::string block_name(std::size_t panel, std::size_t series) {
  return fmt::format("$p{}s{}", panel, series);
}

/// Inline datablocks for every series and bar column.
void write_data(std::string& out, const Plot& plot) {
  for (std::size_t ip = 0; ip < plot.panels.size(); ++ip) {
    const Panel& p = plot.panels[ip];
    if (!p.bars.empty()) {
      const std::size_t rows = p.bars.size();
      const std::size_t k = p.bar_titles.size();
      const double h = 0.8 / static_cast<double>(k);
      for (std::size_t b = 0; b < k; ++b) {
        out += block_name(ip, b) + " << EOD\n";
        for (std::size_t r = 0; r < rows; ++r) {
          const double v = p.bars[r].values[b];
          const double y = static_cast<double>(rows - r) + 0.4 - h * (static_cast<double>(b) + 0.5);
          // boxxyerror: x y xlow xhigh ylow yhigh
          out += fmt::format("{} {} {} {} {} {}\n", num(v / 2.0), num(y), num(std::min(0.0, v)),
                             num(std::max(0.0, v)), num(y - 0.45 * h), num(y + 0.45 * h));
        }
        out += "EOD\n";
      }
      continue;
    }
    for (std::size_t is = 0; is < p.series.size(); ++is) {
      const Series& s = p.series[is];
      // On a log axis a value ≤ 0 cannot be drawn: NaN leaves the point out (and breaks the line there).
      const auto y = [&p](double v) { return p.log_y && !(v > 0.0) ? std::string("NaN") : num(v); };
      out += block_name(ip, is) + " << EOD\n";
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!s.has_x_errors() && !s.has_y_errors()) {
          out += fmt::format("{} {}\n", num(s.x[i]), y(s.y[i]));
          continue;
        }
        // x y xlow xhigh ylow yhigh; a missing error is the value itself, a lower bar ≤ 0 on a log axis too.
        const double ylo = s.has_y_errors() ? s.y_lo[i] : s.y[i];
        out += fmt::format(
            "{} {} {} {} {} {}\n", num(s.x[i]), y(s.y[i]), num(s.has_x_errors() ? s.x_lo[i] : s.x[i]),
            num(s.has_x_errors() ? s.x_hi[i] : s.x[i]), p.log_y && !(ylo > 0.0) ? y(s.y[i]) : num(ylo),
            y(s.has_y_errors() ? s.y_hi[i] : s.y[i]));
      }
      out += "EOD\n";
    }
  }
}

void write_panel(std::string& out, const Panel& p, std::size_t ip) {
  out += "unset object\nunset arrow\nunset label\nset autoscale\nset xtics autofreq\nset ytics autofreq\n";
  out += "unset logscale\nset format y\n";
  out += "set grid\nset key below horizontal samplen 2 height 1.5\n";
  out += fmt::format("set title {}\nset xlabel {}\nset ylabel {}\n", quote(p.title), quote(p.x_label),
                     quote(p.y_label));
  int object = 1;
  for (const auto& b : p.bands) {
    out += fmt::format(
        "set object {} rect from first {}, graph 0 to first {}, graph 1 behind fc rgb '#d6e6f5' fs solid 0.6 "
        "noborder\n",
        object++, num(std::min(b.lo, b.hi)), num(std::max(b.lo, b.hi)));
    if (!b.label.empty()) {
      out += fmt::format("set label {} at first {}, graph 0.04 center front\n", quote(b.label),
                         num(0.5 * (b.lo + b.hi)));
    }
  }
  for (std::size_t i = 0; i < p.markers.size(); ++i) {
    const auto& m = p.markers[i];
    out += fmt::format(
        "set arrow from first {0}, graph 0 to first {0}, graph 1 nohead dt 2 lw 1.5 "
        "lc rgb '#333333' front\n",
        num(m.x));
    out += fmt::format("set label {} at first {}, graph {} left offset 0.4,0 front\n", quote(m.label),
                       num(m.x), num(0.95 - 0.07 * static_cast<double>(i)));
  }
  if (!p.bars.empty()) {
    const std::size_t rows = p.bars.size();
    std::string tics;
    for (std::size_t r = 0; r < rows; ++r) {
      // A tic label is a format string to gnuplot: a literal % is written %%.
      std::string label;
      for (const char ch : p.bars[r].label) label += ch == '%' ? std::string("%%") : std::string(1, ch);
      tics += fmt::format("{}{} {}", r ? ", " : "", quote(label), rows - r);
    }
    out += fmt::format("set ytics ({})\nset yrange [0.4:{}]\nset grid noytics\n", tics,
                       num(static_cast<double>(rows) + 0.6));
    out += "set arrow from first 0, graph 0 to first 0, graph 1 nohead lw 1 lc rgb 'black' front\n";
    out += "plot ";
    for (std::size_t b = 0; b < p.bar_titles.size(); ++b) {
      out += fmt::format("{}{} using 1:2:3:4:5:6 with boxxyerror fs solid 0.75 noborder lc {} title {}",
                         b ? ", \\\n     " : "", block_name(ip, b), b + 1, quote(p.bar_titles[b]));
    }
    out += "\nset yrange [*:*]\n";
    return;
  }
  if (p.log_y)
    out += fmt::format("set logscale y\nset format y '{}'\n", min_positive_y(p) >= 1.0 ? "%.0f" : "%g");
  out += "plot ";
  for (std::size_t is = 0; is < p.series.size(); ++is) {
    const auto& s = p.series[is];
    const char* style = !s.line ? "points" : s.points ? "linespoints" : "lines";
    const char* symbols = !s.line ? " pt 7 ps 1.2" : s.points ? " pt 7 ps 0.6" : "";
    const std::string lc = s.colour.empty() ? std::to_string(is + 1) : "rgb " + quote(s.colour);
    out += fmt::format("{}{} using 1:2 with {} lw 2 lc {}{}{} title {}", is ? ", \\\n     " : "",
                       block_name(ip, is), style, lc, symbols, s.dashed ? " dt 2" : "", quote(s.title));
    if (s.has_x_errors() || s.has_y_errors()) {
      const char* bars = s.has_x_errors() && s.has_y_errors() ? "1:2:3:4:5:6 with xyerrorbars"
                         : s.has_x_errors()                   ? "1:2:3:4 with xerrorbars"
                                                              : "1:2:5:6 with yerrorbars";
      out += fmt::format(", \\\n     {} using {} lw 1.2 lc {} pt 7 ps 0.3 notitle", block_name(ip, is), bars,
                         lc);
    }
  }
  out += "\n";
}

void write_body(std::string& out, const Plot& plot) {
  const auto n = static_cast<int>(plot.panels.size());
  const int cols = std::min(plot.columns, n);
  const int rows = (n + cols - 1) / cols;
  out += fmt::format("set multiplot layout {},{} title {}\n", rows, cols, quote(plot.title));
  for (std::size_t ip = 0; ip < plot.panels.size(); ++ip) write_panel(out, plot.panels[ip], ip);
  out += "unset multiplot\nset output\n";
}

}  // namespace

bool spans_decades(const Panel& p, double factor) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  const auto take = [&](const std::vector<double>& v) {
    for (const double y : v) {
      if (y > 0.0 && std::isfinite(y)) lo = std::min(lo, y), hi = std::max(hi, y);
    }
  };
  for (const auto& s : p.series) {
    take(s.y);
    take(s.y_lo);
    take(s.y_hi);
  }
  return hi > 0.0 && hi >= factor * lo;
}

bool has_non_positive(const Panel& p) {
  for (const auto& s : p.series) {
    for (const double y : s.y)
      if (!(y > 0.0)) return true;
  }
  return false;
}

std::string gnuplot_script(const Plot& plot, const std::string& stem) {
  check(plot);
  const auto n = static_cast<int>(plot.panels.size());
  const int cols = std::min(plot.columns, n);
  const int rows = (n + cols - 1) / cols;
  const int width = cols * plot.panel_width_px;
  const int height = rows * plot.panel_height_px + 40;
  std::string out =
      fmt::format("# Generated by chanfrac report: {}\n# Re-run with: gnuplot {}.gp\n", plot.title, stem);
  out += "set encoding utf8\n";
  write_data(out, plot);
  out += fmt::format("set terminal pngcairo size {},{} noenhanced font 'DejaVu Sans,10'\n", width, height);
  out += fmt::format("set output {}\n", quote(stem + ".png"));
  write_body(out, plot);
  out += fmt::format("set terminal svg size {},{} noenhanced font 'DejaVu Sans,10' background rgb 'white'\n",
                     width, height);
  out += fmt::format("set output {}\n", quote(stem + ".svg"));
  write_body(out, plot);
  return out;
}

void render(const Plot& plot, const std::filesystem::path& dir, const std::string& stem,
            const std::string& gnuplot_exe) {
  const std::string script = gnuplot_script(plot, stem);
  const auto gp = dir / (stem + ".gp");
  {
    std::ofstream f(gp, std::ios::binary);
    f << script;
    if (!f) throw PlotError(fmt::format("plot: cannot write {}", gp.string()));
  }
  const auto log = dir / (stem + ".gp.log");
  const std::string cmd =
      fmt::format("cd {} && {} {} > {} 2>&1", shell_quote(dir.string()), shell_quote(gnuplot_exe),
                  shell_quote(stem + ".gp"), shell_quote(log.filename().string()));
  const int status = std::system(cmd.c_str());
  std::string messages;
  {
    std::error_code size_ec;
    const auto size = std::filesystem::file_size(log, size_ec);
    std::ifstream f(log, std::ios::binary);
    if (!size_ec && f) {
      messages.resize(static_cast<std::size_t>(size));
      f.read(messages.data(), static_cast<std::streamsize>(size));
    }
  }
  if (status != 0) {
    throw PlotError(
        fmt::format("plot: '{}' failed on {} (status {}): {}", gnuplot_exe, gp.string(), status, messages));
  }
  std::error_code ec;
  std::filesystem::remove(log, ec);
  for (const char* ext : {".png", ".svg"}) {
    const auto img = dir / (stem + ext);
    if (!std::filesystem::exists(img) || std::filesystem::file_size(img) == 0) {
      throw PlotError(
          fmt::format("plot: gnuplot ran but {} is missing or empty: {}", img.string(), messages));
    }
  }
}

}  // namespace chanfrac::report
