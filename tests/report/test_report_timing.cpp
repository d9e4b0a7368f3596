// Report generation time on a production-sized table ([3, 3, 4, 10, 25] nodes, the synthetic helper's
// small_axes) with the default options. Printed as a test message, not asserted: the target is < 30 s.
#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "report/report.hpp"
#include "support/synthetic_table.hpp"
#include "surrogate/interpolator.hpp"

using namespace chanfrac;

TEST_CASE("report on a production-sized table: time it") {
  const surrogate::Surrogate s(
      testing::make_synthetic_table(testing::small_axes(), testing::plausible_response));
  const auto shape = s.table().axes.shape();
  const std::filesystem::path dir =
      std::filesystem::path(CHANFRAC_BINARY_DIR) / "tests" / "report_out" / "timing";
  std::filesystem::remove_all(dir);
  const report::Options o;
  const auto t0 = std::chrono::steady_clock::now();
  const auto sum = report::write_report(s, {}, dir, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(sum.skipped.empty());
  CHECK(std::filesystem::exists(dir / "index.html"));
  REQUIRE(sum.sobol.size() == 2);
  MESSAGE("report on a [", shape[0], ",", shape[1], ",", shape[2], ",", shape[3], ",", shape[4],
          "] table: ", sum.figures.size(), " figures in ", seconds, " s (Sobol N = ", o.sobol_samples, ", ",
          sum.sobol[0].result.evaluations, " K* runs; max index change N→2N: K* ",
          sum.sobol[0].result.max_change, ", K(τ) ", sum.sobol[1].result.max_change, ", tolerance ",
          o.sobol_tolerance, ")");
}
