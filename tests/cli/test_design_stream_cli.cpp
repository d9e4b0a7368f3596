// `chanfrac design` writes json, csv and stages well by well (issue 19 item 9: 100k wells built one
// ~700 MB string): the streamed output of a multi-well run is byte for byte what the whole-document
// functions (design_json, design_csv, design_stages_csv) give for the same wells; a standard output
// that cannot be written stops the run non-zero; progress goes to standard error only when asked
// (or on a terminal). Runs the built binary on the shipped table and the Shengli wells plus variants.
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "design/design.hpp"
#include "design/design_output.hpp"
#include "design/recommend.hpp"
#include "surrogate/interpolator.hpp"
#include "surrogate/table_io.hpp"
#include "wells/wells.hpp"

namespace fs = std::filesystem;
using namespace chanfrac;

namespace {

const fs::path& work_dir() {
  static const fs::path d = [] {
    const fs::path p = fs::temp_directory_path() / ("chanfrac_design_stream_" + std::to_string(getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

const std::string table = std::string(CHANFRAC_SOURCE_DIR) + "/data/tables/default.h5";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// 'text' for the shell (built by appending: GCC 12's -Wrestrict misfires on "lit" + std::string&&).
std::string quoted(const std::string& text) {
  std::string q = "'";
  q += text;
  q += "'";
  return q;
}

struct Run {
  int code;
  std::string out, err;
};

/// `chanfrac design ARGS >OUT 2>ERR` (OUT: a file in the work folder, or `out` if given).
Run design_cli(const std::string& args, const std::string& out = "") {
  const fs::path o = work_dir() / "stdout.txt", e = work_dir() / "stderr.txt";
  std::string cmd = quoted(CHANFRAC_EXE);
  cmd += " design ";
  cmd += args;
  cmd += " >";
  cmd += out.empty() ? quoted(o.string()) : out;
  cmd += " 2>";
  cmd += quoted(e.string());
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out.empty() ? slurp(o) : "", slurp(e)};
}

/// The 7 Shengli wells and 5 variants of them at other stresses: 12 wells, all inside the table.
fs::path twelve_wells() {
  std::ifstream in(std::string(CHANFRAC_SOURCE_DIR) + "/data/wells/shengli-a11.csv");
  std::string header, line;
  std::vector<std::string> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header.empty()) {
      header = line;
    } else {
      rows.push_back(line);
    }
  }
  std::string text = header + "\n";
  for (const auto& r : rows) text += r + "\n";
  for (int i = 0; i < 5; ++i) {
    std::string r = rows[static_cast<std::size_t>(i)];
    std::string id = "V";
    id += std::to_string(i);
    r.replace(0, r.find(','), id);
    // 8th column: min_horizontal_stress_MPa
    std::size_t at = 0;
    for (int c = 0; c < 7; ++c) at = r.find(',', at) + 1;
    r.replace(at, r.find(',', at) - at, std::to_string(40 + 3 * i));
    text += r + "\n";
  }
  const fs::path p = work_dir() / "wells12.csv";
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

/// The same run in-process, as one document: what `design` wrote before it streamed.
design::DesignRun whole_run(const surrogate::Surrogate& s, const wells::WellFile& file) {
  design::Options opts;
  opts.uncertainty = design::UncertaintyOptions{.replicates = 10};
  design::DesignRun run{table, 0.9, {}, {}, design::recommendation_rule(opts.stability), opts.units};
  run.table_has_conventional = s.has_conventional();
  for (const auto& w : file.wells) run.designed.push_back({&w, design::design_well(s, w, opts)});
  return run;
}

}  // namespace

TEST_CASE("design streams json, csv and stages identical to the whole documents for many wells") {
  const fs::path wells_file = twelve_wells();
  const wells::WellFile file = wells::read_wells(wells_file);
  REQUIRE(file.wells.size() == 12);
  const surrogate::Surrogate s(surrogate::read_table(table));
  const design::DesignRun run = whole_run(s, file);
  std::string args = quoted(wells_file.string());
  args += " --table ";
  args += quoted(table);
  args += " --replicates 10";

  const Run json = design_cli(args + " --format json");
  INFO(json.err);
  CHECK(json.code == 0);
  CHECK(json.err.empty());  // no progress into a file unless asked
  CHECK(json.out == design::design_json(run));
  CHECK(nlohmann::json::parse(json.out).at("wells").size() == 12);

  const Run csv = design_cli(args + " --format csv");
  CHECK(csv.code == 0);
  CHECK(csv.out == design::design_csv(run));
  const Run stages = design_cli(args + " --format stages");
  CHECK(stages.code == 0);
  CHECK(stages.out == design::design_stages_csv(run));
}

TEST_CASE("design with rejected rows streams a complete document; a full stdout fails non-zero") {
  const fs::path wells_file = twelve_wells();
  { std::ofstream(wells_file, std::ios::app) << "BAD,channel,,,,,,abc,,,,,,,,,30/50,34,,,,\n"; }
  std::string args = quoted(wells_file.string());
  args += " --table ";
  args += quoted(table);
  args += " --replicates 0";
  const Run r = design_cli(args + " --format json --progress");
  INFO(r.err);
  CHECK(r.code == 1);
  const auto doc = nlohmann::json::parse(r.out);
  CHECK(doc.at("wells").size() == 12);
  REQUIRE(doc.at("rejected").size() == 1);
  CHECK(doc.at("rejected")[0].at("id") == "BAD");
  CHECK(r.err.find("design: 12 of 12 wells, 1 rejected") != std::string::npos);  // --progress, not a tty

  if (access("/dev/full", W_OK) != 0) {
    MESSAGE("/dev/full is not writable here: skipped");
    return;
  }
  for (const char* format : {"json", "csv", "stages"}) {
    const Run full = design_cli(args + " --no-progress --format " + format, "/dev/full");
    INFO(format << ": " << full.err);
    CHECK(full.code == 3);
    CHECK(full.err.find("cannot write standard output") != std::string::npos);
  }
}
