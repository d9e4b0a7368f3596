// Table model: indexing, field names, allocation, validation, and the synthetic-table test helper.
#include <doctest/doctest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "support/synthetic_table.hpp"
#include "surrogate/table.hpp"

using namespace chanfrac::surrogate;
using chanfrac::testing::make_synthetic_table;

TEST_CASE("flat index is row-major over [mesh, conc, E, tau, sigma] and a bijection") {
  const Axes a = chanfrac::testing::tiny_axes();
  CHECK(a.size() == 2u * 2u * 2u * 3u * 4u);
  std::set<std::size_t> seen;
  std::size_t expected = 0;
  for (std::size_t im = 0; im < 2; ++im)
    for (std::size_t ic = 0; ic < 2; ++ic)
      for (std::size_t ie = 0; ie < 2; ++ie)
        for (std::size_t it = 0; it < 3; ++it)
          for (std::size_t is = 0; is < 4; ++is) {
            CHECK(a.index(im, ic, ie, it, is) == expected++);
            seen.insert(a.index(im, ic, ie, it, is));
          }
  CHECK(seen.size() == a.size());
}

TEST_CASE("field names round-trip and unknown names are refused with the list") {
  for (std::size_t i = 0; i < field_count; ++i) {
    const auto f = static_cast<Field>(i);
    CHECK(field_from_name(field_name(f)) == f);
    CHECK(std::string(field_units(f)).size() > 0);
  }
  CHECK(std::string(field_units(Field::channel_aperture)) == "m");
  CHECK(std::string(field_units(Field::porosity)) == "1");
  try {
    (void)field_from_name("permeability");
    FAIL("expected invalid_argument");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()).find("channel_aperture") != std::string::npos);
  }
}

TEST_CASE("allocate gives NaN values, zero spread and an all-invalid mask; validate accepts it") {
  const Table t = Table::allocate(chanfrac::testing::tiny_axes());
  for (std::size_t i = 0; i < field_count; ++i) {
    CHECK(t.values[i].size() == t.axes.size());
    CHECK(std::isnan(t.values[i][0]));
    CHECK(t.spread[i][5] == 0.0);
  }
  CHECK(t.valid[3] == 0);
  CHECK_NOTHROW(validate(t));
}

TEST_CASE("synthetic helper evaluates the callable at every node and marks it valid") {
  const Table t = make_synthetic_table(
      chanfrac::testing::small_axes(), [](Field f, const Mesh& m, double c, double E, double tau, double s) {
        return static_cast<double>(f) + m.d_ave_m + c + E * 1e-9 + tau + s * 1e-6;
      });
  CHECK_NOTHROW(validate(t));
  const Axes& a = t.axes;
  const std::size_t k = a.index(2, 1, 3, 4, 7);
  CHECK(t.at(Field::pillar_height, k) ==
        doctest::Approx(3.0 + a.mesh[2].d_ave_m + a.concentration_kg_m2[1] + 41.0 + a.tau[4] + 20.0));
  CHECK(t.valid[k] == 1);
  CHECK(t.seeds[k] == 1);

  const Table masked = make_synthetic_table(
      chanfrac::testing::tiny_axes(), chanfrac::testing::plausible_response,
      [](const Mesh&, double, double, double tau, double s) { return !(tau > 2.0 && s > 50e6); });
  CHECK_NOTHROW(validate(masked));
  std::size_t invalid = 0;
  for (auto v : masked.valid) invalid += v ? 0u : 1u;
  CHECK(invalid == 2u * 2u * 2u);  // one tau node × one sigma node per (mesh, c, E)
}

TEST_CASE("validate refuses non-increasing axes, bad meshes, wrong sizes and NaN at valid nodes") {
  auto good = [] {
    return make_synthetic_table(chanfrac::testing::tiny_axes(), chanfrac::testing::plausible_response);
  };
  {
    Table t = good();
    t.axes.tau[1] = t.axes.tau[0];
    CHECK_THROWS_WITH_AS(validate(t), doctest::Contains("tau"), std::invalid_argument);
  }
  {
    Table t = good();
    std::swap(t.axes.mesh[0], t.axes.mesh[1]);
    CHECK_THROWS_WITH_AS(validate(t), doctest::Contains("mesh"), std::invalid_argument);
  }
  {
    Table t = good();
    t.axes.mesh[0].d_min_m = 2.0 * t.axes.mesh[0].d_ave_m;
    CHECK_THROWS_WITH_AS(validate(t), doctest::Contains("d_min"), std::invalid_argument);
  }
  {
    Table t = good();
    t.values[2].pop_back();
    CHECK_THROWS_WITH_AS(validate(t), doctest::Contains("pillar_aperture"), std::invalid_argument);
  }
  {
    Table t = good();
    t.at(Field::porosity, 7) = std::nan("");
    CHECK_THROWS_WITH_AS(validate(t), doctest::Contains("porosity"), std::invalid_argument);
    t.valid[7] = 0;
    CHECK_NOTHROW(validate(t));
  }
}

TEST_CASE("companion table names: mesh tags, sibling files, mesh lookup") {
  using chanfrac::surrogate::mesh_file_tag;
  using chanfrac::surrogate::sibling_table;
  CHECK(mesh_file_tag("20/40") == "20-40");
  CHECK(mesh_file_tag("40/70") == "40-70");
  CHECK(sibling_table("data/tables/default.h5", "grid") ==
        std::filesystem::path("data/tables/default-grid.h5"));
  CHECK(sibling_table("data/tables/default.h5", mesh_file_tag("20/40")) ==
        std::filesystem::path("data/tables/default-20-40.h5"));
  CHECK(sibling_table("t.h5", "{mesh}") == std::filesystem::path("t-{mesh}.h5"));  // no folder
  CHECK(sibling_table("d/t", "grid") == std::filesystem::path("d/t-grid"));        // no extension
  const auto ax = chanfrac::testing::small_axes();
  CHECK(ax.has_mesh("30/50"));
  CHECK_FALSE(ax.has_mesh("99/99"));
  CHECK_FALSE(ax.has_mesh(""));
}
