// The paper's qualitative findings (§4, §5.1, conclusions), checked on the shipped DEM table
// data/tables/default-grid.h5 (the full plan grid with its validity mask; default.h5 is its fully valid
// sub-grid), not on the paper's numbers. Only valid nodes are used; conductivity is
// K = k_0 w_f from the analytical model (Eqs. 6, 7, 11, 12) fed by the node's φ and w_f.
// Each finding prints what the table measured. A finding the table supports is a CHECK; where the table
// disagrees with the paper or lacks the data, the test says so with the numbers (MESSAGE/WARN) instead
// of passing silently, and docs/campaign.md reports it.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "campaign/assemble.hpp"
#include "campaign/plan.hpp"
#include "campaign/store.hpp"
#include "model/conductivity.hpp"
#include "surrogate/table.hpp"
#include "surrogate/table_io.hpp"

using namespace chanfrac;
using surrogate::Field;
namespace fs = std::filesystem;

namespace {

const fs::path shipped = fs::path(CHANFRAC_SOURCE_DIR) / "data/tables/default-grid.h5";

struct Shipped {
  surrogate::Table t;
  std::size_t nm, nc, ne, nt, ns;
  explicit Shipped(surrogate::Table table) : t(std::move(table)) {
    nm = t.axes.mesh.size();
    nc = t.axes.concentration_kg_m2.size();
    ne = t.axes.modulus_Pa.size();
    nt = t.axes.tau.size();
    ns = t.axes.stress_Pa.size();
  }
  std::size_t at(std::size_t m, std::size_t c, std::size_t e, std::size_t tau, std::size_t s) const {
    return t.axes.index(m, c, e, tau, s);
  }
  bool valid(std::size_t n) const { return t.valid[n] != 0; }
  double phi(std::size_t n) const { return t.at(Field::porosity, n); }
  double wf(std::size_t n) const { return t.at(Field::channel_aperture, n); }
  double phi_spread(std::size_t n) const { return t.spread[static_cast<int>(Field::porosity)][n]; }
  double K(std::size_t n, std::size_t m, std::size_t tau) const {
    return model::evaluate(phi(n), wf(n), t.axes.mesh[m].d_ave_m, model::r_over_l_from_tau(t.axes.tau[tau]))
        .K;
  }
  std::string where(std::size_t m, std::size_t c, std::size_t e, std::size_t tau) const {
    return fmt::format("{} c={} E={} tau={:.3g}", t.axes.mesh[m].label, t.axes.concentration_kg_m2[c],
                       t.axes.modulus_Pa[e] * 1e-9, t.axes.tau[tau]);
  }
};

Shipped load() {
  REQUIRE_MESSAGE(fs::exists(shipped), "no shipped table: chanfrac campaign run data/plans/default.toml");
  return Shipped(surrogate::read_table(shipped));
}

/// Tally of comparisons: how many hold out of how many were possible.
struct Tally {
  std::size_t hold = 0, total = 0;
  std::vector<std::string> misses;
  void add(bool ok, const std::string& what) {
    ++total;
    hold += ok ? 1 : 0;
    if (!ok && misses.size() < 5) misses.push_back(what);
  }
  double fraction() const { return total > 0 ? static_cast<double>(hold) / static_cast<double>(total) : 0.0; }
  std::string text() const {
    std::string s = fmt::format("{}/{} ({:.0f} %)", hold, total, 100.0 * fraction());
    for (const auto& m : misses) s += "\n    miss: " + m;
    return s;
  }
};

}  // namespace

