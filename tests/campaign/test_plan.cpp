// Plan parsing, validation messages, expansion and point keys.
#include <doctest/doctest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "campaign/plan.hpp"
#include "campaign/store.hpp"
#include "campaign_test_util.hpp"
#include "model/conductivity.hpp"
#include "model/mesh.hpp"

using namespace chanfrac;
using namespace chanfrac::campaign;

namespace {

std::string base_plan() { return testing::small_plan("/tmp/unused"); }

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  REQUIRE_MESSAGE(pos != std::string::npos, from);
  return text.replace(pos, from.size(), to);
}

/// The message of the std::invalid_argument that parsing `text` throws (fails the test if none).
std::string error_of(const std::string& text) {
  try {
    (void)parse_plan(text, "bad.toml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  FAIL("plan was accepted");
  return {};
}

void check_error(const std::string& text, std::initializer_list<const char*> parts) {
  const std::string msg = error_of(text);
  CAPTURE(msg);
  CHECK(msg.find("bad.toml:") == 0);  // file (and line) first
  for (const char* p : parts) CHECK_MESSAGE(msg.find(p) != std::string::npos, p);
}

}  // namespace

TEST_CASE("a valid plan is read in SI units and expanded in table order") {
  const Plan p = parse_plan(base_plan(), "small.toml");
  CHECK(p.name == "small");
  REQUIRE(p.meshes.size() == 2);
  CHECK(p.meshes[0].label == "40/70");
  CHECK(p.meshes[0].d_min_m == doctest::Approx(0.42e-3));  // radius 0.21 mm -> diameter 0.42 mm
  CHECK(p.meshes[1].d_max_m == doctest::Approx(1.68e-3));
  CHECK(p.modulus_Pa == std::vector<double>{24e9, 32e9});
  CHECK(p.stages_Pa == std::vector<double>{10e6, 20e6, 30e6, 40e6, 50e6});
  CHECK(p.seeds == std::vector<std::uint64_t>{1, 2});
  CHECK(std::get<double>(p.resolution.at("rock.radius_mm")) == 0.5);
  CHECK(p.text == base_plan());
  CHECK(p.point_count() == 24);

  const auto pts = expand(p);
  REQUIRE(pts.size() == 24);
  // Last axis (seed) fastest, then τ, E, c, mesh.
  CHECK(pts[0].seed == 1);
  CHECK(pts[1].seed == 2);
  CHECK(pts[2].tau == 0.75);
  CHECK(pts[6].modulus_Pa == 32e9);
  CHECK(pts[12].mesh == "20/40");
  CHECK(pts[5].stages_Pa == p.stages_Pa);
}

TEST_CASE("point keys are readable, file-name safe and unique per point, seed included") {
  PointSpec s{.mesh = "20/40",
              .d_min_m = 0.84e-3,
              .d_max_m = 1.68e-3,
              .concentration_kg_m2 = 8,
              .modulus_Pa = 32e9,
              .tau = 0.75,
              .seed = 1,
              .stages_Pa = {},
              .resolution = {}};
  CHECK(s.key() == "m20-40_c8_E32_t0.75_s1");
  s.seed = 2;
  CHECK(s.key() == "m20-40_c8_E32_t0.75_s2");
  s.tau = 1e-5;
  s.mesh = "odd label/with spaces+";
  for (char ch : s.key()) {
    const bool safe = std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '_';
    CHECK_MESSAGE(safe, s.key());
  }

  const Plan p = load_plan(std::string(CHANFRAC_SOURCE_DIR) + "/data/plans/default.toml");
  std::set<std::string> keys;
  for (const auto& pt : expand(p)) keys.insert(pt.key());
  CHECK(keys.size() == p.point_count());
}

TEST_CASE("stress stages from start/step/max include the end point exactly") {
  const Plan p = parse_plan(
      replace(base_plan(), "{ start = 10, step = 10, max = 50 }", "{ start = 2.5, step = 2.5, max = 60 }"),
      "s.toml");
  REQUIRE(p.stages_Pa.size() == 24);
  CHECK(p.stages_Pa.front() == 2.5e6);
  CHECK(p.stages_Pa.back() == doctest::Approx(60e6).epsilon(1e-15));
  for (std::size_t i = 1; i < p.stages_Pa.size(); ++i) CHECK(p.stages_Pa[i] > p.stages_Pa[i - 1]);
  const Plan q =
      parse_plan(replace(base_plan(), "{ start = 10, step = 10, max = 50 }", "[5, 7.5, 100]"), "s.toml");
  CHECK(q.stages_Pa == std::vector<double>{5e6, 7.5e6, 100e6});
  const Plan r = parse_plan(replace(base_plan(), "seeds = 2", "seeds = [7, 3]"), "s.toml");
  CHECK(r.seeds == std::vector<std::uint64_t>{7, 3});
}

TEST_CASE("every class of plan error names the file, the key, the value and the allowed range") {
  const std::string b = base_plan();
  check_error(replace(b, "tau = [0.3, 0.75, 1.2]", "tau = [0.3, 4]"), {"axes.tau[1]", "= 4", "(0, 3.65979)"});
  check_error(replace(b, "tau = [0.3, 0.75, 1.2]", "tau = [0, 1]"), {"axes.tau[0]", "= 0", "(0, 3.65979)"});
  check_error(replace(b, "tau = [0.3, 0.75, 1.2]", "tau = [0.75, 0.3]"),
              {"axes.tau[1]", "= 0.3", "strictly increasing"});
  check_error(replace(b, "max = 50", "max = 250"), {"axes.stress_MPa.max", "= 250", "(0, 200] MPa"});
  check_error(replace(b, "max = 50", "max = 5"), {"axes.stress_MPa.max", "= 5", "below start"});
  check_error(replace(b, "{ start = 10, step = 10, max = 50 }", "[10, 30, 20]"),
              {"axes.stress_MPa[2]", "= 20", "strictly increasing"});
  check_error(replace(b, "step = 10", "step = -1"), {"axes.stress_MPa.step", "= -1", "(0, 200] MPa"});
  check_error(replace(b, "concentration_kg_m2 = [8]", "concentration_kg_m2 = [-8]"),
              {"axes.concentration_kg_m2[0]", "= -8", "(0, 20] kg/m^2"});
  check_error(replace(b, "modulus_GPa = [24, 32]", "modulus_GPa = [24, 320]"),
              {"axes.modulus_GPa[1]", "= 320", "(0, 200] GPa"});
  check_error(replace(b, "modulus_GPa = [24, 32]", "modulus_GPa = []"),
              {"axes.modulus_GPa", "must not be empty"});
  check_error(replace(b, "seeds = 2", "seeds = 0"), {"axes.seeds", "= 0", "[1, 1000]"});
  check_error(replace(b, "seeds = 2", "seeds = [1, 1]"), {"axes.seeds[1]", "= 1", "unique"});
  check_error(replace(b, "mesh = [\"40/70\", \"20/40\"]", "mesh = [\"40/70\", \"16/30\"]"),
              {"axes.mesh[1]", "\"16/30\"", "known: ", "40/70"});
  check_error(replace(b, "mesh = [\"40/70\", \"20/40\"]", "mesh = [\"20/40\", \"40/70\"]"),
              {"axes.mesh[1]", "\"40/70\"", "fine to coarse"});
  check_error(replace(b, "radius_max_mm = 0.42", "radius_max_mm = 0.1"),
              {"meshes.\"40/70\".radius_max_mm", "= 0.1", "greater than radius_min_mm"});
  check_error(replace(b, "tau =", "taus ="), {"axes.taus", "not a known key", "allowed: mesh"});
  check_error(replace(b, "rock.radius_mm = 0.5", "rock.radius_mm = \"big\""),
              {"bad.toml:", "resolution.rock.radius_mm", "\"big\"", "must be a number"});
  // The one naming: a key's old plan name is rejected with the new name, an axis key is refused.
  check_error(replace(b, "rock.radius_mm = 0.5", "rock_radius_mm = 0.5"),
              {"resolution.rock_radius_mm was renamed: use rock.radius_mm"});
  check_error(replace(b, "rock.radius_mm = 0.5", "cell.tau = 0.5"),
              {"resolution.cell.tau is set by axes.tau"});
  check_error(replace(b, "name = \"small\"", "name = \"a b\""), {"name", "\"a b\"", "letters, digits"});
  check_error(replace(b, "geometry = \"fake cell\"\n", ""), {"required key geometry"});
  // TOML syntax: file, line and column.
  const std::string syntax = error_of(replace(b, "seeds = 2", "seeds = = 2"));
  CHECK(syntax.find("bad.toml:") == 0);
  CHECK(syntax.find(":18:") != std::string::npos);
}

TEST_CASE("the shipped plans are valid and cover what the table needs") {
  const std::string dir = std::string(CHANFRAC_SOURCE_DIR) + "/data/plans/";
  const Plan d = load_plan(dir + "default.toml");
  CHECK(d.name == "default");
  CHECK(d.output == "data/tables/default.h5");
  CHECK(d.meshes.size() == 3);
  CHECK(d.concentration_kg_m2 == std::vector<double>{6, 8, 10});
  CHECK(d.modulus_Pa == std::vector<double>{16e9, 24e9, 32e9, 40e9});
  CHECK(d.seeds.size() == 2);
  REQUIRE(d.tau.size() >= 8);
  CHECK(d.tau.front() <= 0.03);
  CHECK(d.tau.back() >= 2.0);
  const auto inside =
      std::count_if(d.tau.begin(), d.tau.end(), [](double t) { return t >= 0.3 && t <= 1.5; });
  CHECK(inside > static_cast<long>(d.tau.size()) - inside);
  CHECK(d.stages_Pa.size() == 24);
  CHECK(d.stages_Pa.back() == doctest::Approx(60e6));
  // The plan's DEM grains are the catalogue's under its reading (paper-radius: the committed store's).
  CHECK(d.grain_size == model::GrainSize::paper_radius);
  for (const auto& m : d.meshes) {
    const auto g = model::dem_grain_diameters(model::proppant_mesh(m.label), d.grain_size);
    CHECK(m.d_min_m == g.d_min_m);  // bit-exact: the stored points' spec hashes depend on it
    CHECK(m.d_max_m == g.d_max_m);
  }
  const Plan ci = load_plan(dir + "ci.toml");
  CHECK(ci.meshes.size() == 1);
  CHECK(ci.concentration_kg_m2.size() == 1);
  CHECK(ci.tau.size() == 2);
  CHECK(ci.point_count() <= 4);

  // The v2 draft (issue 17): the axes the issue asks for.
  const Plan v2 = load_plan(dir + "v2.toml");
  CHECK(v2.meshes.size() == 3);
  CHECK(v2.concentration_kg_m2 == std::vector<double>{4, 6, 8, 10});
  CHECK(v2.modulus_Pa.size() >= 5);
  CHECK(v2.modulus_Pa.front() == 10e9);
  CHECK(v2.modulus_Pa.back() == 70e9);
  CHECK(v2.tau.size() >= 10);
  CHECK(v2.tau.front() == 0.1);
  CHECK(v2.tau.back() == 2.5);
  CHECK(v2.seeds.size() >= 3);
  CHECK(v2.stages_Pa.front() == 2.5e6);
  CHECK(v2.stages_Pa.back() == 160e6);
  for (std::size_t k = 1; k < v2.stages_Pa.size(); ++k) CHECK(v2.stages_Pa[k] - v2.stages_Pa[k - 1] <= 5e6);
  CHECK(std::get<std::string>(v2.resolution.at("rock.model")) == "half-space");
  // The identified model (docs/model-identification.md §8): reading d, the fixed-radius tau geometry
  // (§8.5), closed points end early, conventional reference points, and the face relaxation inside
  // the stability bound w (1 + k C) < 2 at E 10 GPa (docs/campaign.md "Table v2").
  CHECK(v2.materials.filename() == "identified.mat");
  CHECK(std::get<std::string>(v2.resolution.at("cell.geometry")) == "fixed-radius");
  CHECK(std::get<bool>(v2.resolution.at("loading.stop_when_closed")));
  CHECK(!v2.conventional_tau.empty());
  CHECK(std::get<double>(v2.resolution.at("rock.face_relaxation")) <= 0.05);

  // The throughput plan and the platen-speed study measure the production settings: same resolution as
  // the default plan except, in the study, the platen speed it varies.
  const Plan tp = load_plan(dir + "throughput.toml");
  CHECK(tp.resolution == d.resolution);
  for (const char* g : {"A", "B", "C", "D"}) {
    for (const char* v : {"1.0", "0.5", "0.2"}) {
      const Plan st = load_plan(dir + "study/platen-" + g + "-v" + v + ".toml");
      auto res = st.resolution;
      CHECK(std::get<double>(res.at("loading.platen_max_speed_m_s")) == std::stod(v));
      res["loading.platen_max_speed_m_s"] = d.resolution.at("loading.platen_max_speed_m_s");
      CHECK_MESSAGE(res == d.resolution, st.source);
      CHECK(st.stages_Pa == d.stages_Pa);
    }
  }
}

TEST_CASE("[conventional] tau: uniform-layer points per (mesh, c, E, tau, seed) after the channel points") {
  const std::string conv = "[conventional]\ntau = [0.75, 1.0]\n";
  const Plan p = parse_plan(replace(base_plan(), "[resolution]", conv + "[resolution]"), "c.toml");
  CHECK(p.conventional_tau == std::vector<double>{0.75, 1.0});
  CHECK(p.point_count() == 2 * 1 * 2 * 3 * 2);
  CHECK(p.conventional_point_count() == 2 * 1 * 2 * 2 * 2);
  const auto pts = expand(p);
  REQUIRE(pts.size() == p.point_count() + p.conventional_point_count());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const bool conventional = i >= p.point_count();
    CAPTURE(pts[i].key());
    CHECK(pts[i].conventional() == conventional);
    CHECK(pts[i].key().starts_with("u") == conventional);
    CHECK((pts[i].resolution.count("cell.layout") == 1) == conventional);
    CHECK(pts[i].resolution.at("rock.radius_mm") == dem::ConfigValue(0.5));  // the plan's resolution kept
  }
  CHECK(pts[p.point_count()].key() == "um40-70_c8_E24_t0.75_s1");
  // The channel points are those of the plan without the section: same keys, same spec hashes.
  const auto plain = expand(parse_plan(base_plan(), "small.toml"));
  REQUIRE(plain.size() == p.point_count());
  for (std::size_t i = 0; i < plain.size(); ++i) {
    CHECK(plain[i].key() == pts[i].key());
    CHECK(spec_hash(plain[i]) == spec_hash(pts[i]));
    CHECK(spec_hash(pts[i]) != spec_hash(pts[p.point_count() + (i % p.conventional_point_count())]));
  }
  check_error(replace(base_plan(), "[resolution]", "[conventional]\ntau = [1, 0.5]\n[resolution]"),
              {"conventional.tau[1]", "strictly increasing"});
  check_error(replace(base_plan(), "[resolution]", "[conventional]\nmass = 3\n[resolution]"),
              {"conventional.mass", "not a known key (allowed: tau)"});
}

