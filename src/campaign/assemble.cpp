// Assembly: store → surrogate::Table (node states, means and spreads over the open seeds, per-seed values,
// the conventional reference, provenance). Trimming is in assemble_trim.cpp, writing in assemble_write.cpp.
#include "campaign/assemble.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

#include "campaign/channel_point.hpp"
#include "campaign/node_state.hpp"
#include "chanfrac_version.hpp"
#include "model/mesh.hpp"
#include "text/utc_time.hpp"

namespace chanfrac::campaign {
namespace {

using surrogate::Field;
constexpr double rel_tol = 1e-9;
constexpr std::size_t nf = surrogate::field_count;
using Fields = std::array<double, nf>;
using Results = std::vector<std::optional<PointResult>>;

bool close_rel(double a, double b, double rel) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b));
}

/// The conductivity model's domain (model::evaluate requires 0 < φ < 1 and w_f > 0).
bool inside_model(const StageRecord& r) {
  return r.porosity > 0 && r.porosity < 1 && r.channel_aperture_m > 0;
}

Fields stage_fields(const StageRecord& r, double initial_bonds) {
  Fields v{};
  v[static_cast<int>(Field::porosity)] = r.porosity;
  v[static_cast<int>(Field::channel_aperture)] = r.channel_aperture_m;
  v[static_cast<int>(Field::pillar_aperture)] = r.pillar_aperture_m;
  v[static_cast<int>(Field::pillar_height)] = r.pillar_height_m;
  v[static_cast<int>(Field::pillar_radius)] = r.pillar_radius_m;
  v[static_cast<int>(Field::tensile_failures)] = r.tensile_failures;
  v[static_cast<int>(Field::shear_failures)] = r.shear_failures;
  v[static_cast<int>(Field::initial_bonds)] = initial_bonds;
  return v;
}

/// "C" when every point was computed by the assembling build C, else "C; points computed by A (n), B (m)".
std::string provenance_commit(const std::map<std::string, std::size_t>& builds) {
  const std::string here = chanfrac::git_commit;
  if (builds.empty() || (builds.size() == 1 && builds.begin()->first == here)) return here;
  std::string out = here + "; points computed by ";
  bool first = true;
  for (const auto& [b, n] : builds) {
    out += fmt::format("{}{} ({})", first ? "" : ", ", b, n);
    first = false;
  }
  return out;
}

/// The quality lists of Assembly for one finished point: rock-plate failures, stages outside the model's
/// domain, an early end (closure).
void note_point(const Plan& plan, const PointSpec& p, const PointResult& r, Assembly& out) {
  const auto& st = r.stages;
  if (!st.empty() && std::isnan(st.back().rock_tensile_failures)) {
    ++out.rock_failures_unknown;
  } else if (!st.empty() && st.back().rock_tensile_failures + st.back().rock_shear_failures > 0) {
    Assembly::RockFailure f{.key = p.key(),
                            .first_stress_Pa = 0,
                            .count = st.back().rock_tensile_failures + st.back().rock_shear_failures};
    for (const StageRecord& s : st) {
      if (s.rock_tensile_failures + s.rock_shear_failures > 0) {
        f.first_stress_Pa = s.stress_Pa;
        break;
      }
    }
    out.rock_failures.push_back(f);
  }
  Assembly::OutsideModel om{
      .key = p.key(), .mesh = p.mesh, .concentration_kg_m2 = p.concentration_kg_m2, .tau = p.tau};
  for (const StageRecord& s : st) {
    if (inside_model(s) || !std::isfinite(s.porosity) || !std::isfinite(s.channel_aperture_m)) continue;
    if (om.stages++ == 0) {
      om.first_stress_Pa = s.stress_Pa;
      om.porosity = s.porosity;
      om.channel_aperture_m = s.channel_aperture_m;
    }
  }
  if (om.stages > 0) out.outside_model.push_back(std::move(om));
  if (st.size() < plan.stages_Pa.size()) {
    out.closures.push_back({.key = p.key(),
                            .mesh = p.mesh,
                            .concentration_kg_m2 = p.concentration_kg_m2,
                            .tau = p.tau,
                            .closed_at_Pa = plan.stages_Pa[st.size()]});
  }
}

