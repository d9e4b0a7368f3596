// `chanfrac design WELLS.csv`: τ-band design for every well of a well file (DESIGN.md §7).
// Per well: σ, E, λ, τ*, K(τ*), the band where K ≥ f K*, the recommended τ (rule printed), stability
// indicators, pumped τ against the band, pulse times, warnings; then the wells that were rejected.
// Exit codes: 0 all wells designed; 1 some wells rejected; 2 bad input (no well designed, bad options,
// missing or unreadable table, bad header).
// --format json, csv and stages are written well by well as each is designed (a 100k-well run never
// holds its document: json::StreamWriter lays it out as design_json does); a write that fails stops the
// run with exit 3, and a run that stops early exits non-zero, so a truncated document is never a
// success. Text is written at the end (its summary needs every well). Progress goes to standard error
// when it is a terminal, or with --progress (one line every 10 s into a file or pipe).
#include <fmt/core.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "campaign/table_check.hpp"
#include "cli/table_path.hpp"
#include "commands.hpp"
#include "design/companion_table.hpp"
#include "design/design.hpp"
#include "design/design_output.hpp"
#include "design/design_text.hpp"
#include "design/recommend.hpp"
#include "exit_codes.hpp"
#include "json/document.hpp"
#include "model/mesh.hpp"
#include "model/units.hpp"
#include "surrogate/interpolator.hpp"
#include "surrogate/table_io.hpp"
#include "wells/wells.hpp"

namespace chanfrac::cli {

namespace {

namespace fs = std::filesystem;

constexpr const char* make_table_hint =
    "make one with `chanfrac campaign run data/plans/default.toml` "
    "or pass --table FILE (or set CHANFRAC_TABLE)";

struct DesignOptions {
  std::string wells;
  std::string table;  ///< empty: search the default locations
  double band_fraction = 0.9;
  bool clamp =
      false;  ///< --clamp (old name --extrapolate): coordinates outside the table clamped to its edge
  std::string format = "text";
  int replicates = 100;  ///< bootstrap replicates of the intervals; 0: none
  design::StabilityThresholds stability;
  design::DrainageAssumptions drainage;
  std::string units = "si";
  bool progress = false;     ///< --progress: report progress even when stderr is not a terminal
  bool no_progress = false;  ///< --no-progress: never
};

using Rejected = design::RejectedWell;
using Designed = design::DesignedWell;

/// For a well whose mesh the table lacks: the companion table that holds it, else the --clamp hint.
std::string per_mesh_hint(const fs::path& table_file, const surrogate::Table& t, const std::string& mesh) {
  if (const auto c = design::companion_table(table_file, t, mesh)) {
    return fmt::format("the table for {} is {}: run again with --table {}", mesh, c->string(), c->string());
  }
  return "--clamp reads the table at its nearest edge instead, flags every such number and exits 4";
}

/// The well file given as `-`.
std::string read_stdin() {
  std::string text;
  char buf[1 << 16];
  for (std::size_t got = 0; (got = std::fread(buf, 1, sizeof buf, stdin)) > 0;) text.append(buf, got);
  if (std::ferror(stdin)) throw std::runtime_error("<stdin>: cannot read the well file from standard input");
  return text;
}

/// Writes `text` to standard output; a failed write (disk full, closed pipe) stops the run (exit 3).
void write_stdout(std::string_view text) {
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::ferror(stdout) != 0)
    throw std::system_error(errno != 0 ? errno : EIO, std::generic_category(),
                            "cannot write standard output");
}

/// Progress on standard error: "design: 1200 of 100000 wells, 3 rejected, 45 s, about 3700 s left". On a
/// terminal one line redrawn at most 4 times a second; into a file or pipe (--progress) a line every 10 s.
class Progress {
 public:
  Progress(bool on, bool tty, std::size_t total) : on_(on), tty_(tty), total_(total) {}

  void update(std::size_t done, std::size_t rejected, bool last) {
    if (!on_) return;
    const auto now = clock::now();
    if (!last && now - shown_ < (tty_ ? std::chrono::milliseconds(250) : std::chrono::milliseconds(10000)))
      return;
    shown_ = now;
    const double s = std::chrono::duration<double>(now - start_).count();
    const std::string left =
        done > 0 && done < total_
            ? fmt::format(", about {:.0f} s left",
                          s / static_cast<double>(done) * static_cast<double>(total_ - done))
            : "";
    fmt::print(stderr, "{}design: {} of {} wells, {} rejected, {:.0f} s{}{}", tty_ ? "\r" : "", done, total_,
               rejected, s, left, tty_ ? (last ? "\033[K\n" : "\033[K") : "\n");
    std::fflush(stderr);
  }