TEST_CASE("shipped table: the channel aperture falls with closure stress") {
  const Shipped s = load();
  Tally steps, lines;
  for (std::size_t m = 0; m < s.nm; ++m)
    for (std::size_t c = 0; c < s.nc; ++c)
      for (std::size_t e = 0; e < s.ne; ++e)
        for (std::size_t tau = 0; tau < s.nt; ++tau) {
          bool all = true;
          std::size_t valid = 0;
          for (std::size_t k = 0; k + 1 < s.ns; ++k) {
            const std::size_t a = s.at(m, c, e, tau, k), b = s.at(m, c, e, tau, k + 1);
            if (!s.valid(a) || !s.valid(b)) continue;
            ++valid;
            const bool ok = s.wf(b) < s.wf(a);
            all = all && ok;
            steps.add(ok, fmt::format("{} sigma {} -> {} MPa: w_f {:.4f} -> {:.4f} mm", s.where(m, c, e, tau),
                                      s.t.axes.stress_Pa[k] * 1e-6, s.t.axes.stress_Pa[k + 1] * 1e-6,
                                      s.wf(a) * 1e3, s.wf(b) * 1e3));
          }
          if (valid > 0) lines.add(all, s.where(m, c, e, tau));
        }
  MESSAGE("w_f falls between neighbouring stages in " << steps.text());
  MESSAGE("lines (mesh, c, E, tau) falling at every stage: " << lines.text());
  REQUIRE(steps.total > 0);
  CHECK(steps.fraction() >= 0.95);
}

TEST_CASE("shipped table: larger tau keeps more aperture at the same stress") {
  const Shipped s = load();
  Tally t;
  for (std::size_t m = 0; m < s.nm; ++m)
    for (std::size_t c = 0; c < s.nc; ++c)
      for (std::size_t e = 0; e < s.ne; ++e)
        for (std::size_t k = 0; k < s.ns; ++k)
          for (std::size_t tau = 0; tau + 1 < s.nt; ++tau) {
            const std::size_t a = s.at(m, c, e, tau, k), b = s.at(m, c, e, tau + 1, k);
            if (!s.valid(a) || !s.valid(b)) continue;
            t.add(s.wf(b) > s.wf(a), fmt::format("{} -> tau {:.3g} at {} MPa: w_f {:.4f} -> {:.4f} mm",
                                                 s.where(m, c, e, tau), s.t.axes.tau[tau + 1],
                                                 s.t.axes.stress_Pa[k] * 1e-6, s.wf(a) * 1e3, s.wf(b) * 1e3));
          }
  MESSAGE("w_f(tau_{i+1}) > w_f(tau_i) at fixed (mesh, c, E, sigma): " << t.text());
  REQUIRE(t.total > 0);
  CHECK(t.fraction() >= 0.9);
}

TEST_CASE("shipped table: stiffer rock keeps slightly more aperture (paper 4.4, Figs. 19-20)") {
  // The paper: at the same closure stress "both fracture aperture and fracture conductivity increase
  // slightly with the increase of elastic modulus". Measured here: neighbouring E pairs at fixed
  // (mesh, c, tau, sigma), and the change of w_f from the softest to the stiffest rock per line. The
  // plates are glued to rigid platens (docs/campaign.md, "Rock modulus"), so E acts only through the
  // rock contacts, ~200x stiffer than the proppant's: expected to be within the seed spread.
  const Shipped s = load();
  Tally pairs;
  std::vector<double> change;  // (w_f(E_max) - w_f(E_min)) / w_f(E_min) at sigma >= 20 MPa
  std::vector<double> spread;  // seed spread of w_f / w_f at the same nodes
  for (std::size_t m = 0; m < s.nm; ++m)
    for (std::size_t c = 0; c < s.nc; ++c)
      for (std::size_t tau = 0; tau < s.nt; ++tau)
        for (std::size_t k = 0; k < s.ns; ++k) {
          for (std::size_t e = 0; e + 1 < s.ne; ++e) {
            const std::size_t a = s.at(m, c, e, tau, k), b = s.at(m, c, e + 1, tau, k);
            if (!s.valid(a) || !s.valid(b)) continue;
            pairs.add(s.wf(b) > s.wf(a),
                      fmt::format("{} -> E {} at {} MPa: w_f {:.4f} -> {:.4f} mm", s.where(m, c, e, tau),
                                  s.t.axes.modulus_Pa[e + 1] * 1e-9, s.t.axes.stress_Pa[k] * 1e-6,
                                  s.wf(a) * 1e3, s.wf(b) * 1e3));
          }
          const std::size_t lo = s.at(m, c, 0, tau, k), hi = s.at(m, c, s.ne - 1, tau, k);
          if (s.ne < 2 || s.t.axes.stress_Pa[k] < 20e6 || !s.valid(lo) || !s.valid(hi)) continue;
          change.push_back((s.wf(hi) - s.wf(lo)) / s.wf(lo));
          spread.push_back(s.t.spread[static_cast<int>(Field::channel_aperture)][lo] / s.wf(lo));
        }
  MESSAGE("w_f(E_{i+1}) > w_f(E_i) at fixed (mesh, c, tau, sigma): " << pairs.text());
  REQUIRE(pairs.total > 0);
  if (!change.empty()) {
    auto med = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    const auto [mn, mx] = std::minmax_element(change.begin(), change.end());
    MESSAGE(
        fmt::format("w_f change from E {} to {} GPa at sigma >= 20 MPa over {} nodes: median {:+.2f} %, "
                    "range {:+.2f} .. {:+.2f} %; seed spread of w_f there: median {:.2f} %",
                    s.t.axes.modulus_Pa.front() * 1e-9, s.t.axes.modulus_Pa.back() * 1e-9, change.size(),
                    100 * med(change), 100 * *mn, 100 * *mx, 100 * med(spread)));
  }
  // Not a CHECK: the paper's effect is "slight" and this model's rigid-backed plates nearly remove it.
  WARN_MESSAGE(pairs.fraction() >= 0.75,
               "stiffer rock does not keep systematically more aperture on this table (rigid-backed plates): "
                   << pairs.text());
}

