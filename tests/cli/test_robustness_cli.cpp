// Issue 19 items 4 and 9 as a user meets them: huge inputs are configuration errors (exit 2, before any
// allocation, never a stored failed point), `campaign list` makes the checks `campaign run` makes, a corrupt
// point file is called corrupt, and fractional integer keys are errors. Uses the chanfrac executable.
#include <doctest/doctest.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>

#include "campaign/campaign_test_util.hpp"

namespace fs = std::filesystem;
using chanfrac::testing::read_file;
using chanfrac::testing::run_child;
using chanfrac::testing::write_file;

namespace {

const std::string exe = CHANFRAC_EXE;
const std::string ci_plan = std::string(CHANFRAC_SOURCE_DIR) + "/data/plans/ci.toml";

struct Out {
  int code;
  std::string text;
  double seconds;
};

Out cli(const fs::path& dir, const std::vector<std::string>& rest) {
  std::vector<std::string> args{exe};
  args.insert(args.end(), rest.begin(), rest.end());
  const fs::path log = dir / "cli.txt";
  fs::remove(log);
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = run_child(args, log);
  return {rc, read_file(log), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}

/// The CI plan with `key = value` replaced (or added) in [resolution], writing into `dir`.
fs::path ci_plan_with(const fs::path& dir, const std::string& key, const std::string& value,
                      const std::string& top = "") {
  std::string text = read_file(ci_plan);
  const std::size_t at = text.find("\n" + key + " = ");
  if (at != std::string::npos) {
    const std::size_t end = text.find('\n', at + 1);
    text.replace(at, end - at, "\n" + key + " = " + value);
  } else {
    text += "\n" + key + " = " + value + "\n";
  }
  // The copy lives in a scratch folder: point it at the repository's material file unless `top` names one.
  const std::string materials =
      top.find("materials") != std::string::npos
          ? top
          : top + "\nmaterials = \"" + std::string(CHANFRAC_SOURCE_DIR) + "/data/materials/paper.mat\"";
  text.insert(text.find("\n[meshes."), "\n" + materials + "\n");
  const fs::path p = dir / "plan.toml";
  write_file(p, text);
  return p;
}

}  // namespace

TEST_CASE("huge channel cells are configuration errors: exit 2 at once, no point stored") {
  const auto dir = chanfrac::testing::scratch("robust-huge");
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"rock.radius_mm", "1e-4"}, {"cell.pillar_radius_mm", "1000"}}) {
    CAPTURE(key);
    const fs::path plan = ci_plan_with(dir, key, value);
    const Out r = cli(dir, {"campaign", "run", plan.string(), "--store", (dir / "store").string(), "--out",
                            (dir / "t.h5").string()});
    INFO(r.text);
    CHECK(r.code == 2);
    CHECK(r.text.find("GiB") != std::string::npos);
    CHECK(r.text.find("max_memory_GB") != std::string::npos);
    CHECK(chanfrac::testing::stored_keys(dir / "store").empty());
    CHECK(r.seconds < 30);  // refused before building anything (a generous bound for a loaded machine)
  }
  // The limit can be raised: the same check then passes `campaign list` (which makes run's checks).
  const fs::path raised = ci_plan_with(dir, "rock.radius_mm", "1e-4", "max_memory_GB = 1e6");
  CHECK(cli(dir, {"campaign", "list", raised.string()}).code == 0);  // ~4e4 GiB is below 1e6
  const fs::path fine = ci_plan_with(dir, "rock.radius_mm", "1.0", "max_memory_GB = 0.5");
  CHECK(cli(dir, {"campaign", "list", fine.string()}).code == 0);
}

TEST_CASE("campaign list refuses what campaign run refuses") {
  const auto dir = chanfrac::testing::scratch("robust-list");
  const fs::path unknown = ci_plan_with(dir, "no_such_key", "1");
  const Out l = cli(dir, {"campaign", "list", unknown.string()});
  INFO(l.text);
  CHECK(l.code == 2);
  CHECK(l.text.find("resolution.no_such_key is not a known key") != std::string::npos);
  const fs::path frac = ci_plan_with(dir, "rock.plate_layers", "2.5");
  const Out f = cli(dir, {"campaign", "list", frac.string()});
  CHECK(f.code == 2);
  CHECK(f.text.find("resolution.rock.plate_layers = 2.5 must be a whole number") != std::string::npos);
  const fs::path no_mat = ci_plan_with(dir, "threads", "1", "materials = \"/nonexistent.mat\"");
  CHECK(cli(dir, {"campaign", "list", no_mat.string()}).code == 2);
}

TEST_CASE("materials = \"/dev/zero\" is refused by size, not read forever") {
  const auto dir = chanfrac::testing::scratch("robust-devzero");
  const fs::path plan = ci_plan_with(dir, "threads", "1", "materials = \"/dev/zero\"");
  const Out r = cli(dir, {"campaign", "list", plan.string()});
  INFO(r.text);
  CHECK(r.code == 2);
  CHECK(r.text.find("larger than 1 MiB") != std::string::npos);
}

TEST_CASE("dem cell: fractional integer keys and oversized cells are errors") {
  const auto dir = chanfrac::testing::scratch("robust-dem-cell");
  std::string base = read_file(std::string(CHANFRAC_SOURCE_DIR) + "/data/dem/cell-ci.toml");
  base.replace(base.find("materials = \"../materials/paper.mat\""), 36,
               "materials = \"" + std::string(CHANFRAC_SOURCE_DIR) + "/data/materials/paper.mat\"");
  const auto with_seed = [&](const std::string& seed) {
    std::string text = base;
    text.replace(text.find("\nseed = 1\n"), 10, "\nseed = " + seed + "\n");
    const fs::path p = dir / "cell.toml";
    write_file(p, text);
    return p;
  };
  const Out seed = cli(dir, {"dem", "cell", with_seed("1.5").string()});
  INFO(seed.text);
  CHECK(seed.code == 2);
  CHECK(seed.text.find("seed = 1.5 must be a whole number") != std::string::npos);
  const Out big = cli(dir, {"dem", "cell", with_seed("1").string(), "--max-memory-GB", "1e-6"});
  INFO(big.text);
  CHECK(big.code == 2);
  CHECK(big.text.find("--max-memory-GB") != std::string::npos);
}

TEST_CASE("campaign assemble calls a corrupt point file corrupt, not missing") {
  const auto dir = chanfrac::testing::scratch("robust-torn");
  const fs::path store = dir / "store";
  fs::create_directories(store);
  write_file(store / "m20-40_c8_E32_t0.5_s1.point", "chanfrac-point 2\nkey m20-40_c8_E32_t0.5_s1\ngarbage\n");
  const Out a = cli(
      dir, {"campaign", "assemble", ci_plan, "--store", store.string(), "--out", (dir / "t.h5").string()});
  INFO(a.text);
  CHECK(a.code == 1);
  CHECK(a.text.find("unreadable point file (corrupt or foreign") != std::string::npos);
  CHECK(a.text.find("m20-40_c8_E32_t0.5_s1.point") != std::string::npos);
  CHECK(a.text.find("missing: 1 point(s), e.g. m20-40_c8_E32_t1_s1") != std::string::npos);
}