 private:
  using clock = std::chrono::steady_clock;
  bool on_, tty_;
  std::size_t total_;
  clock::time_point start_ = clock::now(), shown_{};
};

/// Where each designed well goes: json, csv and stages are written at once (the document is never held
/// whole); text keeps the wells for design_text, which needs all of them first.
class DesignSink {
 public:
  DesignSink(std::string format, design::DesignRun& run, std::string table_text)
      : format_(std::move(format)), run_(run), table_text_(std::move(table_text)) {
    if (format_ == "json") {
      json_.emplace(stdout, design::design_json_header(run_));
      json_->begin_array("wells");
    } else if (format_ == "csv") {
      write_stdout(design::design_csv_header(run_.units));
    } else if (format_ == "stages") {
      write_stdout(design::design_stages_csv_header());
    }
  }

  void add(Designed d) {
    if (json_) {
      json_->element(design::design_json_well(d, run_.units));
    } else if (format_ == "csv") {
      write_stdout(design::design_csv_row(d, run_.units));
    } else if (format_ == "stages") {
      write_stdout(design::design_stages_csv_rows(d));
    } else {
      run_.designed.push_back(std::move(d));
    }
  }

  /// The rest of the output, once every well is done (`rejected` in line order).
  void finish(const std::vector<Rejected>& rejected) {
    if (json_) {
      json_->end_array();
      json_->begin_array("rejected");
      for (const Rejected& x : rejected) json_->element(design::design_json_rejected(x));
      json_->end_array();
      json_->finish();
    } else if (format_ == "csv" || format_ == "stages") {
      for (const auto& x : rejected) fmt::print(stderr, "rejected: {}\n", x.message);
    } else {
      run_.rejected = rejected;
      write_stdout(design::design_text(run_, table_text_));
    }
  }