/// Every point read once, in expansion order; the counts and lists of Assembly filled.
Results read_points(const Plan& plan, const Store& store, const std::vector<PointSpec>& points, Assembly& out,
                    std::map<std::string, std::size_t>& builds) {
  Results results(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Lookup l = store.lookup(points[i]);
    if (l.state == Lookup::State::ok) {
      results[i] = l.point.result;
      ++out.points_ok;
      ++builds[l.point.build];
      note_point(plan, points[i], l.point.result, out);
    } else if (l.state == Lookup::State::failed) {
      out.failed_keys.push_back(points[i].key());
      ++out.points_failed;
    } else {
      if (l.state == Lookup::State::missing) {
        out.missing_keys.push_back(points[i].key());
      } else {
        out.unreadable.push_back(l.problem);  // torn or foreign: say so, it is not merely "missing"
      }
      ++out.points_missing;
    }
  }
  return results;
}

/// The channel points' τ axis: the actual cell τ, identical for every finished point sharing a nominal τ.
std::vector<double> actual_tau(const Plan& plan, const std::vector<PointSpec>& points,
                               const Results& results) {
  const std::size_t nt = plan.tau.size(), ns = plan.seeds.size();
  std::vector<double> tau_axis = plan.tau;
  for (std::size_t it = 0; it < nt; ++it) {
    std::optional<std::size_t> first;
    for (std::size_t i = 0; i < plan.point_count(); ++i) {
      if ((i / ns) % nt != it || !results[i]) continue;
      const double ta = results[i]->tau_actual;
      if (!std::isfinite(ta) || !(ta > 0)) {
        throw std::runtime_error(
            fmt::format("point {}: tau_actual = {} is not a positive finite number", points[i].key(), ta));
      }
      if (!first) {
        first = i;
        tau_axis[it] = ta;
      } else if (!close_rel(ta, tau_axis[it], rel_tol)) {
        throw std::runtime_error(
            fmt::format("nominal tau {}: point {} built a cell with tau_actual = {:.17g} but point {} built "
                        "{:.17g} (they "
                        "must agree within {} relative)",
                        plan.tau[it], points[i].key(), ta, points[*first].key(), tau_axis[it], rel_tol));
      }
    }
  }
  for (std::size_t it = 1; it < nt; ++it) {
    if (!(tau_axis[it] > tau_axis[it - 1])) {
      throw std::runtime_error(
          fmt::format("the actual tau values are not increasing: tau[{}] = {} after tau[{}] = {}", it,
                      tau_axis[it], it - 1, tau_axis[it - 1]));
    }
  }
  return tau_axis;
}

void check_stages(const Plan& plan, const PointSpec& p, const PointResult& r) {
  if (r.stages.size() > plan.stages_Pa.size()) {
    throw std::runtime_error(fmt::format("point {}: {} stages recorded but the plan has {}", p.key(),
                                         r.stages.size(), plan.stages_Pa.size()));
  }
  for (std::size_t k = 0; k < r.stages.size(); ++k) {
    if (!close_rel(r.stages[k].stress_Pa, plan.stages_Pa[k], rel_tol)) {
      throw std::runtime_error(fmt::format("point {}: stage {} was recorded at {} Pa, the plan asks {} Pa",
                                           p.key(), k, r.stages[k].stress_Pa, plan.stages_Pa[k]));
    }
  }
}

/// One seed of a (mesh, c, E, τ) group: its record (null if not finished) and its state per stage.
struct Seed {
  const PointResult* r = nullptr;
  std::vector<SeedState> states;
};

surrogate::SeedCode code(SeedState s) {
  switch (s) {
    case SeedState::open:
      return surrogate::SeedCode::open;
    case SeedState::closed:
      return surrogate::SeedCode::closed;
    case SeedState::unsettled:
      break;
  }
  return surrogate::SeedCode::unsettled;
}