TEST_CASE("output_per_mesh: needs trim_table and {mesh}; the file name writes '/' as '-'") {
  const std::string top = "name = \"small\"\n";
  check_error(replace(base_plan(), top, top + "output_per_mesh = \"t-{mesh}.h5\"\n"),
              {"output_per_mesh", "needs trim_table = true"});
  const Plan p0 = parse_plan(base_plan(), "small.toml");
  const std::string want = (p0.output.parent_path() / "table-{mesh}.h5").string();
  check_error(replace(base_plan(), top, top + "trim_table = true\noutput_per_mesh = \"t.h5\"\n"),
              {"output_per_mesh", ("must be \"" + want + "\"").c_str()});
  check_error(replace(base_plan(), top,
                      top + "trim_table = true\noutput_per_mesh = \"/elsewhere/table-{mesh}.h5\"\n"),
              {"output_per_mesh", "the output's name with -{mesh} added"});
  const Plan p =
      parse_plan(replace(base_plan(), top, top + "trim_table = true\noutput_per_mesh = \"" + want + "\"\n"),
                 "small.toml");
  CHECK(p.per_mesh_file("20/40") == p0.output.parent_path() / "table-20-40.h5");
  CHECK(p.per_mesh_file("40/70") == p0.output.parent_path() / "table-40-70.h5");
  CHECK(parse_plan(base_plan(), "small.toml").output_per_mesh.empty());
}

