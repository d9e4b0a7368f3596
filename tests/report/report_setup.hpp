#pragma once
// The report library tests' setup (tests/report/*.cpp), beside report_checks.hpp: the test well and the
// quick report options. Needs the report and wells libraries (report_checks.hpp does not).
#include <cstddef>
#include <optional>
#include <string>

#include "report/report.hpp"
#include "report_checks.hpp"
#include "wells/wells.hpp"

namespace report_checks {

/// The report tests' channel well: σ_hmin 45 MPa, E 34 GPa, 30/50 mesh, pumped t_p/t_f = 120 s / 108 s,
/// c given unless `concentration` is empty.
inline chanfrac::wells::Well channel_well(const std::string& id, std::optional<double> concentration = 8.0) {
  chanfrac::wells::Well w{};
  w.id = id;
  w.fracturing_type = "channel";
  w.min_horizontal_stress_Pa = 45e6;
  w.modulus_Pa = 34e9;
  w.mesh = "30/50";
  w.concentration_kg_m2 = concentration;
  w.t_p_s = 120.0;
  w.t_f_s = 108.0;
  return w;
}

/// Report options of the tests: `sobol` Sobol rows (the minimum 8 by default) and `replicates` bootstrap
/// replicates (0: no intervals), to keep each report a few seconds.
inline chanfrac::report::Options quick_options(int replicates = 0, std::size_t sobol = 8) {
  chanfrac::report::Options o;
  o.sobol_samples = sobol;
  o.replicates = replicates;
  return o;
}

}  // namespace report_checks
