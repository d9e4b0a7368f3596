// Smoke tests of every `chanfrac dem` subcommand (cell, triaxial, pillar, calibrate-rock, calibrate-proppant,
// profile-figure, stages-figure) on tiny configs
// written here (seconds each; physics is tested in tests/dem): exit 0, the documented output files, a
// sane number in them, and a bad config exits 2 naming the key.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const fs::path& work_dir() {
  static const fs::path d = [] {
    const fs::path p = fs::temp_directory_path() / ("chanfrac_dem_cli_" + std::to_string(getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Run {
  int code;
  std::string output;
};

Run dem(const std::string& args) {
  const fs::path log = work_dir() / "log.txt";
  const std::string cmd = std::string(CHANFRAC_EXE) + " dem " + args + " > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(log)};
}

nlohmann::json read_json(const fs::path& p) {
  REQUIRE_MESSAGE(fs::exists(p), p.string());
  return nlohmann::json::parse(slurp(p));
}

std::size_t lines(const fs::path& p) {
  std::size_t n = 0;
  for (char ch : slurp(p)) n += ch == '\n';
  return n;
}

/// 'path' for the shell (built by appending: GCC 12's -Wrestrict misfires on "lit" + std::string&&).
std::string quoted(const fs::path& p) {
  std::string s = "'";
  s += p.string();
  s += "'";
  return s;
}

std::string dir(const std::string& name) { return quoted(work_dir() / name); }

/// A config file in the work folder; `materials` points at the shipped paper.mat.
std::string config(const std::string& name, const std::string& body) {
  const fs::path p = work_dir() / name;
  std::ofstream(p) << "materials = \"" << CHANFRAC_SOURCE_DIR << "/data/materials/paper.mat\"\n" << body;
  return quoted(p);
}

const std::string tiny_cell =
    "seed = 1\nthreads = 1\n[cell]\ntau = 0.75\npillar_radius_mm = 2.5\npillar_height_mm = 3.0\n"
    "[proppant]\nradius_min_mm = 0.42\nradius_max_mm = 0.84\nconcentration_kg_m2 = 4\n"
    "[rock]\nradius_mm = 1.0\nplate_layers = 2\nfit_to_cell = true\n"
    "[loading]\nstress_MPa = [5]\nunbalanced_threshold = 0.1\nservo_tolerance = 0.05\n"
    "max_steps_per_stage = 3000\n[pack]\ngrowth_stages = 3\nmax_steps_per_stage = 1000\nmax_final_steps = "
    "2000\n";

const std::string tiny_triaxial =
    "seed = 1\nthreads = 1\n[sample]\nradius_mm = 1.0\ndiameter_mm = 8.0\nheight_mm = 16.0\n"
    "[loading]\nconfining_MPa = 0\nstrain_rate_per_s = 5.0\nmax_strain = 0.01\nsample_interval = 50\n";

}  // namespace

TEST_CASE("dem cell: a tiny cell runs and writes stages.csv, profile.csv and cell.json") {
  const Run r = dem("cell " + config("cell.toml", tiny_cell) + " --out " + dir("cell"));
  INFO(r.output);
  REQUIRE(r.code == 0);
  const nlohmann::json j = read_json(work_dir() / "cell" / "cell.json");
  CHECK(j.at("schema_version") == 1);
  CHECK(j.at("tau_actual").get<double>() == doctest::Approx(0.75).epsilon(1e-9));  // fitted rock: exact τ
  CHECK(j.at("proppant_particles").get<int>() > 5);
  CHECK(j.at("pillar_radius_mm") == 2.5);
  CHECK(lines(work_dir() / "cell" / "stages.csv") == 3);  // header, before loading, one stage
  CHECK(fs::file_size(work_dir() / "cell" / "profile.csv") > 0);
  const Run bad = dem("cell " + config("bad_cell.toml", tiny_cell + "[rock]\n") + " --out " + dir("bad"));
  CHECK(bad.code == 2);  // a TOML error: [rock] twice
  const Run range =
      dem("cell " + config("range_cell.toml", "[rock]\nradius_mm = -1\n[loading]\nstress_MPa = [5]\n"));
  INFO(range.output);
  CHECK(range.code == 2);
  CHECK(range.output.find("rock.radius_mm = -1 is outside the allowed range (0, 100] mm") !=
        std::string::npos);
  const Run old = dem("cell " + config("old_cell.toml", "rock_radius_mm = 1\n[loading]\nstress_MPa = [5]\n"));
  CHECK(old.code == 2);
  CHECK(old.output.find("rock_radius_mm was renamed: use rock.radius_mm") != std::string::npos);
}

TEST_CASE("dem triaxial: a tiny sample gives E > 0 in triaxial.json and curve.csv") {
  const Run r = dem("triaxial " + config("tri.toml", tiny_triaxial) + " --quiet --out " + dir("tri"));
  INFO(r.output);
  REQUIRE(r.code == 0);
  const nlohmann::json j = read_json(work_dir() / "tri" / "triaxial.json");
  CHECK(j.at("schema_version") == 1);
  const double E = j.at("young_modulus_GPa").get<double>();
  CHECK(std::isfinite(E));
  CHECK(E > 0.0);
  CHECK(j.at("particles").get<int>() > 10);
  CHECK(lines(work_dir() / "tri" / "curve.csv") > 2);
  const Run bad = dem("triaxial " + config("bad_tri.toml", tiny_triaxial + "[extra]\nx = 1\n"));
  CHECK(bad.code == 2);
  CHECK(bad.output.find("extra") != std::string::npos);
}

TEST_CASE("dem calibrate-rock: a loose tolerance converges and writes the material and calibration.json") {
  const fs::path mat = work_dir() / "cal.mat";
  const Run r =
      dem("calibrate-rock " + config("cal.toml", tiny_triaxial) +
          " --target-E-GPa 32 --tolerance 0.5 --material-out " + quoted(mat) + " --out " + dir("cal"));
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(fs::exists(mat));
  const nlohmann::json j = read_json(work_dir() / "cal" / "calibration.json");
  CHECK(j.at("schema_version") == 1);
  CHECK(j.at("converged") == true);
  REQUIRE(!j.at("iterates").empty());
  CHECK(j.at("iterates").back().at("young_modulus_GPa").get<double>() == doctest::Approx(32.0).epsilon(0.5));
  const Run bad = dem("calibrate-rock " + config("cal2.toml", tiny_triaxial) + " --target-E-GPa -3");
  CHECK(bad.code == 2);
  CHECK(bad.output.find("target-E-GPa") != std::string::npos);
}

TEST_CASE("dem pillar: a tiny pillar is squeezed and writes pillar.json, curve.csv and states.csv") {
  const std::string tiny_pillar =
      "seed = 1\nthreads = 1\n[pillar]\nradius_mm = 2.5\nheight_mm = 3.0\n"
      "[proppant]\nmesh = \"20/40\"\nconcentration_kg_m2 = 4\nbond_gap_ratio = 0.1\n"
      "[loading]\nmax_stress_MPa = 5\nmax_strain = 0.5\nstrain_rate_per_s = 50\nsample_interval = 100\n"
      "porosity_every_MPa = 2.5\n[pack]\ngrowth_stages = 3\nrelax_ratio = 1e-2\n";
  const Run r = dem("pillar " + config("pillar.toml", tiny_pillar) + " --out " + dir("pillar") + " --vtk");
  INFO(r.output);
  REQUIRE(r.code == 0);
  const nlohmann::json j = read_json(work_dir() / "pillar" / "pillar.json");
  CHECK(j.at("schema_version") == 1);
  CHECK(j.at("particles").get<int>() > 5);
  // The fields every dem summary shares (dem_output.hpp).
  const double reached = j.at("pack_solid_fraction").get<double>();
  CHECK((reached > 0.0 && reached < 1.0));
  CHECK(j.at("target_solid_fraction").get<double>() > 0.0);
  CHECK(j.at("pack_converged").is_boolean());
  CHECK(j.at("timestep_s").get<double>() > 0.0);
  CHECK(j.at("max_density_scale").get<double>() >= 1.0);
  // --vtk: one particles/bonds pair per porosity milestone, numbered from 000.
  CHECK(slurp(work_dir() / "pillar" / "particles_000.vtk").rfind("# vtk DataFile", 0) == 0);
  CHECK(slurp(work_dir() / "pillar" / "bonds_000.vtk").rfind("# vtk DataFile", 0) == 0);
  CHECK(fs::exists(work_dir() / "pillar" / "particles_001.vtk"));
  const double phi = j.at("initial_porosity").get<double>();
  CHECK((phi > 0.0 && phi < 1.0));
  CHECK(lines(work_dir() / "pillar" / "curve.csv") > 2);
  CHECK(fs::exists(work_dir() / "pillar" / "states.csv"));
  const Run bad = dem("pillar " + config("bad_pillar.toml", "[proppant]\nmesh = \"1/2\"\n"));
  INFO(bad.output);
  CHECK(bad.code == 2);
  CHECK(bad.output.find("proppant.mesh") != std::string::npos);
}

namespace {
const std::string tiny_pillar_for_fit =
    "seed = 1\nthreads = 1\n[pillar]\nradius_mm = 2.5\nheight_mm = 3.0\n"
    "[proppant]\nmesh = \"20/40\"\nconcentration_kg_m2 = 4\nbond_gap_ratio = 0.1\n"
    "[loading]\nmax_stress_MPa = 2\nmax_strain = 0.5\nstrain_rate_per_s = 50\nsample_interval = 100\n"
    "porosity_every_MPa = 1\n[pack]\ngrowth_stages = 3\nrelax_ratio = 1e-2\n";
}  // namespace

TEST_CASE("dem pillar --profile-csv and dem profile-figure: grains and failed bonds per state, one PNG") {
  const Run r = dem("pillar " + config("prof.toml", tiny_pillar_for_fit) + " --quiet --profile-csv --out " +
                    dir("prof"));
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(slurp(work_dir() / "prof" / "grains_000.csv").rfind("x_mm,y_mm,z_mm,radius_mm,material\n", 0) == 0);
  CHECK(lines(work_dir() / "prof" / "grains_001.csv") > 5);
  CHECK(slurp(work_dir() / "prof" / "failed_bonds_001.csv").rfind("x_mm,y_mm,z_mm,mode,failure_step\n", 0) ==
        0);
  const Run fig =
      dem("profile-figure --panel 'tiny pillar' " + dir("prof") + " 001 --out " + dir("fig") + " --stem p");
  INFO(fig.output);
  CHECK(fig.code == 0);
  CHECK(fs::file_size(work_dir() / "fig" / "p.png") > 1000);
  const Run bad = dem("profile-figure --panel 'x' " + dir("prof") + " 099 --out " + dir("fig"));
  CHECK(bad.code == 2);
  CHECK(bad.output.find("grains_099.csv") != std::string::npos);
}

TEST_CASE(
    "dem calibrate-proppant: fits a DEM curve, writes the material with provenance; bad curves exit 2") {
  const std::string cfg = config("fit.toml", tiny_pillar_for_fit);
  REQUIRE(dem("pillar " + cfg + " --quiet --out " + dir("fitlab")).code == 0);
  const fs::path mat = work_dir() / "fit.mat";
  const Run r = dem("calibrate-proppant " + cfg + " --curve " + quoted(work_dir() / "fitlab" / "curve.csv") +
                    " --max-evaluations 4 --material-out " + quoted(mat) + " --out " + dir("fit"));
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(slurp(mat).find("# Calibrated by `chanfrac dem calibrate-proppant") != std::string::npos);
  const nlohmann::json j = read_json(work_dir() / "fit" / "calibration.json");
  CHECK(j.at("schema_version") == 1);
  CHECK(j.at("iterates").size() >= 2);
  CHECK(lines(work_dir() / "fit" / "best_curve.csv") > 2);
  std::ofstream(work_dir() / "bad.csv") << "strain,load_kN\n0,0\n0.1,1\n0.2,2\n";
  const Run bad = dem("calibrate-proppant " + cfg + " --curve " + quoted(work_dir() / "bad.csv"));
  CHECK(bad.code == 2);
  CHECK(bad.output.find("bad.csv:1: no stress column") != std::string::npos);
}

TEST_CASE(
    "dem stages-figure: one PNG from stored points; K at a stage is `chanfrac conductivity`'s; bad keys exit "
    "2") {
  // A one-seed store: a committed identification point (reading d, base case, seed 1).
  const fs::path store = work_dir() / "stages-store";
  fs::create_directories(store);
  const fs::path src = fs::path(CHANFRAC_SOURCE_DIR) / "data/campaign/ident/d/m20-40_c8_E32_t0.75_s1.point";
  fs::copy_file(src, store / src.filename(), fs::copy_options::overwrite_existing);
  const Run r = dem("stages-figure --curve 'c 8' " + quoted(store) + " m20-40_c8_E32_t0.75 --out " +
                    dir("stages") + " --stem s");
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(r.output.find("c 8: 1 seed(s)") != std::string::npos);
  CHECK(fs::file_size(work_dir() / "stages" / "s.png") > 1000);
  // The first stage row of the point: stress porosity channel_aperture_m ...
  std::istringstream point(slurp(src));
  std::string line;
  while (std::getline(point, line) && line.rfind("columns ", 0) != 0) {
  }
  double stress = 0, phi = 0, w = 0;
  REQUIRE(std::getline(point, line));
  std::istringstream(line) >> stress >> phi >> w;
  std::ostringstream cmd;
  cmd.precision(17);
  cmd << CHANFRAC_EXE << " conductivity --porosity " << phi << " --aperture-mm " << w * 1e3
      << " --mesh 20/40 --tau 0.75 --format json > " << quoted(work_dir() / "k.json");
  REQUIRE(std::system(cmd.str().c_str()) == 0);
  const double k = read_json(work_dir() / "k.json").at("K_um2_cm").get<double>();
  // The K panel is the third: its first datablock line is "σ K K_lo ..." of the first stage.
  const std::string gp = slurp(work_dir() / "stages" / "s.gp");
  const std::size_t at = gp.find("$p2s0 << EOD\n");
  REQUIRE(at != std::string::npos);
  double sigma = 0, k_fig = 0;
  std::istringstream(gp.substr(at + 13)) >> sigma >> k_fig;
  CHECK(sigma == doctest::Approx(stress * 1e-6));
  CHECK(k_fig == doctest::Approx(k).epsilon(1e-10));
  const Run bad =
      dem("stages-figure --curve x " + quoted(store) + " m20-40_c8_E32_t0.75_s1 --out " + dir("stages"));
  CHECK(bad.code == 2);
  CHECK(bad.output.find("m20-40_c8_E32_t0.75_s1") != std::string::npos);
  const Run none =
      dem("stages-figure --curve x " + quoted(store) + " m20-40_c6_E32_t0.75 --out " + dir("stages"));
  CHECK(none.code == 2);
  CHECK(none.output.find("no finished point") != std::string::npos);
}