TEST_CASE("shipped table: K(tau) at fixed stress has an interior maximum") {
  const Shipped s = load();
  Tally t;
  std::vector<double> argmax;
  for (std::size_t m = 0; m < s.nm; ++m)
    for (std::size_t c = 0; c < s.nc; ++c)
      for (std::size_t e = 0; e < s.ne; ++e)
        for (std::size_t k = 0; k < s.ns; ++k) {
          // The τ nodes valid at this stress (the grid file also holds τ values not computed yet).
          std::vector<std::size_t> taus;
          for (std::size_t tau = 0; tau < s.nt; ++tau) {
            if (s.valid(s.at(m, c, e, tau, k))) taus.push_back(tau);
          }
          if (taus.size() < 3) continue;
          std::size_t best = 0;
          double kbest = -1;
          for (std::size_t j = 0; j < taus.size(); ++j) {
            const double K = s.K(s.at(m, c, e, taus[j], k), m, taus[j]);
            if (K > kbest) {
              kbest = K;
              best = j;
            }
          }
          const bool interior = best > 0 && best + 1 < taus.size();
          t.add(interior,
                fmt::format("{} c={} E={} sigma={} MPa: argmax at tau {:.3g} of [{:.3g}, {:.3g}]",
                            s.t.axes.mesh[m].label, s.t.axes.concentration_kg_m2[c],
                            s.t.axes.modulus_Pa[e] * 1e-9, s.t.axes.stress_Pa[k] * 1e-6,
                            s.t.axes.tau[taus[best]], s.t.axes.tau[taus.front()], s.t.axes.tau[taus.back()]));
          if (interior) argmax.push_back(s.t.axes.tau[taus[best]]);
        }
  std::sort(argmax.begin(), argmax.end());
  MESSAGE("K(tau) lines with the maximum inside the tau axis: " << t.text());
  if (!argmax.empty()) {
    MESSAGE("tau of the interior maxima: min " << argmax.front() << ", median " << argmax[argmax.size() / 2]
                                               << ", max " << argmax.back());
  }
  if (t.total == 0) {
    WARN_MESSAGE(false, "the table holds no stress with 3 or more valid tau: the finding cannot be checked");
    return;
  }
  CHECK(t.fraction() >= 0.5);
}