/// Mean and sample spread (n − 1; 0 for one sample) of every field; NaN means when there is none.
void mean_spread(const std::vector<Fields>& samples, surrogate::Table& t, std::size_t flat) {
  const auto n = static_cast<double>(samples.size());
  for (std::size_t f = 0; f < nf; ++f) {
    double mean = std::numeric_limits<double>::quiet_NaN(), spread = 0;
    if (!samples.empty()) {
      double sum = 0;
      for (const auto& v : samples) sum += v[f];
      mean = sum / n;
      if (samples.size() > 1) {
        double ss = 0;
        for (const auto& v : samples) ss += (v[f] - mean) * (v[f] - mean);
        spread = std::sqrt(ss / (n - 1.0));
      }
    }
    t.values[f][flat] = mean;
    t.spread[f][flat] = spread;
  }
}

/// Node `flat` at stage k from its seeds, by the node-state rule (node_state.hpp): an open node averages
/// its open seeds, a closed one holds NaN, a hole keeps the mean of the seeds that recorded stage k (for
/// inspection). Per seed: the value where that seed is open, NaN elsewhere, and its state.
NodeState fill_node(surrogate::Table& t, std::size_t flat, std::size_t k, const std::vector<Seed>& seeds) {
  const std::size_t ns = seeds.size();
  std::vector<SeedState> finished;
  std::vector<Fields> open, recorded;
  for (std::size_t s = 0; s < ns; ++s) {
    const std::size_t at = flat * ns + s;
    t.per_seed.state[at] = static_cast<unsigned char>(surrogate::SeedCode::none);
    if (seeds[s].r == nullptr) continue;
    const SeedState st = seeds[s].states[k];
    finished.push_back(st);
    t.per_seed.state[at] = static_cast<unsigned char>(code(st));
    if (k >= seeds[s].r->stages.size()) continue;
    const Fields v = stage_fields(seeds[s].r->stages[k], seeds[s].r->initial_bonds);
    recorded.push_back(v);
    if (st != SeedState::open) continue;
    open.push_back(v);
    for (std::size_t f = 0; f < nf; ++f) t.per_seed.values[f][at] = v[f];
  }
  NodeState node = node_state(finished, ns);
  const std::vector<Fields>& used = node == NodeState::open ? open : recorded;
  mean_spread(node == NodeState::closed ? std::vector<Fields>{} : used, t, flat);
  t.seeds[flat] = node == NodeState::closed ? 0 : static_cast<int>(used.size());
  bool finite = true;
  for (std::size_t f = 0; f < nf; ++f)
    finite = finite && std::isfinite(t.values[f][flat]) && std::isfinite(t.spread[f][flat]);
  if (node == NodeState::open && !finite) node = NodeState::hole;
  for (std::size_t f = 0; f < nf; ++f) {
    if (!std::isfinite(t.spread[f][flat])) t.spread[f][flat] = 0;  // never let a non-finite spread through
  }
  t.valid[flat] = node == NodeState::open ? 1 : 0;
  t.closed[flat] = node == NodeState::closed ? 1 : 0;
  return node;
}

/// The grid of the points [first, first + nm·nc·ne·nt·ns) of `points` (expansion order), on `axes`.
surrogate::Table build_grid(const Plan& plan, const std::vector<PointSpec>& points, const Results& results,
                            std::size_t first, surrogate::Axes axes) {
  const std::size_t ns = plan.seeds.size(), nk = plan.stages_Pa.size();
  const auto shape = axes.shape();
  surrogate::Table t = surrogate::Table::allocate(std::move(axes));
  t.per_seed.seeds = plan.seeds;
  for (auto& v : t.per_seed.values) v.assign(t.axes.size() * ns, std::numeric_limits<double>::quiet_NaN());
  t.per_seed.state.assign(t.axes.size() * ns, 0);
  std::size_t group = first;  // the first seed of the current (mesh, c, E, τ)
  for (std::size_t im = 0; im < shape[0]; ++im)
    for (std::size_t ic = 0; ic < shape[1]; ++ic)
      for (std::size_t ie = 0; ie < shape[2]; ++ie)
        for (std::size_t it = 0; it < shape[3]; ++it, group += ns) {
          std::vector<Seed> seeds(ns);
          for (std::size_t s = 0; s < ns; ++s) {
            const auto& r = results[group + s];
            if (!r) continue;
            check_stages(plan, points[group + s], *r);
            seeds[s] = Seed{.r = &*r, .states = seed_states(*r, nk, plan.meshes[im].d_ave_m())};
          }
          for (std::size_t k = 0; k < nk; ++k) fill_node(t, t.axes.index(im, ic, ie, it, k), k, seeds);
        }
  return t;
}

