// `chanfrac conductivity` end to end: run the built binary (CHANFRAC_EXE) and read what it prints.
#include <doctest/doctest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <string>

#include "model/conductivity.hpp"
#include "model/mesh.hpp"
#include "model/units.hpp"

namespace {

struct Run {
  int code;
  std::string output;  ///< stdout and stderr together
};

Run run(const std::string& args) {
  const std::string cmd = std::string("'") + CHANFRAC_EXE + "' conductivity " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// The number after "key": in a flat JSON object (the CLI's json_num gives round-trip precision).
double json_number(const std::string& json, const std::string& key) {
  const std::string tag = "\"" + key + "\": ";
  const std::size_t at = json.find(tag);
  REQUIRE_MESSAGE(at != std::string::npos, "key ", key, " missing in ", json);
  return std::strtod(json.c_str() + at + tag.size(), nullptr);
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

void check_rejected(const std::string& args, std::initializer_list<const char*> fragments,
                    bool exit_2 = true) {
  const Run r = run(args);
  INFO("args: ", args, "\noutput: ", r.output);
  if (exit_2) {
    CHECK(r.code == 2);
  } else {
    CHECK(r.code != 0);
  }
  for (const char* f : fragments) CHECK(contains(r.output, f));
}

}  // namespace

TEST_CASE("json output matches the library") {
  const Run r = run("--porosity 0.35 --aperture-mm 3 --mesh 20/40 --tau 0.75 --format json");
  INFO(r.output);
  REQUIRE(r.code == 0);
  namespace m = chanfrac::model;
  namespace u = chanfrac::units;
  const double ratio = m::r_over_l_from_tau(0.75);
  const m::Conductivity c = m::evaluate(0.35, u::m_from_mm(3.0), m::d_ave_m("20/40"), ratio);
  CHECK(json_number(r.output, "r_over_l") == doctest::Approx(ratio).epsilon(1e-14));
  CHECK(json_number(r.output, "tau") == doctest::Approx(0.75).epsilon(1e-14));
  CHECK(json_number(r.output, "d_ave_mm") == doctest::Approx(0.63).epsilon(1e-14));  // the sieve d_ave
  CHECK(json_number(r.output, "k_p_um2") == doctest::Approx(u::um2_from_m2(c.k_p)).epsilon(1e-14));
  CHECK(json_number(r.output, "k_f_um2") == doctest::Approx(u::um2_from_m2(c.k_f)).epsilon(1e-14));
  CHECK(json_number(r.output, "k_0_um2") == doctest::Approx(u::um2_from_m2(c.k_0)).epsilon(1e-14));
  CHECK(json_number(r.output, "k_0_D") == doctest::Approx(u::darcy_from_m2(c.k_0)).epsilon(1e-14));
  CHECK(json_number(r.output, "K_um2_cm") == doctest::Approx(u::um2_cm_from_m3(c.K)).epsilon(1e-14));
  // The two conductivity units differ by 33.24 (DESIGN.md §3); k_f = w²/12 with w = 3 mm is 7.5e5 µm².
  CHECK(json_number(r.output, "K_mD_ft") / json_number(r.output, "K_um2_cm") ==
        doctest::Approx(33.24).epsilon(2e-4));
  CHECK(json_number(r.output, "k_f_um2") == doctest::Approx(7.5e5).epsilon(1e-14));
  CHECK(contains(r.output, "\"mesh\": \"20/40\""));
}

TEST_CASE("text output with d_ave and r/l") {
  const Run r = run("--porosity 0.3 --aperture-mm 2.5 --d-ave-mm 0.9 --r-over-l 0.3");
  INFO(r.output);
  REQUIRE(r.code == 0);
  for (const char* f : {"k_p", "k_f", "k_0", "µm²·cm", "mD·ft", "tau", "r/l"}) CHECK(contains(r.output, f));
  namespace m = chanfrac::model;
  const double tau = m::tau_from_r_over_l(0.3);
  char expected[64];
  std::snprintf(expected, sizeof expected, " %.6g\n", tau);  // printed with 6 significant digits
  CHECK(contains(r.output, expected));
}

TEST_CASE("values out of range: exit 2, message names the option, the value and the range") {
  const std::string ok_size = " --mesh 30/50";
  const std::string ok_geom = " --tau 1";
  check_rejected("--porosity 1.5 --aperture-mm 3" + ok_size + ok_geom, {"--porosity", "1.5", "(0, 1)"});
  check_rejected("--porosity 0 --aperture-mm 3" + ok_size + ok_geom, {"--porosity", "(0, 1)"});
  check_rejected("--porosity 0.3 --aperture-mm -1" + ok_size + ok_geom, {"--aperture-mm", "-1", "(0, inf)"});
  check_rejected("--porosity 0.3 --aperture-mm 3 --d-ave-mm 0" + ok_geom, {"--d-ave-mm", "0", "(0, inf)"});
  check_rejected("--porosity 0.3 --aperture-mm 3 --mesh 16/30" + ok_geom,
                 {"--mesh", "16/30", "40/70, 30/50, 20/40"});
  check_rejected("--porosity 0.3 --aperture-mm 3" + ok_size + " --tau 4", {"--tau", "4", "(0, 3.659"});
  check_rejected("--porosity 0.3 --aperture-mm 3" + ok_size + " --tau -0.5", {"--tau", "-0.5"});
  check_rejected("--porosity 0.3 --aperture-mm 3" + ok_size + " --r-over-l 0.5",
                 {"--r-over-l", "0.5", "(0, 0.5)"});
  check_rejected("--porosity 0.3 --aperture-mm 3" + ok_size + ok_geom + " --format xml",
                 {"--format", "xml", "json"});
}

TEST_CASE("malformed command lines: non-zero exit, message names the option") {
  // These are caught by CLI11 while parsing (its own exit codes, see main.cpp).
  check_rejected("--aperture-mm 3 --mesh 30/50 --tau 1", {"--porosity"}, false);
  check_rejected("--porosity abc --aperture-mm 3 --mesh 30/50 --tau 1", {"--porosity", "abc"}, false);
  check_rejected("--porosity 0.3 --aperture-mm 3 --tau 1", {"--mesh", "--d-ave-mm"}, false);
  check_rejected("--porosity 0.3 --aperture-mm 3 --mesh 30/50 --d-ave-mm 1 --tau 1", {"--mesh", "--d-ave-mm"},
                 false);
  check_rejected("--porosity 0.3 --aperture-mm 3 --mesh 30/50", {"--tau", "--r-over-l"}, false);
  check_rejected("--porosity 0.3 --aperture-mm 3 --mesh 30/50 --tau 1 --r-over-l 0.3",
                 {"--tau", "--r-over-l"}, false);
}
