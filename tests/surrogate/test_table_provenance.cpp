// The DEM-size provenance of a table (surrogate/table_io.hpp): grain_size and initial_pillar_height_m
// round trip, and the rules for tables written before the attributes existed (attributes deleted here
// with raw HDF5 calls; the shipped tables are such tables).
#include <H5Cpp.h>
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "support/synthetic_table.hpp"
#include "surrogate/table_io.hpp"

namespace fs = std::filesystem;
using namespace chanfrac::surrogate;

namespace {

fs::path scratch_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("chanfrac_test_provenance_" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::remove(dir / name);
  return dir / name;
}

Table small(const std::string& plan_text) {
  Table t = chanfrac::testing::make_synthetic_table(chanfrac::testing::tiny_axes(),
                                                    chanfrac::testing::plausible_response);
  t.provenance.plan_text = plan_text;
  return t;
}

void delete_root_attrs(const fs::path& file) {
  H5::H5File f(file.string(), H5F_ACC_RDWR);
  H5::Group root = f.openGroup("/");
  root.removeAttr("grain_size");
  root.removeAttr("initial_pillar_height_m");
}

}  // namespace

TEST_CASE("grain_size and initial_pillar_height_m round trip") {
  const fs::path file = scratch_file("round_trip.h5");
  Table t = small("[axes]\n");
  t.provenance.grain_size = "sieve-diameter";
  t.provenance.initial_pillar_height_m = 5.25e-3;
  write_table(file, t);
  const Table r = read_table(file);
  CHECK(r.provenance.grain_size == "sieve-diameter");
  CHECK(r.provenance.initial_pillar_height_m == 5.25e-3);
  CHECK(r.provenance.initial_pillar_height_source == "table attribute initial_pillar_height_m");
}

TEST_CASE("a table without the attributes reads as paper-radius, h0 from its plan text or 6 mm") {
  const fs::path plain = scratch_file("old_plain.h5");
  Table t = small("[resolution]\nrock_radius_mm = 0.5\n");
  t.provenance.grain_size = "sieve-diameter";
  t.provenance.initial_pillar_height_m = 4e-3;
  write_table(plain, t);
  delete_root_attrs(plain);
  const Table a = read_table(plain);
  CHECK(a.provenance.grain_size == "paper-radius");
  CHECK(a.provenance.initial_pillar_height_m == 6e-3);
  CHECK(a.provenance.initial_pillar_height_source.find("6 mm") != std::string::npos);

  const fs::path with_h = scratch_file("old_with_height.h5");
  write_table(with_h,
              small("[resolution]\n  pillar_height_mm = 7.5   # taller pillars\nrock_radius_mm = 0.5\n"));
  delete_root_attrs(with_h);
  const Table b = read_table(with_h);
  CHECK(b.provenance.initial_pillar_height_m == doctest::Approx(7.5e-3).epsilon(1e-15));
  CHECK(b.provenance.initial_pillar_height_source.find("pillar_height_mm") != std::string::npos);
}

TEST_CASE("plan-text rule for h0: only a `pillar_height_mm = X` line counts") {
  CHECK(pillar_height_from_plan_text_m("pillar_height_mm = 5\n") == doctest::Approx(5e-3));
  CHECK(std::isnan(pillar_height_from_plan_text_m("# pillar_height_mm = 5\n")));
  CHECK(std::isnan(pillar_height_from_plan_text_m("geometry = \"h0 = 6 mm\"\n")));
  CHECK(std::isnan(pillar_height_from_plan_text_m("")));
}

TEST_CASE("the shipped tables predate the attributes: paper-radius, 6 mm") {
  for (const char* name : {"default.h5", "default-20-40.h5", "default-grid.h5"}) {
    CAPTURE(name);
    const Table t = read_table(fs::path(CHANFRAC_SOURCE_DIR) / "data/tables" / name);
    CHECK(t.provenance.grain_size == "paper-radius");
    CHECK(t.provenance.initial_pillar_height_m == 6e-3);
    // Its DEM grains are twice the sieve size: 30/50 stored as 0.60-1.20 mm.
    for (const Mesh& m : t.axes.mesh) {
      if (m.label == "30/50") CHECK(m.d_ave_m == doctest::Approx(0.90e-3).epsilon(1e-12));
    }
  }
}