 private:
  std::string format_;
  design::DesignRun& run_;
  std::string table_text_;
  std::optional<json::StreamWriter> json_;
};

void check_options(const DesignOptions& o) {
  if (!(o.band_fraction > 0.0 && o.band_fraction < 1.0)) {
    throw UserError{fmt::format("--band-fraction {} is outside the allowed range (0, 1)", o.band_fraction)};
  }
  if (o.replicates != 0 && o.replicates < 10) {
    throw UserError{fmt::format("--replicates {} must be 0 (no intervals) or >= 10", o.replicates)};
  }
  const auto& st = o.stability;
  if (!(st.max_bond_failure_fraction >= 0.0 && st.max_bond_failure_fraction <= 1.0)) {
    throw UserError{fmt::format("--max-bond-failures {} is outside the allowed range [0, 1]",
                                st.max_bond_failure_fraction)};
  }
  if (!(st.min_height_retention >= 0.0 && st.min_height_retention <= 1.0)) {
    throw UserError{fmt::format("--min-height-retention {} is outside the allowed range [0, 1]",
                                st.min_height_retention)};
  }
  if (!(st.min_channel_grains >= 0.0 && st.min_channel_grains < 100.0)) {
    throw UserError{
        fmt::format("--min-channel-grains {} is outside the allowed range [0, 100)", st.min_channel_grains)};
  }
  if (!(o.drainage.wellbore_radius > 0.0 && o.drainage.drainage_radius > o.drainage.wellbore_radius)) {
    throw UserError{
        fmt::format("--drainage-radius-m {} and --wellbore-radius-m {} must satisfy r_e > r_w > 0",
                    o.drainage.drainage_radius, o.drainage.wellbore_radius)};
  }
  if (o.units != "si" && o.units != "field") {
    throw UserError{fmt::format("--units {} is not one of: si, field", o.units)};
  }
  if (o.format != "text" && o.format != "json" && o.format != "csv" && o.format != "stages") {
    throw UserError{fmt::format("--format {} is not one of: text, json, csv, stages", o.format)};
  }
}

design::Options design_options(const DesignOptions& o) {
  design::Options opts;
  opts.band_fraction = o.band_fraction;
  opts.allow_extrapolation = o.clamp;
  opts.stability = o.stability;
  opts.drainage = o.drainage;
  opts.units = design::OutUnits{o.units == "field"};
  if (o.replicates > 0) opts.uncertainty = design::UncertaintyOptions{.replicates = o.replicates};
  return opts;
}

/// The inputs of the design loop.
struct Inputs {
  const wells::WellFile& file;
  std::string source;  ///< the well file in messages
  fs::path table_file;
  const surrogate::Surrogate& surrogate;
  design::Options options;
};

struct Tally {
  std::size_t designed = 0;
  std::size_t clamped = 0;
};

/// Designs every well into `sink` as it comes, the failures into `rejected`; progress on stderr.
Tally design_wells(const Inputs& in, Progress& progress, DesignSink& sink, std::vector<Rejected>& rejected) {
  Tally n;
  std::size_t processed = 0;
  for (const auto& w : in.file.wells) {
    std::optional<Designed> d;
    try {
      d.emplace(Designed{&w, design::design_well(in.surrogate, w, in.options)});
    } catch (const surrogate::OutOfTable& e) {
      rejected.push_back(
          {w.line, w.id,
           fmt::format("{}:{}: well '{}': outside the response table: {} ({})", in.source, w.line, w.id,
                       e.what(), per_mesh_hint(in.table_file, in.surrogate.table(), w.mesh)),
           "", ""});
    } catch (const std::exception& e) {
      rejected.push_back(
          {w.line, w.id, fmt::format("{}:{}: well '{}': {}", in.source, w.line, w.id, e.what()), "", ""});
    }
    if (d) {
      ++n.designed;
      n.clamped += d->result.extrapolated ? 1 : 0;
      sink.add(std::move(*d));  // outside the try: a failed write is not a rejected well
    }
    progress.update(++processed, rejected.size(), false);
  }
  progress.update(processed, rejected.size(), true);
  return n;
}

// ---------------------------------------------------------------------------------------------------
void run_design(const DesignOptions& o) {
  check_options(o);
  wells::WellFile file;
  try {
    file = o.wells == "-" ? wells::parse_wells(read_stdin(), "<stdin>") : wells::read_wells(o.wells);
  } catch (const std::runtime_error& e) {
    throw UserError{e.what()};
  }
  const std::string source = o.wells == "-" ? "<stdin>" : o.wells;  // the well file in messages
  const fs::path table_file = resolve_table(o.table, make_table_hint);
  std::optional<surrogate::Surrogate> s;
  try {
    s.emplace(campaign::read_checked_table(table_file));
  } catch (const std::exception& e) {
    throw UserError{fmt::format("cannot use response table (corrupt or wrong schema): {}\n{}", e.what(),
                                make_table_hint)};
  }

  const Inputs in{file, source, table_file, *s, design_options(o)};
  design::DesignRun run{
      table_file.string(), o.band_fraction, {}, {}, design::recommendation_rule(o.stability),
      in.options.units};
  run.table_has_conventional = s->has_conventional();
  const auto& p = s->table().provenance;
  DesignSink sink(o.format, run,
                  fmt::format("{} (generator {}, commit {}, created {})", table_file.string(),
                              p.generator_version, p.git_commit, p.created_utc));
  std::vector<Rejected> rejected;
  for (const auto& e : file.errors) rejected.push_back({e.line, e.id, e.message, e.column, e.value});
  const bool tty = ::isatty(STDERR_FILENO) == 1;
  Progress progress(!o.no_progress && (o.progress || tty), tty, file.wells.size());
  const Tally n = design_wells(in, progress, sink, rejected);
  const std::size_t designed = n.designed, clamped = n.clamped;
  std::sort(rejected.begin(), rejected.end(),
            [](const Rejected& a, const Rejected& b) { return a.line < b.line; });
  sink.finish(rejected);
  if (rejected.empty() && clamped > 0) {
    throw UserError{
        fmt::format("{} of {} wells answered with caveats: read at the table's edge (--clamp); every "
                    "affected number is marked (extrapolated)",
                    clamped, designed),
        exit_caveats};
  }
  if (!rejected.empty()) {
    // Count rejected wells (a bad row can carry several errors).
    std::vector<int> lines;
    for (const auto& x : rejected) {
      if (lines.empty() || lines.back() != x.line) lines.push_back(x.line);
    }
    throw UserError{
        fmt::format("{} of {} wells rejected (listed above)", lines.size(), lines.size() + designed),
        designed == 0 ? 2 : 1};
  }
}

}  // namespace