TEST_CASE("shipped table: conductivity rises with proppant size and with concentration") {
  const Shipped s = load();
  Tally size, conc;
  for (std::size_t c = 0; c < s.nc; ++c)
    for (std::size_t e = 0; e < s.ne; ++e)
      for (std::size_t tau = 0; tau < s.nt; ++tau)
        for (std::size_t k = 0; k < s.ns; ++k)
          for (std::size_t m = 0; m + 1 < s.nm; ++m) {
            const std::size_t a = s.at(m, c, e, tau, k), b = s.at(m + 1, c, e, tau, k);
            if (!s.valid(a) || !s.valid(b)) continue;
            size.add(
                s.K(b, m + 1, tau) > s.K(a, m, tau),
                fmt::format("{} -> {} at tau {:.3g}, {} MPa: K {:.4g} -> {:.4g} um2.cm",
                            s.t.axes.mesh[m].label, s.t.axes.mesh[m + 1].label, s.t.axes.tau[tau],
                            s.t.axes.stress_Pa[k] * 1e-6, s.K(a, m, tau) * 1e14, s.K(b, m + 1, tau) * 1e14));
          }
  for (std::size_t m = 0; m < s.nm; ++m)
    for (std::size_t e = 0; e < s.ne; ++e)
      for (std::size_t tau = 0; tau < s.nt; ++tau)
        for (std::size_t k = 0; k < s.ns; ++k)
          for (std::size_t c = 0; c + 1 < s.nc; ++c) {
            const std::size_t a = s.at(m, c, e, tau, k), b = s.at(m, c + 1, e, tau, k);
            if (!s.valid(a) || !s.valid(b)) continue;
            conc.add(s.K(b, m, tau) > s.K(a, m, tau),
                     fmt::format("{} c {} -> {} at tau {:.3g}, {} MPa: K {:.4g} -> {:.4g} um2.cm",
                                 s.t.axes.mesh[m].label, s.t.axes.concentration_kg_m2[c],
                                 s.t.axes.concentration_kg_m2[c + 1], s.t.axes.tau[tau],
                                 s.t.axes.stress_Pa[k] * 1e-6, s.K(a, m, tau) * 1e14, s.K(b, m, tau) * 1e14));
          }
  MESSAGE("K rises with the next coarser mesh (same c, E, tau, sigma): " << size.text());
  MESSAGE("K rises with the next higher concentration (same mesh, E, tau, sigma): " << conc.text());
  if (size.total == 0) WARN_MESSAGE(false, "the table holds no pair of meshes at equal (c, E, tau, sigma)");
  if (conc.total == 0)
    WARN_MESSAGE(false, "the table holds no pair of concentrations at equal (mesh, E, tau, sigma)");
  if (size.total > 0) CHECK(size.fraction() >= 0.9);
  if (conc.total > 0) CHECK(conc.fraction() >= 0.9);
}

