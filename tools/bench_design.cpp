// bench_design: wall time of `design` for the seven Shengli A11 wells (data/wells/shengli-a11.csv) on an
// in-memory table of the production shape (3 mesh × 3 conc × 4 E × 10 τ × 25 σ).
// THE TABLE IS SYNTHETIC (tests/support/synthetic_table.hpp's invented response): for timing only, its
// numbers are not DEM results. Usage: bench_design [runs=11] [wells.csv]. Prints the median of the runs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "design/design.hpp"
#include "support/synthetic_table.hpp"
#include "surrogate/interpolator.hpp"
#include "tool_args.hpp"
#include "wells/wells.hpp"

namespace {

/// Saturating channel aperture in τ (so K(τ) has an interior optimum) over the helper's plausible response.
double response(chanfrac::surrogate::Field f, const chanfrac::surrogate::Mesh& m, double c, double E,
                double tau, double sigma) {
  if (f == chanfrac::surrogate::Field::channel_aperture) {
    return 2.0e-3 * tau / (tau + 0.35) * (1.0 - sigma / 150e6) * std::sqrt(E / 32e9);
  }
  return chanfrac::testing::plausible_response(f, m, c, E, tau, sigma);
}

}  // namespace

constexpr const char* usage =
    "bench_design: in-process wall time of `design` for the wells of a well file on a SYNTHETIC table of\n"
    "the production shape (timing only). Process wall time of `chanfrac design`: tools/bench_startup.py.\n"
    "Usage: bench_design [RUNS (default 11, at least 5)] [WELLS.csv (default data/wells/shengli-a11.csv)]\n"
    "Example: bench_design 21\n"
    "Exit codes: 0 ok, 3 error.\n";

int main(int argc, char** argv) {
  using namespace chanfrac;
  if (tools::help_or_version(argc, argv, "bench_design", usage)) return 0;
  const int runs = argc > 1 ? std::max(5, std::atoi(argv[1])) : 11;
  const std::string file =
      argc > 2 ? argv[2] : std::string(CHANFRAC_SOURCE_DIR) + "/data/wells/shengli-a11.csv";
  try {
    const wells::WellFile wf = wells::read_wells(file);
    const surrogate::Surrogate s(testing::make_synthetic_table(testing::small_axes(), response));
    const auto shape = s.table().axes.shape();
    std::printf(
        "bench_design: SYNTHETIC table (timing only) %zux%zux%zux%zux%zu, %zu wells from %s, %d runs\n",
        shape[0], shape[1], shape[2], shape[3], shape[4], wf.wells.size(), file.c_str(), runs);
    const design::Options o;
    std::vector<double> ms;
    double checksum = 0.0;
    for (int k = 0; k < runs; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      for (const auto& w : wf.wells) checksum += design::design_well(s, w, o).tau_star;
      const auto t1 = std::chrono::steady_clock::now();
      ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    std::printf("median %.2f ms per %zu-well design (min %.2f, max %.2f ms; checksum %.6f)\n",
                ms[ms.size() / 2], wf.wells.size(), ms.front(), ms.back(), checksum / runs);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_design: %s\n", e.what());
    return 3;
  }
  return 0;
}