void setup_design(CLI::App& app) {
  auto opt = std::make_shared<DesignOptions>();
  auto* sub = app.add_subcommand(
      "design", "optimal time ratio tau, tau band and recommended tau for every well of a well CSV");
  sub->add_option("WELLS", opt->wells, "well CSV (format: data/wells/README.md); - reads standard input")
      ->required();
  sub->add_option("--table", opt->table,
                  "response table (HDF5); default: $CHANFRAC_TABLE, else tables/default.h5 in the install's "
                  "share/chanfrac, else data/tables/default.h5 in the source tree");
  sub->add_option("--band-fraction", opt->band_fraction, "f: the band is where K >= f K(tau*), f in (0, 1)")
      ->default_val(0.9);
  sub->add_flag(
      "--clamp,--extrapolate", opt->clamp,
      "wells outside the table: read the table at its nearest edge (a clamp, not an extrapolation: "
      "the numbers are the edge's), mark every affected number (extrapolated) and exit 4 instead of "
      "rejecting the well; --extrapolate is the old name of this flag");
  sub->add_option("--replicates", opt->replicates,
                  "bootstrap replicates of the intervals on tau*, the band edges and K* (seed spread of the "
                  "table; 0: no intervals, >= 10 otherwise)")
      ->default_val(100);
  sub->add_option("--max-bond-failures", opt->stability.max_bond_failure_fraction,
                  "stability threshold of the recommended tau: largest bond-failure fraction (tensile + "
                  "shear) / initial bonds")
      ->default_val(0.05);
  sub->add_option("--min-height-retention", opt->stability.min_height_retention,
                  "stability threshold: smallest pillar height / initial height")
      ->default_val(0.5);
  sub->add_option("--min-channel-grains", opt->stability.min_channel_grains,
                  "stability threshold: smallest channel aperture in grain diameters d_ave")
      ->default_val(1.0);
  sub->add_option("--drainage-radius-m", opt->drainage.drainage_radius,
                  "r_e of the folds-of-increase estimate (pseudo-steady state)")
      ->default_val(400.0);
  sub->add_option("--wellbore-radius-m", opt->drainage.wellbore_radius,
                  "r_w of the folds-of-increase estimate")
      ->default_val(0.1);
  sub->add_option(
         "--units", opt->units,
         "units of the output: si (MPa, GPa, kg/m^2, m, mm) or field (psi, Mpsi, lb/ft^2, ft, in); names "
         "carry the unit, K is always given in um2.cm and mD.ft")
      ->default_val("si");
  sub->add_option("--format", opt->format,
                  "output format: text, json, csv (one row per well) or stages (CSV, one row per pulse of "
                  "each well's pump cycles: minutes, m3 and bbl, kg and lb of proppant)")
      ->default_val("text");
  sub->add_flag("--progress", opt->progress,
                "report progress on standard error (wells done, rejected, time left) even when it is not a "
                "terminal: a line every 10 s; on a terminal progress is on by default");
  sub->add_flag("--no-progress", opt->no_progress, "no progress report, not even on a terminal");
  sub->footer(
      "Examples:\n"
      "  chanfrac design wells.csv\n"
      "  chanfrac design wells.csv --format json --band-fraction 0.85\n"
      "  chanfrac design - --format csv < wells.csv > designs.csv\n"
      "  chanfrac design wells.csv --format stages --units field > pump-schedule.csv\n"
      "  CHANFRAC_TABLE=my.h5 chanfrac design wells.csv        (or --table my.h5)\n"
      "Recommended tau: tau* when the pillar there meets every stability threshold above (bond failures,\n"
      "height retention, channel aperture, read from the table); otherwise the smallest tau in\n"
      "(tau*, band_hi] that meets them all; if none does, tau* with a warning. K is never lowered\n"
      "unless the indicators gain. Rule and defaults: docs/design.md.\n"
      "Well columns: data/wells/README.md (installed: share/chanfrac/wells/README.md).");
  sub->callback([opt] { run_design(*opt); });
}

}  // namespace chanfrac::cli
