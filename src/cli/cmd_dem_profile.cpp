// Pillar profiles (paper Fig. 22): the CSV snapshot of grains and failed bonds (dem_profile.hpp), and
// `chanfrac dem profile-figure`, a side view (x–z) per snapshot with the failed bonds coloured by mode,
// drawn by gnuplot through the report library (report/plot.hpp).
#include <fmt/core.h>
#include <fmt/os.h>
#include <CLI/CLI.hpp>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "commands.hpp"
#include "dem_output.hpp"
#include "dem_profile.hpp"
#include "report/plot.hpp"
#include "wells/csv.hpp"

namespace chanfrac::cli {

void write_profile_csv(const dem::World& world, const std::filesystem::path& dir, std::size_t index) {
  const dem::ParticleState& p = world.particles();
  {
    auto f = fmt::output_file((dir / fmt::format("grains_{:03d}.csv", index)).string());
    f.print("x_mm,y_mm,z_mm,radius_mm,material\n");
    for (std::size_t i = 0; i < p.size(); ++i) {
      f.print("{},{},{},{},{}\n", mm(p.x[i]), mm(p.y[i]), mm(p.z[i]), mm(p.radius[i]),
              world.materials()[p.material[i]].name);
    }
  }
  std::unordered_map<std::size_t, std::uint64_t> step_of;
  for (const dem::BondFailure& e : world.bond_failures()) step_of[e.bond] = e.step;
  const dem::BondArrays& b = world.bonds();
  auto f = fmt::output_file((dir / fmt::format("failed_bonds_{:03d}.csv", index)).string());
  f.print("x_mm,y_mm,z_mm,mode,failure_step\n");
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.state[k] == dem::BondFailureMode::kIntact) continue;
    const dem::Vec3 mid = p.position(b.a[k]) + 0.5 * world.separation(b.a[k], b.b[k]);
    f.print("{},{},{},{},{}\n", mm(mid.x), mm(mid.y), mm(mid.z),
            b.state[k] == dem::BondFailureMode::kTension ? "tension" : "shear", step_of[k]);
  }
}

namespace {

/// One CSV of a snapshot: the named columns' values per row (the format of write_profile_csv).
std::vector<std::vector<std::string>> read_rows(const std::filesystem::path& file, std::size_t columns) {
  std::ifstream in(file);
  if (!in) throw UserError{file.string() + ": cannot be read (written by dem cell/pillar --profile-csv)"};
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::vector<std::string> cells;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n == 1) continue;  // header
    if (!wells::csv::split_csv(line, cells) || cells.size() != columns) {
      throw UserError{fmt::format("{}:{}: expected {} cells", file.string(), n, columns)};
    }
    rows.push_back(cells);
  }
  return rows;
}

double number(const std::string& cell, const std::filesystem::path& file) {
  const std::optional<double> v = wells::csv::to_number(cell);
  if (!v) throw UserError{fmt::format("{}: '{}' is not a number", file.string(), cell)};
  return *v;
}

report::Series symbols(const char* title, const char* colour) {
  report::Series s;
  s.title = title;
  s.line = false;
  s.colour = colour;
  return s;
}

struct ProfileOptions {
  std::vector<std::string> panels;  ///< TITLE DIR INDEX, repeated
  std::string out = ".";
  std::string stem = "pillar-profile";
  std::string material = "proppant";
  std::string gnuplot = "gnuplot";
};

report::Panel profile_panel(const std::string& title, const std::filesystem::path& dir,
                            const std::string& index, const std::string& material) {
  report::Panel p;
  p.title = title;
  p.x_label = "x [mm]";
  p.y_label = "z [mm]";
  report::Series grains = symbols("grains (centres)", "#b0b0b0");
  const auto g_file = dir / fmt::format("grains_{}.csv", index);
  for (const auto& r : read_rows(g_file, 5)) {
    if (r[4] != material) continue;
    grains.x.push_back(number(r[0], g_file));
    grains.y.push_back(number(r[2], g_file));
  }
  report::Series tension = symbols("tensile failure", "#e75480");  // the paper's pink
  report::Series shear = symbols("shear failure", "#1f4fd1");      // and blue
  const auto b_file = dir / fmt::format("failed_bonds_{}.csv", index);
  for (const auto& r : read_rows(b_file, 5)) {
    report::Series& s = r[3] == "tension" ? tension : shear;
    s.x.push_back(number(r[0], b_file));
    s.y.push_back(number(r[2], b_file));
  }
  p.series.push_back(grains);
  for (report::Series* s : {&tension, &shear}) {
    s->title += fmt::format(" ({})", s->x.size());
    if (!s->x.empty()) p.series.push_back(*s);
  }
  return p;
}

void run_profile_figure(const ProfileOptions& o) {
  if (o.panels.empty() || o.panels.size() % 3 != 0)
    throw UserError{"--panel takes TITLE DIR INDEX (three values), at least once"};
  report::Plot plot;
  plot.columns = 1;
  plot.panel_width_px = 900;
  plot.panel_height_px = 420;
  for (std::size_t k = 0; k < o.panels.size(); k += 3) {
    plot.panels.push_back(profile_panel(o.panels[k], o.panels[k + 1], o.panels[k + 2], o.material));
  }
  std::filesystem::create_directories(o.out);
  try {
    report::render(plot, o.out, o.stem, o.gnuplot);
  } catch (const report::PlotError& e) {
    throw UserError{e.what()};
  }
  fmt::print("wrote {0}/{1}.png, {0}/{1}.svg, {0}/{1}.gp\n", o.out, o.stem);
}

}  // namespace

void setup_dem_profile_figure(CLI::App& dem) {
  auto opt = std::make_shared<ProfileOptions>();
  CLI::App* sub = dem.add_subcommand(
      "profile-figure",
      "Draw pillar profiles (side view) with failed bonds by mode from --profile-csv snapshots");
  sub->add_option(
         "--panel", opt->panels,
         "TITLE DIR INDEX: one panel from DIR/grains_INDEX.csv and DIR/failed_bonds_INDEX.csv (repeat)")
      ->expected(3)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->required();
  sub->add_option("--out", opt->out, "Directory for STEM.png, STEM.svg and the gnuplot script STEM.gp");
  sub->add_option("--stem", opt->stem, "File name stem (default pillar-profile)");
  sub->add_option("--material", opt->material, "Material of the grains drawn (default proppant)");
  sub->add_option("--gnuplot", opt->gnuplot, "gnuplot executable (default gnuplot)");
  sub->footer(
      "Example: paper Fig. 22 (tools/identification/fig22.sh)\n  chanfrac dem cell CONFIG --profile-csv "
      "--out /tmp/c50\n"
      "  chanfrac dem profile-figure --panel '50 MPa bonds' /tmp/c50 011 --out docs/images --stem fig22");
  sub->callback([opt]() { run_profile_figure(*opt); });
}

}  // namespace chanfrac::cli
