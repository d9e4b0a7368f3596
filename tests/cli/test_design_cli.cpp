// `chanfrac design` end to end: run the built binary (CHANFRAC_EXE) on well files against a synthetic
// response table written by the test (never shipped in data/), and read what it prints. HDF5 is used
// directly only to make a file that is valid HDF5 but not a chanfrac table.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <H5Cpp.h>
#include <nlohmann/json.hpp>

#include "support/synthetic_table.hpp"
#include "surrogate/table_io.hpp"

namespace fs = std::filesystem;
using chanfrac::surrogate::Field;

namespace {

struct Run {
  int code;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
  std::string all() const { return out + err; }
};

const fs::path& work_dir() {
  static const fs::path d = [] {
    const fs::path p = fs::temp_directory_path() / ("chanfrac_design_cli_" + std::to_string(getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

/// Invented response (saturating aperture in τ, so K(τ) has an interior optimum); synthetic, for tests only.
double response(Field f, const chanfrac::surrogate::Mesh& m, double c, double E, double tau, double sigma) {
  if (f == Field::channel_aperture) {
    return 2.0e-3 * tau / (tau + 0.35) * (1.0 - sigma / 150e6) * std::sqrt(E / 32e9);
  }
  return chanfrac::testing::plausible_response(f, m, c, E, tau, sigma);
}

const fs::path& table_file() {
  static const fs::path p = [] {
    const fs::path f = work_dir() / "synthetic.h5";
    chanfrac::surrogate::write_table(
        f, chanfrac::testing::make_synthetic_table(chanfrac::testing::small_axes(), response));
    return f;
  }();
  return p;
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path p = work_dir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Run `chanfrac design ARGS` in the work folder; stdout and stderr kept apart.
Run run(const std::string& args) {
  const fs::path o = work_dir() / "stdout.txt";
  const fs::path e = work_dir() / "stderr.txt";
  const std::string cmd = "cd '" + work_dir().string() + "' && '" + std::string(CHANFRAC_EXE) + "' design " +
                          args + " >'" + o.string() + "' 2>'" + e.string() + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(o), slurp(e)};
}

/// 'path' for the shell (built by appending: GCC 12's -Wrestrict misfires on "lit" + std::string&&).
std::string quoted(const fs::path& p) {
  std::string s = "'";
  s += p.string();
  s += "'";
  return s;
}

std::string shengli() { return std::string("'") + CHANFRAC_SOURCE_DIR + "/data/wells/shengli-a11.csv'"; }
std::string with_table() { return " --table '" + table_file().string() + "'"; }
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

const std::string header = "id,type,min_horizontal_stress_MPa,modulus_GPa,mesh\n";

/// A one-well file with a bad value: exit 2 (no well designed), message names file, line, column, value.
void check_bad_row(const std::string& name, const std::string& row, const std::string& column,
                   const std::string& value, const std::string& allowed) {
  const fs::path f = write_file(name, header + row + "\n");
  const Run r = run(quoted(f) + with_table());
  INFO(r.all());
  CHECK(r.code == 2);
  CHECK(contains(r.all(), f.string() + ":2:"));
  CHECK(contains(r.all(), "'" + column + "'"));
  CHECK(contains(r.all(), "'" + value + "'"));
  CHECK(contains(r.all(), allowed));
}

}  // namespace

TEST_CASE("Shengli wells: every well designed, conventional ones marked, default concentration said") {
  const Run r = run(shengli() + with_table());
  INFO(r.all());
  CHECK(r.code == 0);
  for (const char* id : {"A11-X1", "A11-X2", "A11-X3", "A11-X4", "A11-X5", "A11-X6", "A11-X7"}) {
    CHECK(contains(r.out, id));
  }
  CHECK(contains(r.out, "7 wells designed, 0 rejected"));
  CHECK(contains(r.out, "n/a (conventional)"));
  CHECK(contains(r.out, "pumped tau not applicable"));
  CHECK(contains(r.out, "using 8 kg/m^2"));
  CHECK(contains(r.out, "tau_rec = tau* if the pillar there is stable"));  // the rule of issue 18
  CHECK(contains(r.out, "K*_um2.cm"));
  CHECK(contains(r.out, "K*_mD.ft"));
  CHECK(contains(r.out, "no pulse schedule"));
  CHECK_FALSE(contains(r.out, "reported lambda"));  // Table 3's λ agree with E/σ at E = 34 GPa
}

TEST_CASE("json and csv formats carry the same design") {
  const Run j = run(shengli() + with_table() + " --format json");
  INFO(j.all());
  CHECK(j.code == 0);
  CHECK(contains(j.out, "\"wells\": ["));
  CHECK(contains(j.out, "\"id\": \"A11-X6\""));
  CHECK(contains(j.out, "\"pumped_in_band\": null"));  // conventional wells
  CHECK(contains(j.out, "\"rejected\": []"));
  const Run c = run(shengli() + with_table() + " --format csv");
  INFO(c.all());
  CHECK(c.code == 0);
  int lines = 0;
  for (char ch : c.out) lines += ch == '\n' ? 1 : 0;
  CHECK(lines == 8);  // header + 7 wells
  CHECK(c.out.rfind("id,type,line,mesh,", 0) == 0);
  // the τ* of A11-X2 agrees between formats
  const std::size_t at = j.out.find("\"id\": \"A11-X2\"");
  REQUIRE(at != std::string::npos);
  const std::size_t ts = j.out.find("\"tau_star\": ", at);
  const double tau_json = std::strtod(j.out.c_str() + ts + 12, nullptr);
  const std::size_t row = c.out.find("A11-X2,");
  REQUIRE(row != std::string::npos);
  std::size_t col = row;
  for (int k = 0; k < 9; ++k) col = c.out.find(',', col) + 1;  // tau_star is the 10th column
  CHECK(std::strtod(c.out.c_str() + col, nullptr) == doctest::Approx(tau_json).epsilon(1e-12));
}

TEST_CASE("json stays valid JSON for a well file with bytes that are not UTF-8") {
  // Fuzzed well files put bytes >= 0x80 into ids and cells; the JSON used to copy them raw.
  const fs::path f =
      write_file("latin1.csv", header + "A1,channel,40,30,20/40\nB\xE9\xFF,channel,40,30,20/40\n" +
                                   "C\xC3\xA9,channel,40,30,2\xB0/40\n");
  const Run r = run(quoted(f) + with_table() + " --format json");
  INFO(r.all());
  CHECK(r.code == 1);  // the good well is designed, the bad rows are listed
  nlohmann::json doc;
  REQUIRE_NOTHROW(doc = nlohmann::json::parse(r.out));
  CHECK(doc.at("schema_version") == 2);
  CHECK(doc.at("chanfrac_version").is_string());
  REQUIRE(doc.at("wells").size() == 1);
  CHECK(doc.at("wells")[0].at("id") == "A1");
  REQUIRE(doc.at("rejected").size() == 2);
  CHECK(doc.at("rejected")[0].at("line") == 3);
  CHECK(doc.at("rejected")[0].at("message").get<std::string>().find("invalid UTF-8 at byte 2") !=
        std::string::npos);
  CHECK(doc.at("rejected")[1].at("line") == 4);
}

TEST_CASE("band fraction changes the band and is checked") {
  const Run r = run(shengli() + with_table() + " --band-fraction 0.95");
  CHECK(r.code == 0);
  CHECK(contains(r.out, "K >= 0.95 K(tau*)"));
  const Run bad = run(shengli() + with_table() + " --band-fraction 1.2");
  CHECK(bad.code == 2);
  CHECK(contains(bad.err, "--band-fraction 1.2 is outside the allowed range (0, 1)"));
}

TEST_CASE("missing table: says which command makes one") {
  const Run r = run(shengli() + " --table '" + (work_dir() / "nope.h5").string() + "'");
  CHECK(r.code == 2);
  CHECK(contains(r.err, "nope.h5"));
  CHECK(contains(r.err, "chanfrac campaign run data/plans/default.toml"));
}

TEST_CASE("bad input: corrupt table and truncated table") {
  const fs::path junk = write_file("junk.h5", "this is not an HDF5 file\n");
  const Run r = run(shengli() + " --table '" + junk.string() + "'");
  INFO(r.all());
  CHECK(r.code == 2);
  CHECK(contains(r.err, "junk.h5"));
  CHECK(contains(r.err, "corrupt or wrong schema"));
  const std::string full = slurp(table_file());
  const fs::path cut = write_file("cut.h5", full.substr(0, full.size() / 2));
  const Run t = run(shengli() + " --table '" + cut.string() + "'");
  INFO(t.all());
  CHECK(t.code == 2);
  CHECK(contains(t.err, "cut.h5"));
}

TEST_CASE("bad input: wrong-schema table (an HDF5 file that is not a chanfrac table)") {
  const fs::path other = work_dir() / "other.h5";
  { H5::H5File f(other.string(), H5F_ACC_TRUNC); }
  const Run r = run(shengli() + " --table " + quoted(other));
  INFO(r.all());
  CHECK(r.code == 2);
  CHECK(contains(r.err, "other.h5"));
  CHECK(contains(r.err, "schema_version"));
  CHECK(contains(r.err, "corrupt or wrong schema"));
}

TEST_CASE("bad input: missing well file") {
  const Run r = run(quoted(work_dir() / "none.csv") + with_table());
  CHECK(r.code == 2);
  CHECK(contains(r.err, "none.csv"));
}

TEST_CASE("bad input: missing column") {
  const fs::path f = write_file("missing.csv", "id,type,modulus_GPa,mesh\nW,channel,34,30/50\n");
  const Run r = run(quoted(f) + with_table());
  CHECK(r.code == 2);
  CHECK(contains(r.err, "missing required column 'min_horizontal_stress_MPa'"));
  CHECK(contains(r.err, f.string()));
}

TEST_CASE("bad input: unknown column") {
  const fs::path f = write_file("unknown.csv", "id,type,sigma_MPa,modulus_GPa,mesh\nW,channel,50,34,30/50\n");
  const Run r = run(quoted(f) + with_table());
  CHECK(r.code == 2);
  CHECK(contains(r.err, f.string() + ":1: unknown column 'sigma_MPa'"));
}

TEST_CASE("bad input: non-number") {
  check_bad_row("nan.csv", "W,channel,5O,34,30/50", "min_horizontal_stress_MPa", "5O", "> 0");
}
TEST_CASE("bad input: negative stress") {
  check_bad_row("neg.csv", "W,channel,-50,34,30/50", "min_horizontal_stress_MPa", "-50", "> 0");
}
TEST_CASE("bad input: zero stress") {
  check_bad_row("zero.csv", "W,channel,0,34,30/50", "min_horizontal_stress_MPa", "0", "> 0");
}
TEST_CASE("bad input: unknown mesh") {
  check_bad_row("mesh.csv", "W,channel,50,34,12/20", "mesh", "12/20", "40/70, 30/50, 20/40");
}

TEST_CASE("bad input: tau outside (0, 3.66)") {
  const fs::path f = write_file("tau.csv",
                                "id,type,min_horizontal_stress_MPa,modulus_GPa,mesh,tau_reported\n"
                                "W,channel,50,34,30/50,4\n");
  const Run r = run(quoted(f) + with_table());
  CHECK(r.code == 2);
  CHECK(contains(r.all(), f.string() + ":2:"));
  CHECK(contains(r.all(), "'tau_reported' value '4'"));
  CHECK(contains(r.all(), "(0, 3.6"));
}

TEST_CASE("bad input: porosity outside (0, 1)") {
  const fs::path f = write_file("poro.csv",
                                "id,type,min_horizontal_stress_MPa,modulus_GPa,mesh,porosity_lo_fraction\n"
                                "W,channel,50,34,30/50,10.2\n");
  const Run r = run(quoted(f) + with_table());
  CHECK(r.code == 2);
  CHECK(contains(r.all(), "'porosity_lo_fraction' value '10.2'"));
  CHECK(contains(r.all(), "(0, 1)"));
}

TEST_CASE("multi-well file: good wells answered, bad ones listed, exit code 1") {
  const fs::path f =
      write_file("mixed.csv", header +
                                  "GOOD1,channel,50,34,30/50\nBAD1,channel,-5,34,30/50\n"
                                  "GOOD2,conventional,40,30,20/40\nBAD2,channel,50,34,99/99\n");
  const Run r = run(quoted(f) + with_table());
  INFO(r.all());
  CHECK(r.code == 1);
  CHECK(contains(r.out, "2 wells designed, 2 rejected"));
  CHECK(contains(r.out, "== GOOD1"));
  CHECK(contains(r.out, "== GOOD2"));
  CHECK(contains(r.out, "Rejected wells (2):"));
  CHECK(contains(r.out, f.string() + ":3: well 'BAD1'"));
  CHECK(contains(r.out, f.string() + ":5: well 'BAD2'"));
  CHECK(contains(r.err, "2 of 4 wells rejected"));
}

TEST_CASE("outside the table: rejected with a hint, read at the edge and flagged with --clamp (exit 4)") {
  const fs::path f = write_file("deep.csv", header + "DEEP,channel,70,34,30/50\nOK,channel,50,34,30/50\n");
  const Run r = run(quoted(f) + with_table());
  INFO(r.all());
  CHECK(r.code == 1);
  CHECK(contains(r.out, "well 'DEEP': outside the response table"));
  CHECK(contains(r.out, "--clamp"));
  // Issue 18: --extrapolate clamped and exited 0; it is now --clamp (old name kept) and says caveats.
  for (const char* flag : {" --clamp", " --extrapolate"}) {
    const Run x = run(quoted(f) + with_table() + flag);
    INFO(x.all());
    CHECK(x.code == 4);
    CHECK(contains(x.out, "extrapolated (clamped to the table's edge)"));
    CHECK(contains(x.err, "1 of 2 wells answered with caveats"));
  }
}

TEST_CASE("a well whose mesh the table lacks is pointed to the campaign's per-mesh table beside it") {
  auto axes = chanfrac::testing::small_axes();
  REQUIRE(axes.mesh.front().label == "40/70");
  axes.mesh.erase(axes.mesh.begin());
  const fs::path t = work_dir() / "nofine.h5";
  chanfrac::surrogate::write_table(t, chanfrac::testing::make_synthetic_table(axes, response));
  const fs::path f = write_file("fine.csv", header + "FINE,channel,50,34,40/70\nOK,channel,50,34,30/50\n");
  const std::string table_arg = " --table " + quoted(t);
  const Run none = run(quoted(f) + table_arg);
  INFO(none.all());
  CHECK(none.code == 1);
  CHECK(contains(none.out, "mesh '40/70' is not in the table"));
  CHECK(contains(none.out, "--clamp"));  // no per-mesh table yet: the clamp hint
  const fs::path sibling = work_dir() / "nofine-40-70.h5";
  fs::copy_file(table_file(), sibling, fs::copy_options::overwrite_existing);
  const Run hint = run(quoted(f) + table_arg);
  INFO(hint.all());
  CHECK(hint.code == 1);
  CHECK(contains(hint.out, "the table for 40/70 is " + sibling.string() + ": run again with --table"));
  CHECK(contains(hint.out, "== OK"));  // the other well is designed on the given table
  const Run use = run(quoted(f) + " --table " + quoted(sibling));
  INFO(use.all());
  CHECK(use.code == 0);
  CHECK(contains(use.out, "== FINE"));

  // Given a per-mesh table that holds only 40/70, a 30/50 well is pointed back to the main table.
  auto fine_only = chanfrac::testing::small_axes();
  fine_only.mesh.resize(1);
  chanfrac::surrogate::write_table(sibling, chanfrac::testing::make_synthetic_table(fine_only, response));
  const Run back = run(quoted(f) + " --table " + quoted(sibling));
  INFO(back.all());
  CHECK(back.code == 1);
  CHECK(contains(back.out, "== FINE"));
  CHECK(contains(back.out, "the table for 30/50 is " + t.string() + ": run again with --table"));
}

TEST_CASE("lambda screen and lambda cross-check are warnings, not refusals") {
  const fs::path f = write_file("lambda.csv",
                                "id,type,min_horizontal_stress_MPa,modulus_GPa,mesh,lambda_reported\n"
                                "SOFT,channel,62,16.5,30/50,\nODD,channel,50,34,30/50,0.68\n");
  // E = 16.5 GPa lies below the table's E axis: design it with --clamp (exit 4: caveats).
  const Run r = run(quoted(f) + with_table() + " --clamp");
  INFO(r.all());
  CHECK(r.code == 4);
  CHECK(contains(r.out, "< 275"));
  CHECK(contains(r.out, "reported lambda 0.68 differs from E/sigma = 680"));
}