/// The conventional grid (schema 3) from a table built over the conventional points.
surrogate::ConventionalGrid conventional_grid(surrogate::Table&& u) {
  surrogate::ConventionalGrid c;
  c.axes = u.axes;
  c.porosity = std::move(u.values[static_cast<int>(Field::porosity)]);
  c.thickness = std::move(u.values[static_cast<int>(Field::channel_aperture)]);
  c.porosity_spread = std::move(u.spread[static_cast<int>(Field::porosity)]);
  c.thickness_spread = std::move(u.spread[static_cast<int>(Field::channel_aperture)]);
  c.valid = std::move(u.valid);
  c.closed = std::move(u.closed);
  c.seeds = std::move(u.seeds);
  c.seed_porosity = std::move(u.per_seed.values[static_cast<int>(Field::porosity)]);
  c.seed_thickness = std::move(u.per_seed.values[static_cast<int>(Field::channel_aperture)]);
  c.seed_state = std::move(u.per_seed.state);
  return c;
}

std::size_t count(const std::vector<unsigned char>& v) {
  std::size_t n = 0;
  for (unsigned char x : v) n += x != 0 ? 1 : 0;
  return n;
}

}  // namespace

Assembly assemble(const Plan& plan, const Store& store) {
  const auto points = expand(plan);
  Assembly out;
  std::map<std::string, std::size_t> builds;  // computing binary -> points
  const Results results = read_points(plan, store, points, out, builds);

  surrogate::Axes axes;
  for (const auto& m : plan.meshes) {
    axes.mesh.push_back(surrogate::Mesh{
        .label = m.label, .d_min_m = m.d_min_m, .d_max_m = m.d_max_m, .d_ave_m = m.d_ave_m()});
  }
  axes.concentration_kg_m2 = plan.concentration_kg_m2;
  axes.modulus_Pa = plan.modulus_Pa;
  axes.stress_Pa = plan.stages_Pa;
  surrogate::Axes channel_axes = axes;
  channel_axes.tau = actual_tau(plan, points, results);
  surrogate::Table t = build_grid(plan, points, results, 0, std::move(channel_axes));
  out.nodes = t.axes.size();
  out.valid_nodes = count(t.valid);
  out.closed_nodes = count(t.closed);
  if (!plan.conventional_tau.empty()) {
    // A uniform layer's τ only sets its mass (its tau_actual is the nominal τ): the plan's values.
    axes.tau = plan.conventional_tau;
    t.conventional =
        conventional_grid(build_grid(plan, points, results, plan.point_count(), std::move(axes)));
    out.conventional_nodes = t.conventional->axes.size();
    out.conventional_valid_nodes = count(t.conventional->valid);
    out.conventional_closed_nodes = count(t.conventional->closed);
  }
  t.provenance =
      surrogate::Provenance{.generator_version = fmt::format("chanfrac {} (point model revision {})",
                                                             chanfrac::version, point_model_revision),
                            .git_commit = provenance_commit(builds),
                            .created_utc = text::utc_now(),
                            .plan_text = plan.text,
                            .rock_model = plan.rock_model,
                            .geometry = plan.geometry,
                            .grain_size = std::string(model::grain_size_name(plan.grain_size)),
                            .initial_pillar_height_m = initial_pillar_height_m(plan.resolution),
                            .initial_pillar_height_source = "the plan's channel cell"};
  out.table = std::move(t);
  return out;
}

}  // namespace chanfrac::campaign
