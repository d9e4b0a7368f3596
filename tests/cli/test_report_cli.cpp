// `chanfrac report` end to end: a synthetic table written to HDF5, the binary run on it, its summary and
// files checked; bad options give exit code 2.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <sys/wait.h>

#include "report/report_checks.hpp"
#include "support/synthetic_table.hpp"
#include "surrogate/table_io.hpp"

namespace fs = std::filesystem;

namespace {

struct Run {
  int code;
  std::string out;
};

Run run(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(CHANFRAC_EXE) + " " + args + " > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, report_checks::slurp(log)};
}

}  // namespace

TEST_CASE("chanfrac report writes the report and prints its summary") {
  const fs::path dir = fs::path(CHANFRAC_BINARY_DIR) / "tests" / "report_out" / "cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path table = dir / "tiny.h5";
  chanfrac::surrogate::write_table(
      table, chanfrac::testing::make_synthetic_table(chanfrac::testing::tiny_axes(),
                                                     chanfrac::testing::plausible_response));
  const fs::path out = dir / "report";
  const Run r = run("report --table '" + table.string() + "' --out '" + out.string() + "' --sobol-samples 16",
                    dir / "stdout.txt");
  CAPTURE(r.out);
  CHECK(r.code == 0);
  CHECK(fs::exists(out / "index.html"));
  CHECK(fs::exists(out / "fig16_conductivity_vs_tau_by_stress.png"));
  CHECK(r.out.find("Figures written:") != std::string::npos);
  CHECK(r.out.find("Sobol indices of K*") != std::string::npos);
  CHECK(r.out.find("index.html") != std::string::npos);

  const Run bad =
      run("report --table '" + table.string() + "' --out '" + out.string() + "' --band-fraction 1.5",
          dir / "bad.txt");
  CHECK(bad.code == 2);
  CHECK(bad.out.find("--band-fraction") != std::string::npos);
  const Run missing = run("report --table '" + (dir / "none.h5").string() + "' --out '" + out.string() + "'",
                          dir / "missing.txt");
  CHECK(missing.code != 0);
}
