// Assembly: store → surrogate::Table (mean and spread over seeds, validity mask, provenance).
#include "campaign/assemble.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

#include "campaign/channel_point.hpp"
#include "chanfrac_version.hpp"
#include "model/mesh.hpp"
#include "surrogate/table_io.hpp"

namespace chanfrac::campaign {
namespace {

using surrogate::Field;

bool close_rel(double a, double b, double rel) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b));
}

/// The conductivity model's domain (model::evaluate requires 0 < φ < 1 and w_f > 0).
bool inside_model(const StageRecord& r) {
  return r.porosity > 0 && r.porosity < 1 && r.channel_aperture_m > 0;
}

std::array<double, surrogate::field_count> stage_fields(const StageRecord& r, double initial_bonds) {
  std::array<double, surrogate::field_count> v{};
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

}  // namespace

Assembly assemble(const Plan& plan, const Store& store) {
  constexpr double rel_tol = 1e-9;
  const auto points = expand(plan);
  const std::size_t nm = plan.meshes.size(), nc = plan.concentration_kg_m2.size(),
                    ne = plan.modulus_Pa.size(), nt = plan.tau.size(), ns = plan.seeds.size(),
                    nk = plan.stages_Pa.size();

  Assembly out;
  std::map<std::string, std::size_t> builds;  // computing binary -> points
  // Read every point once, in expansion order (mesh, c, E, τ, seed).
  std::vector<std::optional<PointResult>> results(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Lookup l = store.lookup(points[i]);
    if (l.state == Lookup::State::ok) {
      results[i] = l.point.result;
      ++out.points_ok;
      ++builds[l.point.build];
      const auto& st = l.point.result.stages;
      if (!st.empty() && std::isnan(st.back().rock_tensile_failures)) {
        ++out.rock_failures_unknown;
      } else if (!st.empty() && st.back().rock_tensile_failures + st.back().rock_shear_failures > 0) {
        Assembly::RockFailure f{.key = points[i].key(),
                                .first_stress_Pa = 0,
                                .count = st.back().rock_tensile_failures + st.back().rock_shear_failures};
        for (const StageRecord& r : st) {
          if (r.rock_tensile_failures + r.rock_shear_failures > 0) {
            f.first_stress_Pa = r.stress_Pa;
            break;
          }
        }
        out.rock_failures.push_back(f);
      }
      Assembly::OutsideModel om{.key = points[i].key(),
                                .mesh = points[i].mesh,
                                .concentration_kg_m2 = points[i].concentration_kg_m2,
                                .tau = points[i].tau};
      for (const StageRecord& r : st) {
        if (inside_model(r) || !std::isfinite(r.porosity) || !std::isfinite(r.channel_aperture_m)) continue;
        if (om.stages++ == 0) {
          om.first_stress_Pa = r.stress_Pa;
          om.porosity = r.porosity;
          om.channel_aperture_m = r.channel_aperture_m;
        }
      }
      if (om.stages > 0) out.outside_model.push_back(std::move(om));
      if (st.size() < nk) {
        out.closures.push_back({.key = points[i].key(),
                                .mesh = points[i].mesh,
                                .concentration_kg_m2 = points[i].concentration_kg_m2,
                                .tau = points[i].tau,
                                .closed_at_Pa = plan.stages_Pa[st.size()]});
      }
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

  // τ axis: the actual cell τ, identical for every finished point sharing a nominal τ.
  std::vector<double> tau_axis = plan.tau;
  for (std::size_t it = 0; it < nt; ++it) {
    std::optional<std::size_t> first;
    for (std::size_t i = 0; i < points.size(); ++i) {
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
                        "{:.17g} (they must "
                        "agree within {} relative)",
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

  surrogate::Axes axes;
  for (const auto& m : plan.meshes) {
    axes.mesh.push_back(surrogate::Mesh{
        .label = m.label, .d_min_m = m.d_min_m, .d_max_m = m.d_max_m, .d_ave_m = m.d_ave_m()});
  }
  axes.concentration_kg_m2 = plan.concentration_kg_m2;
  axes.modulus_Pa = plan.modulus_Pa;
  axes.tau = tau_axis;
  axes.stress_Pa = plan.stages_Pa;
  surrogate::Table t = surrogate::Table::allocate(axes);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::size_t group = 0;  // index of the first seed of the current (mesh, c, E, τ) in `points`
  for (std::size_t im = 0; im < nm; ++im) {
    for (std::size_t ic = 0; ic < nc; ++ic) {
      for (std::size_t ie = 0; ie < ne; ++ie) {
        for (std::size_t it = 0; it < nt; ++it, group += ns) {
          // Check stage stresses once per point.
          for (std::size_t s = 0; s < ns; ++s) {
            const auto& r = results[group + s];
            if (!r) continue;
            if (r->stages.size() > nk) {
              throw std::runtime_error(fmt::format("point {}: {} stages recorded but the plan has {}",
                                                   points[group + s].key(), r->stages.size(), nk));
            }
            for (std::size_t k = 0; k < r->stages.size(); ++k) {
              if (!close_rel(r->stages[k].stress_Pa, plan.stages_Pa[k], rel_tol)) {
                throw std::runtime_error(
                    fmt::format("point {}: stage {} was recorded at {} Pa, the plan asks {} Pa",
                                points[group + s].key(), k, r->stages[k].stress_Pa, plan.stages_Pa[k]));
              }
            }
          }
          for (std::size_t k = 0; k < nk; ++k) {
            const std::size_t flat = t.axes.index(im, ic, ie, it, k);
            std::vector<std::array<double, surrogate::field_count>> samples;
            bool valid = true;
            for (std::size_t s = 0; s < ns; ++s) {
              const auto& r = results[group + s];
              if (!r || k >= r->stages.size()) {
                valid = false;
                continue;
              }
              valid = valid && r->stages[k].converged && inside_model(r->stages[k]);
              samples.push_back(stage_fields(r->stages[k], r->initial_bonds));
            }
            const auto n = static_cast<double>(samples.size());
            for (std::size_t f = 0; f < surrogate::field_count; ++f) {
              double mean = nan, spread = 0;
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
              valid = valid && std::isfinite(mean) && std::isfinite(spread);
              t.values[f][flat] = mean;
              t.spread[f][flat] = spread;
            }
            t.seeds[flat] = static_cast<int>(samples.size());
            if (!valid) {
              // Keep the seeds' data for inspection but never let a non-finite spread through.
              for (std::size_t f = 0; f < surrogate::field_count; ++f) {
                if (!std::isfinite(t.spread[f][flat])) t.spread[f][flat] = 0;
              }
            }
            t.valid[flat] = valid ? 1 : 0;
            out.valid_nodes += valid ? 1 : 0;
          }
        }
      }
    }
  }
  out.nodes = t.axes.size();
  t.provenance =
      surrogate::Provenance{.generator_version = fmt::format("chanfrac {} (point model revision {})",
                                                             chanfrac::version, point_model_revision),
                            .git_commit = provenance_commit(builds),
                            .created_utc = utc_now(),
                            .plan_text = plan.text,
                            .rock_model = plan.rock_model,
                            .geometry = plan.geometry,
                            .grain_size = std::string(model::grain_size_name(plan.grain_size)),
                            .initial_pillar_height_m = initial_pillar_height_m(plan.resolution),
                            .initial_pillar_height_source = "the plan's channel cell"};
  out.table = std::move(t);
  return out;
}

surrogate::Table trim_to_valid(const surrogate::Table& t, const Plan::Priority* core) {
  const surrogate::Axes& ax = t.axes;
  const std::array<std::size_t, 5> n{ax.mesh.size(), ax.concentration_kg_m2.size(), ax.modulus_Pa.size(),
                                     ax.tau.size(), ax.stress_Pa.size()};
  // The box: per axis the kept indices. Start from the values that hold at least one valid node.
  std::array<std::vector<char>, 5> keep;
  for (std::size_t d = 0; d < 5; ++d) keep[d].assign(n[d], 0);
  bool any = false;
  const auto for_each = [&](auto&& fn) {
    for (std::size_t a = 0; a < n[0]; ++a)
      for (std::size_t b = 0; b < n[1]; ++b)
        for (std::size_t c = 0; c < n[2]; ++c)
          for (std::size_t d = 0; d < n[3]; ++d)
            for (std::size_t e = 0; e < n[4]; ++e) fn(std::array<std::size_t, 5>{a, b, c, d, e});
  };
  for_each([&](const std::array<std::size_t, 5>& i) {
    if (!t.valid[ax.index(i[0], i[1], i[2], i[3], i[4])]) return;
    for (std::size_t d = 0; d < 5; ++d) keep[d][i[d]] = 1;
    any = true;
  });
  if (!any) {
    throw std::runtime_error(
        "the table holds no valid node (no finished, converged DEM point inside the conductivity model's "
        "domain yet)");
  }
  const std::array<std::vector<char>, 5> holds_valid = keep;  // the values with at least one valid node
  // A core (the plan's first [[priority]]): start from its axis values only (empty lists: all).
  std::array<std::vector<char>, 5> outside;  // values the grow phase may try to add back
  for (std::size_t d = 0; d < 5; ++d) outside[d].assign(n[d], 0);
  if (core != nullptr) {
    const auto restrict = [&](std::size_t d, auto&& in_core) {
      for (std::size_t i = 0; i < n[d]; ++i) {
        if (keep[d][i] && !in_core(i)) {
          keep[d][i] = 0;
          outside[d][i] = 1;
        }
      }
    };
    const auto has = [](const auto& list, const auto& v) {
      return list.empty() || std::find(list.begin(), list.end(), v) != list.end();
    };
    restrict(0, [&](std::size_t i) { return has(core->mesh, ax.mesh[i].label); });
    restrict(1, [&](std::size_t i) { return has(core->concentration_kg_m2, ax.concentration_kg_m2[i]); });
    restrict(2, [&](std::size_t i) { return has(core->modulus_Pa, ax.modulus_Pa[i]); });
    restrict(3, [&](std::size_t i) {
      // the τ axis holds the actual τ; the core lists nominal ones (equal with fit_rock_to_cell)
      if (core->tau.empty()) return true;
      for (double v : core->tau) {
        if (std::abs(v - ax.tau[i]) <= 1e-6 * v) return true;
      }
      return false;
    });
    bool left = false;
    for (std::size_t d = 0; d < 5; ++d)
      left = left || std::any_of(keep[d].begin(), keep[d].end(), [](char k) { return k != 0; });
    for (std::size_t d = 0; d < 5; ++d) {
      if (std::none_of(keep[d].begin(), keep[d].end(), [](char k) { return k != 0; })) left = false;
    }
    if (!left) throw std::runtime_error("the first [[priority]] group holds no valid node yet");
  }
  const auto box_invalid = [&](const std::array<std::vector<char>, 5>& box) {
    std::size_t bad = 0;
    for_each([&](const std::array<std::size_t, 5>& i) {
      for (std::size_t d = 0; d < 5; ++d)
        if (!box[d][i[d]]) return;
      bad += t.valid[ax.index(i[0], i[1], i[2], i[3], i[4])] ? 0 : 1;
    });
    return bad;
  };
  using Box = std::array<std::vector<char>, 5>;
  // Greedy: while the box holds an invalid node, drop the axis value whose slice has the largest
  // share of invalid nodes (ties: an interior value before an edge value, so the ranges survive;
  // then σ, τ, E, c, mesh), among the values `droppable` allows. False if no allowed drop is left.
  const auto shrink = [&](Box& box, auto&& droppable) {
    for (;;) {
      std::array<std::vector<std::size_t>, 5> bad, total;
      for (std::size_t d = 0; d < 5; ++d) {
        bad[d].assign(n[d], 0);
        total[d].assign(n[d], 0);
      }
      std::size_t invalid = 0;
      for_each([&](const std::array<std::size_t, 5>& i) {
        for (std::size_t d = 0; d < 5; ++d)
          if (!box[d][i[d]]) return;
        const bool ok = t.valid[ax.index(i[0], i[1], i[2], i[3], i[4])] != 0;
        invalid += ok ? 0 : 1;
        for (std::size_t d = 0; d < 5; ++d) {
          ++total[d][i[d]];
          bad[d][i[d]] += ok ? 0 : 1;
        }
      });
      if (invalid == 0) return true;
      const std::array<std::size_t, 5> order{4, 3, 2, 1, 0};
      std::size_t best_d = 5, best_i = 0;
      double best_share = -1.0;
      bool best_interior = false;
      for (std::size_t d : order) {
        std::size_t first = n[d], last = 0, kept = 0;
        for (std::size_t i = 0; i < n[d]; ++i) {
          if (!box[d][i]) continue;
          first = std::min(first, i);
          last = i;
          ++kept;
        }
        if (kept < 2) continue;  // an axis keeps at least one value
        for (std::size_t i = 0; i < n[d]; ++i) {
          if (!box[d][i] || bad[d][i] == 0) continue;
          const bool interior = i != first && i != last;
          if (!droppable(d, i, interior)) continue;
          const double share = static_cast<double>(bad[d][i]) / static_cast<double>(total[d][i]);
          if (share > best_share + 1e-12 ||
              (std::abs(share - best_share) <= 1e-12 && interior && !best_interior)) {
            best_share = share;
            best_d = d;
            best_i = i;
            best_interior = interior;
          }
        }
      }
      if (best_d == 5) return false;
      box[best_d][best_i] = 0;
    }
  };
  // Grow (with a core): add back, axis by axis, every value outside the core that keeps the box fully
  // valid, until nothing more fits.
  const auto grow = [&](Box& box, const Box& candidates) {
    for (bool grown = true; grown;) {
      grown = false;
      for (std::size_t d = 0; d < 5; ++d) {
        for (std::size_t i = 0; i < n[d]; ++i) {
          if (!candidates[d][i] || box[d][i]) continue;
          box[d][i] = 1;
          if (box_invalid(box) == 0) {
            grown = true;
          } else {
            box[d][i] = 0;
          }
        }
      }
    }
  };
  const auto nodes = [&](const Box& box) {
    std::size_t p = 1;
    for (std::size_t d = 0; d < 5; ++d)
      p *= static_cast<std::size_t>(std::count(box[d].begin(), box[d].end(), 1));
    return p;
  };
  if (!shrink(keep, [](std::size_t, std::size_t, bool) { return true; })) {
    throw std::runtime_error("the table holds no fully valid sub-grid");
  }
  if (core != nullptr) {
    // What is left of the core after the shrink, on the axes the core lists: never dropped below.
    Box core_values = keep;
    const std::array<bool, 5> listed{!core->mesh.empty(), !core->concentration_kg_m2.empty(),
                                     !core->modulus_Pa.empty(), !core->tau.empty(), false};
    for (std::size_t d = 0; d < 5; ++d)
      if (!listed[d]) core_values[d].assign(n[d], 0);
    grow(keep, outside);
    // The ends of every axis the core does not list, before the exchanges: the only values there that
    // an exchange may trade (σ_min, σ_max).
    Box ends;
    for (std::size_t d = 0; d < 5; ++d) {
      ends[d].assign(n[d], 0);
      if (listed[d]) continue;
      const auto first = std::find(keep[d].begin(), keep[d].end(), 1);
      const auto last = std::find(keep[d].rbegin(), keep[d].rend(), 1);
      if (first != keep[d].end()) ends[d][static_cast<std::size_t>(first - keep[d].begin())] = 1;
      if (last != keep[d].rend()) ends[d][n[d] - 1 - static_cast<std::size_t>(last - keep[d].rbegin())] = 1;
    }
    // Exchange: a value outside the box may come in if dropping edge values (never the core's, never
    // leaving a hole inside an axis) makes room for more nodes than they cost; e.g. σ 60 MPa, where
    // one 20/40 point at τ 0.3 did not converge, against the whole 20/40 mesh.
    for (bool improved = true; improved;) {
      improved = false;
      for (std::size_t d = 0; d < 5 && !improved; ++d) {
        for (std::size_t i = 0; i < n[d] && !improved; ++i) {
          if (!outside[d][i] || keep[d][i]) continue;
          Box cand = keep;
          cand[d][i] = 1;
          const bool ok = shrink(cand, [&](std::size_t dd, std::size_t ii, bool interior) {
            if (interior || core_values[dd][ii] || (dd == d && ii == i)) return false;
            return listed[dd] || ends[dd][ii] != 0;
          });
          if (!ok) continue;
          grow(cand, outside);
          if (nodes(cand) > nodes(keep)) {
            keep = cand;
            improved = true;
          }
        }
      }
    }
    // A value dropped earlier (by the shrink or an exchange) may fit again after the exchanges.
    grow(keep, holds_valid);
  }
  std::array<std::vector<std::size_t>, 5> idx;
  for (std::size_t d = 0; d < 5; ++d)
    for (std::size_t i = 0; i < n[d]; ++i)
      if (keep[d][i]) idx[d].push_back(i);
  surrogate::Axes out;
  std::string dropped;
  const auto note = [&dropped](const std::string& name, const std::string& v) {
    dropped += fmt::format("{}{} {}", dropped.empty() ? "" : "; ", name, v);
  };
  for (std::size_t i = 0; i < n[0]; ++i)
    keep[0][i] ? out.mesh.push_back(ax.mesh[i]) : note("mesh", ax.mesh[i].label);
  for (std::size_t i = 0; i < n[1]; ++i)
    keep[1][i] ? out.concentration_kg_m2.push_back(ax.concentration_kg_m2[i])
               : note("concentration_kg_m2", fmt::format("{}", ax.concentration_kg_m2[i]));
  for (std::size_t i = 0; i < n[2]; ++i)
    keep[2][i] ? out.modulus_Pa.push_back(ax.modulus_Pa[i])
               : note("modulus_GPa", fmt::format("{}", ax.modulus_Pa[i] * 1e-9));
  for (std::size_t i = 0; i < n[3]; ++i)
    keep[3][i] ? out.tau.push_back(ax.tau[i]) : note("tau", fmt::format("{:.6g}", ax.tau[i]));
  for (std::size_t i = 0; i < n[4]; ++i)
    keep[4][i] ? out.stress_Pa.push_back(ax.stress_Pa[i])
               : note("stress_MPa", fmt::format("{}", ax.stress_Pa[i] * 1e-6));
  surrogate::Table r = surrogate::Table::allocate(out);
  for (std::size_t a = 0; a < idx[0].size(); ++a)
    for (std::size_t b = 0; b < idx[1].size(); ++b)
      for (std::size_t c = 0; c < idx[2].size(); ++c)
        for (std::size_t d = 0; d < idx[3].size(); ++d)
          for (std::size_t e = 0; e < idx[4].size(); ++e) {
            const std::size_t from = ax.index(idx[0][a], idx[1][b], idx[2][c], idx[3][d], idx[4][e]);
            const std::size_t to = out.index(a, b, c, d, e);
            for (std::size_t f = 0; f < surrogate::field_count; ++f) {
              r.values[f][to] = t.values[f][from];
              r.spread[f][to] = t.spread[f][from];
            }
            r.valid[to] = t.valid[from];
            r.seeds[to] = t.seeds[from];
          }
  std::size_t valid_all = 0;
  for (unsigned char v : t.valid) valid_all += v;
  r.provenance = t.provenance;
  r.provenance.plan_text += fmt::format(
      "\n# chanfrac campaign assemble: the largest fully valid sub-grid found greedily, {} nodes (the plan "
      "grid has {} nodes, {} valid); dropped: {}\n",
      out.size(), ax.size(), valid_all, dropped.empty() ? "none" : dropped);
  return r;
}

std::string shape_text(const surrogate::Axes& x) {
  std::vector<std::string> meshes;
  for (const auto& m : x.mesh) meshes.push_back(m.label);
  std::vector<double> e_gpa, tau;
  for (double e : x.modulus_Pa) e_gpa.push_back(e * 1e-9);
  for (double t : x.tau) tau.push_back(std::round(t * 1e4) / 1e4);
  return fmt::format(
      "[{}, {}, {}, {}, {}] = {} nodes: mesh {}; c {} kg/m^2; E {} GPa; tau {}; sigma {:g}-{:g} MPa",
      x.mesh.size(), x.concentration_kg_m2.size(), x.modulus_Pa.size(), x.tau.size(), x.stress_Pa.size(),
      x.size(), fmt::join(meshes, ", "), fmt::join(x.concentration_kg_m2, ", "), fmt::join(e_gpa, ", "),
      fmt::join(tau, ", "), x.stress_Pa.front() * 1e-6, x.stress_Pa.back() * 1e-6);
}

namespace {

/// Per mesh the main table lacks: trim_to_valid from the first [[priority]] restricted to that mesh, or,
/// if that finds no fully valid box (the mesh has no valid node at the priority's c, E, τ), from the mesh
/// alone. Files of meshes the main table holds, or with no valid node at all, are removed.
template <class Write>
std::vector<Assembly::PerMesh> write_per_mesh(const Plan& plan, const surrogate::Table& grid,
                                              const surrogate::Table& main, const Write& write) {
  std::vector<Assembly::PerMesh> out;
  for (const MeshClass& m : plan.meshes) {
    Assembly::PerMesh pm{.mesh = m.label, .file = plan.per_mesh_file(m.label), .written = false, .shape = {}};
    const bool in_main = main.axes.has_mesh(m.label);
    std::optional<surrogate::Table> r;
    if (in_main) {
      pm.shape = fmt::format("not written: {} holds {}", plan.output.string(), m.label);
    } else {
      Plan::Priority core = plan.priority.empty() ? Plan::Priority{} : plan.priority.front();
      core.mesh = {m.label};
      try {
        r = trim_to_valid(grid, &core);
      } catch (const std::runtime_error&) {
        try {
          core = Plan::Priority{};
          core.mesh = {m.label};
          r = trim_to_valid(grid, &core);
        } catch (const std::runtime_error& e) {
          pm.shape = fmt::format("not written: {}", e.what());
        }
      }
    }
    if (r) {
      write(pm.file, *r);
      pm.written = true;
      pm.shape = shape_text(r->axes);
    } else {
      std::filesystem::remove(pm.file);  // never leave a table of an older store under this name
    }
    out.push_back(std::move(pm));
  }
  return out;
}

}  // namespace

Assembly assemble_and_write(const Plan& plan, const Store& store) {
  Assembly a = assemble(plan, store);
  const auto write = [](const std::filesystem::path& file, const surrogate::Table& t) {
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    surrogate::write_table(file, t);
  };
  if (plan.trim_table) {
    if (!plan.output_grid.empty()) write(plan.output_grid, a.table);
    if (a.valid_nodes > 0) {
      // Throws if no fully valid sub-grid exists; per-mesh files are then left as they are, like plan.output.
      const surrogate::Table r =
          trim_to_valid(a.table, plan.priority.empty() ? nullptr : &plan.priority.front());
      write(plan.output, r);
      a.trimmed = shape_text(r.axes);
      if (!plan.output_per_mesh.empty()) a.per_mesh = write_per_mesh(plan, a.table, r, write);
    }
  } else {
    write(plan.output, a.table);
  }
  return a;
}

}  // namespace chanfrac::campaign