TEST_CASE("shipped table: porosity first falls, then rises with stress (weaker pillars)") {
  const Shipped s = load();
  // A line (mesh, c, E, tau) along sigma shows the U if its minimum is interior and the porosity at the
  // last valid stage exceeds the minimum by more than 0.005 and by more than twice the seed spread.
  // The first half (compaction: the minimum lies below the first valid stage) is checked on every line;
  // the rise is what the paper attributes to pillar breakdown, and the paper finds less of it at larger
  // tau: if the table shows U lines, their mean tau must not exceed the mean tau of all lines.
  Tally u, falls;
  std::vector<std::string> u_lines;
  double tau_all = 0.0, tau_u = 0.0;
  for (std::size_t m = 0; m < s.nm; ++m)
    for (std::size_t c = 0; c < s.nc; ++c)
      for (std::size_t e = 0; e < s.ne; ++e)
        for (std::size_t tau = 0; tau < s.nt; ++tau) {
          std::vector<std::size_t> nodes;
          for (std::size_t k = 0; k < s.ns; ++k) {
            if (s.valid(s.at(m, c, e, tau, k))) nodes.push_back(s.at(m, c, e, tau, k));
          }
          if (nodes.size() < 3) continue;
          std::size_t imin = 0;
          for (std::size_t i = 1; i < nodes.size(); ++i) {
            if (s.phi(nodes[i]) < s.phi(nodes[imin])) imin = i;
          }
          const double rise = s.phi(nodes.back()) - s.phi(nodes[imin]);
          const bool shape = imin > 0 && imin + 1 < nodes.size() && rise > 0.005 &&
                             rise > 2.0 * std::max(s.phi_spread(nodes.back()), s.phi_spread(nodes[imin]));
          const std::string what =
              fmt::format("{}: phi {:.4f} -> min {:.4f} -> last {:.4f}", s.where(m, c, e, tau),
                          s.phi(nodes.front()), s.phi(nodes[imin]), s.phi(nodes.back()));
          u.add(shape, what);
          falls.add(imin > 0 && s.phi(nodes[imin]) < s.phi(nodes.front()) - 0.005, what);
          tau_all += s.t.axes.tau[tau];
          if (shape) tau_u += s.t.axes.tau[tau];
          if (shape && u_lines.size() < 8) u_lines.push_back(what);
        }
  MESSAGE("lines whose porosity falls with stress (compaction): " << falls.text());
  MESSAGE("lines whose porosity falls then rises: " << u.text());
  for (const auto& l : u_lines) MESSAGE("  U: " << l);
  REQUIRE(u.total > 0);
  CHECK(falls.fraction() >= 0.9);
  if (u.hold == 0) {
    WARN_MESSAGE(false, "no line of the table shows the paper's falling-then-rising porosity");
  } else {
    const double mean_u = tau_u / static_cast<double>(u.hold),
                 mean_all = tau_all / static_cast<double>(u.total);
    MESSAGE(fmt::format("mean tau of the U lines {:.3f}, of all lines {:.3f}", mean_u, mean_all));
    CHECK(mean_u <= mean_all);
  }
}

// Not a finding of the paper but a condition of the table's w_f: the rock plates are glued to rigid
// platens, so on an intact plate the channel aperture and the aperture at the pillar agree (≲ 1 % at
// τ ≥ 0.5 in the platen-speed study, docs/resolution-study.md). A plate torn by the servo's accelerations
// (1.0 m/s platen, before 2026-12-16) shows up as the two parting by 10-1000 %, or as a blown-up
// (failed) point. Checked on the committed per-point store, which keeps both apertures and the
// rock-plate bond failures.
TEST_CASE("shipped table: default.h5 covers the README's main command (the Shengli A11 wells)") {
  // `chanfrac design data/wells/shengli-a11.csv` reads data/tables/default.h5 (the trimmed, fully valid
  // sub-grid): 30/50, 8 kg/m2 (the wells give no concentration), E 34 GPa, sigma 49-56 MPa, and a tau
  // range around the band. The trimmer may trade axis values; this is what it must never trade away.
  const fs::path trimmed = fs::path(CHANFRAC_SOURCE_DIR) / "data/tables/default.h5";
  REQUIRE(fs::exists(trimmed));
  const surrogate::Table t = surrogate::read_table(trimmed);
  const auto& ax = t.axes;
  CHECK(ax.has_mesh("30/50"));
  CHECK(std::find(ax.concentration_kg_m2.begin(), ax.concentration_kg_m2.end(), 8.0) !=
        ax.concentration_kg_m2.end());
  CHECK(ax.modulus_Pa.front() <= 34e9);
  CHECK(ax.modulus_Pa.back() >= 34e9);
  CHECK(ax.stress_Pa.front() <= 49e6);
  CHECK(ax.stress_Pa.back() >= 56e6);
  CHECK(ax.tau.front() <= 0.5);
  CHECK(ax.tau.back() >= 2.0 - 1e-6);
  std::size_t invalid = 0;
  for (unsigned char v : t.valid) invalid += v ? 0 : 1;
  CHECK(invalid == 0);
  MESSAGE(fmt::format("default.h5: [{}, {}, {}, {}, {}], sigma {:g}-{:g} MPa, tau {:.3g}-{:.3g}",
                      ax.mesh.size(), ax.concentration_kg_m2.size(), ax.modulus_Pa.size(), ax.tau.size(),
                      ax.stress_Pa.size(), ax.stress_Pa.front() * 1e-6, ax.stress_Pa.back() * 1e-6,
                      ax.tau.front(), ax.tau.back()));
}

