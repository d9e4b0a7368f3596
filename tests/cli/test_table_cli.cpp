// `chanfrac table info` end to end: write tables with the library, run the built binary (CHANFRAC_EXE)
// and compare what it prints with what the table holds; bad files give a message and exit code 2.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "support/scratch_dir.hpp"
#include "support/synthetic_table.hpp"
#include "surrogate/table_info.hpp"
#include "surrogate/table_io.hpp"

namespace fs = std::filesystem;
using namespace chanfrac::surrogate;

namespace {

struct Run {
  int code;
  std::string output;  ///< stdout and stderr together
};

Run run(const std::string& args) {
  const std::string cmd = std::string("'") + CHANFRAC_EXE + "' table " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// The number after `"key": ` at or after position `from` in a JSON text.
double json_number(const std::string& json, const std::string& key, std::size_t from = 0) {
  const std::string tag = "\"" + key + "\": ";
  const std::size_t at = json.find(tag, from);
  REQUIRE_MESSAGE(at != std::string::npos, "key ", key, " missing in ", json);
  return std::strtod(json.c_str() + at + tag.size(), nullptr);
}

fs::path scratch() { return chanfrac::testing::scratch_dir("table_cli"); }

/// small_axes() with the 20/40, τ = 3 row unfinished and 1–3 seeds per node.
Table sample() {
  Table t = chanfrac::testing::make_synthetic_table(
      chanfrac::testing::small_axes(), chanfrac::testing::plausible_response,
      [](const Mesh& m, double, double, double tau, double) { return !(m.label == "20/40" && tau == 3.0); });
  for (std::size_t k = 0; k < t.axes.size(); ++k) {
    if (t.valid[k]) t.seeds[k] = 1 + static_cast<int>(k % 3);
  }
  t.provenance.generator_version = "9.9.9-test";
  t.provenance.plan_text = "[axes]\nstress_MPa = [2.5, 62.5]\n";
  return t;
}

}  // namespace

TEST_CASE("table info (text) shows schema, provenance, axes in edge units, fields and validity") {
  const fs::path dir = scratch();
  const fs::path file = dir / "t.h5";
  const Table t = sample();
  write_table(file, t);
  const Run r = run("info '" + file.string() + "'");
  INFO(r.output);
  CHECK(r.code == 0);
  for (const char* part :
       {"schema version", "9.9.9-test", "synthetic", "shape [3, 3, 4, 10, 25] = 9000 nodes",
        "20/40 (d 0.42-0.84 mm, d_ave 0.63 mm)", "6, 8, 10 kg/m^2", "28, 32, 36, 41 GPa", "2.5, 5, 7.5",
        "62.5 MPa", "porosity", "channel_aperture", "initial_bonds", "8700 of 9000 (96.67 %)", "1 to 3",
        "| stress_MPa = [2.5, 62.5]"}) {
    CHECK_MESSAGE(contains(r.output, part), std::string(part));
  }
}

TEST_CASE("table info --format json: numbers agree with the table") {
  const fs::path dir = scratch();
  const fs::path file = dir / "t.h5";
  const Table t = sample();
  write_table(file, t);
  const Run r = run("info '" + file.string() + "' --format json");
  INFO(r.output);
  REQUIRE(r.code == 0);
  std::size_t valid = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < t.axes.size(); ++k) {
    if (!t.valid[k]) continue;
    ++valid;
    lo = std::min(lo, t.at(Field::channel_aperture, k));
    hi = std::max(hi, t.at(Field::channel_aperture, k));
  }
  CHECK(json_number(r.output, "table_schema_version") == schema_version);
  CHECK(json_number(r.output, "schema_version") == chanfrac::surrogate::table_info_schema_version);
  CHECK(nlohmann::json::accept(r.output));
  CHECK(json_number(r.output, "nodes") == static_cast<double>(t.axes.size()));
  CHECK(json_number(r.output, "valid_nodes") == static_cast<double>(valid));
  CHECK(json_number(r.output, "valid_fraction") ==
        doctest::Approx(static_cast<double>(valid) / static_cast<double>(t.axes.size())));
  const std::size_t ap = r.output.find("\"name\": \"channel_aperture\"");
  REQUIRE(ap != std::string::npos);
  CHECK(contains(r.output.substr(ap, 80), "\"units\": \"mm\""));
  CHECK(json_number(r.output, "min", ap) == doctest::Approx(lo * 1e3).epsilon(1e-12));
  CHECK(json_number(r.output, "max", ap) == doctest::Approx(hi * 1e3).epsilon(1e-12));
  const std::size_t seeds = r.output.find("\"seeds\": ");
  CHECK(json_number(r.output, "min", seeds) == 1);
  CHECK(json_number(r.output, "max", seeds) == 3);
  const nlohmann::json doc = nlohmann::json::parse(r.output);
  const auto& stress = doc.at("axes").at("stress_MPa");
  REQUIRE(stress.size() >= 3);
  CHECK(stress[0] == 2.5);
  CHECK(stress[1] == 5.0);
  CHECK(stress[2] == 7.5);
  CHECK(contains(r.output, "\"d_ave_mm\": 0.63"));
  CHECK(contains(r.output, "\"plan\": \"[axes]\\nstress_MPa = [2.5, 62.5]\\n\""));
}

TEST_CASE("table info refuses bad files with the file name, the problem and exit code 2") {
  const fs::path dir = scratch();
  const fs::path text = dir / "notes.h5";
  std::ofstream(text) << "this is not a table\n";
  Run r = run("info '" + text.string() + "'");
  CHECK(r.code == 2);
  CHECK(contains(r.output, text.string()));
  CHECK(contains(r.output, "not an HDF5 file"));

  r = run("info '" + (dir / "absent.h5").string() + "'");
  CHECK(r.code == 2);
  CHECK(contains(r.output, "absent.h5"));
  CHECK(contains(r.output, "no such file"));

  const fs::path good = dir / "good.h5";
  write_table(good, sample());
  std::ifstream in(good, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path cut = dir / "cut.h5";
  std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 3));
  r = run("info '" + cut.string() + "'");
  INFO(r.output);
  CHECK(r.code == 2);
  CHECK(contains(r.output, "cut.h5"));
  CHECK(contains(r.output, "corrupt"));

  r = run("info '" + good.string() + "' --format xml");
  CHECK(r.code == 2);
  CHECK(contains(r.output, "--format xml"));
}