TEST_CASE("grain_size: the DEM grains of the catalogue meshes, [meshes] optional and checked against it") {
  const std::string b = base_plan();
  // Without [meshes]: the catalogue under the reading (default paper-radius).
  std::string no_cat = b;
  for (const char* sec : {"[meshes.\"40/70\"]\nradius_min_mm = 0.21\nradius_max_mm = 0.42\n",
                          "[meshes.\"20/40\"]\nradius_min_mm = 0.42\nradius_max_mm = 0.84\n"}) {
    no_cat = replace(no_cat, sec, "");
  }
  const Plan a = parse_plan(b, "a.toml");
  const Plan p = parse_plan(no_cat, "p.toml");
  REQUIRE(p.meshes.size() == 2);
  CHECK(p.grain_size == model::GrainSize::paper_radius);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(p.meshes[i].d_min_m == a.meshes[i].d_min_m);
    CHECK(p.meshes[i].d_max_m == a.meshes[i].d_max_m);
  }
  const auto pa = expand(a), pp = expand(p);
  REQUIRE(pa.size() == pp.size());
  CHECK(pa[0].d_min_m == pp[0].d_min_m);

  const Plan s = parse_plan("grain_size = \"sieve-diameter\"\n" + no_cat, "s.toml");
  CHECK(s.grain_size == model::GrainSize::sieve_diameter);
  CHECK(s.meshes[0].d_min_m == doctest::Approx(0.212e-3).epsilon(1e-12));  // 40/70 sieve diameters
  CHECK(s.meshes[1].d_max_m == doctest::Approx(0.84e-3).epsilon(1e-12));

  check_error("grain_size = \"radius\"\n" + b, {"grain_size", "paper-radius, sieve-diameter"});
  // [meshes] radii are paper-radius grains: with sieve-diameter they disagree, and the message says so.
  check_error("grain_size = \"sieve-diameter\"\n" + b,
              {"meshes.\"20/40\".radius_min_mm = 0.42", "0.84-1.68 mm", "sieve-diameter reading",
               "gives 0.42-0.84 mm"});
  check_error(
      replace(b, "[meshes.\"20/40\"]\nradius_min_mm = 0.42\nradius_max_mm = 0.84\n",
              "[meshes.\"20/40\"]\nradius_min_mm = 0.42\nradius_max_mm = 0.85\n"),
      {"meshes.\"20/40\".radius_min_mm", "0.84-1.7 mm", "paper-radius reading", "gives 0.84-1.68 mm"});
  check_error(replace(b, "[meshes.\"20/40\"]", "[meshes.\"16/30\"]"),
              {"meshes.\"16/30\".radius_min_mm", "not in the catalogue", "40/70, 30/50, 20/40"});
}