TEST_CASE(
    "shipped store: the rock plates stay intact (channel aperture = aperture at the pillar, tau >= 0.5)") {
  const fs::path plan_file = fs::path(CHANFRAC_SOURCE_DIR) / "data/plans/default.toml";
  const campaign::Plan plan = campaign::load_plan(plan_file);
  const campaign::Store store(fs::path(CHANFRAC_SOURCE_DIR) / plan.store);
  Tally intact;
  std::size_t with_rock_failures = 0, points = 0;
  double worst = 0.0;
  std::string worst_key;
  for (const campaign::PointSpec& p : campaign::expand(plan)) {
    const campaign::Lookup l = store.lookup(p);
    if (l.state == campaign::Lookup::State::failed && p.tau >= 0.5) {
      intact.add(false,
                 fmt::format("{}: failed ({})", p.key(), l.point.message));  // blown up: counts as torn
    }
    if (l.state != campaign::Lookup::State::ok) continue;
    ++points;
    const auto& st = l.point.result.stages;
    if (!st.empty() && st.back().rock_tensile_failures + st.back().rock_shear_failures > 0)
      ++with_rock_failures;
    if (p.tau < 0.5) continue;
    double gap = st.empty() ? std::numeric_limits<double>::infinity() : 0.0;  // no stage: nothing intact
    for (const campaign::StageRecord& r : st) {
      const double g = std::abs(r.channel_aperture_m - r.pillar_aperture_m) / r.pillar_aperture_m;
      gap = std::isfinite(g) ? std::max(gap, g) : std::numeric_limits<double>::infinity();  // NaN: a miss
      if (!std::isfinite(gap)) break;
    }
    if (gap > worst) {
      worst = gap;
      worst_key = p.key();
    }
    intact.add(gap <= 0.05, fmt::format("{}: apertures {:.1f} % apart", p.key(), 100.0 * gap));
  }
  REQUIRE_MESSAGE(points > 0,
                  "the store holds no finished point: chanfrac campaign run data/plans/default.toml");
  MESSAGE("points at tau >= 0.5 whose channel and pillar apertures stay within 5 %: " << intact.text());
  MESSAGE(fmt::format(
      "largest gap {:.1f} % ({}); points with rock-plate bond failures: {} of {} (at small tau the "
      "pillar stress, up to (1 + tau)/tau x sigma, breaks rock bonds physically)",
      100.0 * worst, worst_key, with_rock_failures, points));
  CHECK(intact.total > 0);
  CHECK(intact.fraction() >= 0.95);
}

TEST_CASE("shipped grid: default-grid.h5 is what the committed store assembles to (mask and values)") {
  // Catches a grid left behind by a change of the assembly rules or a store committed without its table.
  // The shipped grid is schema 2, assembled before the node-state rule (node_state.hpp): a node was valid
  // only if every seed was open, and a closed seed made it a hole. Assembled now (schema 3) a node may
  // differ from it only where a seed is closed: (a) valid then, closed now (the channel aperture fell to
  // 0.1 d_ave while every seed still recorded the stage), (b) invalid then, open now (a closed minority),
  // (c) valid both, values now the mean of the open seeds only. Any other difference fails.
  const fs::path plan_file = fs::path(CHANFRAC_SOURCE_DIR) / "data/plans/default.toml";
  campaign::Plan plan = campaign::load_plan(plan_file);
  plan.store = fs::path(CHANFRAC_SOURCE_DIR) / plan.store;
  const campaign::Assembly a = campaign::assemble(plan, campaign::Store(plan.store));
  const Shipped s = load();
  REQUIRE(a.table.axes.shape() == s.t.axes.shape());
  REQUIRE(a.table.per_seed.count() == plan.seeds.size());
  const std::size_t nseed = a.table.per_seed.count();
  const auto states = [&](std::size_t n, surrogate::SeedCode c) {
    std::size_t k = 0;
    for (std::size_t j = 0; j < nseed; ++j)
      k += a.table.per_seed.state[n * nseed + j] == static_cast<unsigned char>(c) ? 1 : 0;
    return k;
  };
  std::size_t unexplained = 0, now_closed = 0, now_open = 0, open_subset = 0, valid = 0;
  std::string first;
  for (std::size_t n = 0; n < a.table.axes.size(); ++n) {
    valid += a.table.valid[n];
    const std::size_t closed = states(n, surrogate::SeedCode::closed);
    const std::size_t open = states(n, surrogate::SeedCode::open);
    bool same_values = true;
    for (std::size_t f = 0; f < surrogate::field_count && a.table.valid[n] && s.t.valid[n]; ++f) {
      same_values =
          same_values && a.table.values[f][n] == s.t.values[f][n] && a.table.spread[f][n] == s.t.spread[f][n];
    }
    bool explained = a.table.valid[n] == s.t.valid[n] && same_values;
    if (s.t.valid[n] && a.table.is_closed(n) && closed > open) explained = ++now_closed > 0;
    if (!s.t.valid[n] && a.table.valid[n] && closed > 0 && open >= closed) explained = ++now_open > 0;
    if (s.t.valid[n] && a.table.valid[n] && !same_values && closed > 0) explained = ++open_subset > 0;
    if (!explained && unexplained++ == 0) {
      first = fmt::format("node {}: store says valid {} closed {}, shipped grid valid {}", n,
                          a.table.valid[n], a.table.is_closed(n) ? 1 : 0, s.t.valid[n]);
    }
  }
  MESSAGE(fmt::format(
      "store: {} points ok, {} missing; {} of {} nodes valid, {} closed; {} outside the conductivity model; "
      "against the schema-2 grid: {} valid nodes now closed, {} holes now open, {} nodes now averaging their "
      "open seeds only",
      a.points_ok, a.points_missing, valid, a.nodes, a.closed_nodes, a.outside_model.size(), now_closed,
      now_open, open_subset));
  CHECK_MESSAGE(unexplained == 0,
                fmt::format("{} nodes differ from the shipped grid without a closed seed, first {} (re-run "
                            "`chanfrac campaign assemble data/plans/default.toml`; while a campaign writes "
                            "into the store this is expected)",
                            unexplained, first));
}

TEST_CASE(
    "shipped per-mesh tables: every mesh of the plan is in default.h5 or in its own fully valid table") {
  const fs::path plan_file = fs::path(CHANFRAC_SOURCE_DIR) / "data/plans/default.toml";
  const campaign::Plan plan = campaign::load_plan(plan_file);
  REQUIRE_FALSE(plan.output_per_mesh.empty());
  const surrogate::Table main = surrogate::read_table(fs::path(CHANFRAC_SOURCE_DIR) / plan.output);
  for (const campaign::MeshClass& m : plan.meshes) {
    const auto holds = [&m](const surrogate::Table& t) { return t.axes.has_mesh(m.label); };
    const fs::path f = fs::path(CHANFRAC_SOURCE_DIR) / plan.per_mesh_file(m.label);
    if (holds(main)) {
      CHECK_MESSAGE(!fs::exists(f), fmt::format("{} duplicates default.h5", f.string()));
      continue;
    }
    REQUIRE_MESSAGE(fs::exists(f), fmt::format("{} is in neither default.h5 nor {}", m.label, f.string()));
    const surrogate::Table t = surrogate::read_table(f);
    CHECK(holds(t));
    CHECK(std::all_of(t.valid.begin(), t.valid.end(), [](unsigned char v) { return v == 1; }));
    MESSAGE(fmt::format("{}: {}", f.filename().string(), campaign::shape_text(t.axes)));
  }
}
