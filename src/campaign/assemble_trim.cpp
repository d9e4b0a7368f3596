// trim_to_valid (assemble.hpp): the largest box of the table without holes, found greedily.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "campaign/assemble.hpp"

namespace chanfrac::campaign {
namespace {

using Box = std::array<std::vector<char>, 5>;  ///< per axis: 1 = value kept
using Index = std::array<std::size_t, 5>;

/// The search over boxes of one table: a node is usable when it is valid or closed (an answer, K = 0).
class BoxSearch {
 public:
  explicit BoxSearch(const surrogate::Table& t) : t_(t), n_(t.axes.shape()) {}
  const std::array<std::size_t, 5>& n() const { return n_; }

  template <class Fn>
  void for_each(Fn&& fn) const {
    for (std::size_t a = 0; a < n_[0]; ++a)
      for (std::size_t b = 0; b < n_[1]; ++b)
        for (std::size_t c = 0; c < n_[2]; ++c)
          for (std::size_t d = 0; d < n_[3]; ++d)
            for (std::size_t e = 0; e < n_[4]; ++e) fn(Index{a, b, c, d, e});
  }
  bool usable(const Index& i) const {
    const std::size_t flat = t_.axes.index(i[0], i[1], i[2], i[3], i[4]);
    return t_.valid[flat] != 0 || t_.is_closed(flat);
  }
  static bool inside(const Box& box, const Index& i) {
    for (std::size_t d = 0; d < 5; ++d)
      if (!box[d][i[d]]) return false;
    return true;
  }
  std::size_t holes(const Box& box) const {
    std::size_t bad = 0;
    for_each([&](const Index& i) { bad += inside(box, i) && !usable(i) ? 1 : 0; });
    return bad;
  }
  static std::size_t nodes(const Box& box) {
    std::size_t p = 1;
    for (std::size_t d = 0; d < 5; ++d)
      p *= static_cast<std::size_t>(std::count(box[d].begin(), box[d].end(), 1));
    return p;
  }
  Box empty() const {
    Box b;
    for (std::size_t d = 0; d < 5; ++d) b[d].assign(n_[d], 0);
    return b;
  }

  /// Greedy: while the box holds a hole, drop the axis value whose slice has the largest share of holes
  /// (ties: an interior value before an edge value, so the ranges survive; then σ, τ, E, c, mesh), among
  /// the values `droppable(d, i, interior)` allows. False if no allowed drop is left.
  template <class Droppable>
  bool shrink(Box& box, Droppable&& droppable) const {
    for (;;) {
      std::array<std::vector<std::size_t>, 5> bad, total;
      for (std::size_t d = 0; d < 5; ++d) {
        bad[d].assign(n_[d], 0);
        total[d].assign(n_[d], 0);
      }
      std::size_t invalid = 0;
      for_each([&](const Index& i) {
        if (!inside(box, i)) return;
        const bool ok = usable(i);
        invalid += ok ? 0 : 1;
        for (std::size_t d = 0; d < 5; ++d) {
          ++total[d][i[d]];
          bad[d][i[d]] += ok ? 0 : 1;
        }
      });
      if (invalid == 0) return true;
      const auto [best_d, best_i] = worst_value(box, bad, total, droppable);
      if (best_d == 5) return false;
      box[best_d][best_i] = 0;
    }
  }

  /// Add back, axis by axis, every candidate value that keeps the box free of holes, until nothing fits.
  void grow(Box& box, const Box& candidates) const {
    for (bool grown = true; grown;) {
      grown = false;
      for (std::size_t d = 0; d < 5; ++d) {
        for (std::size_t i = 0; i < n_[d]; ++i) {
          if (!candidates[d][i] || box[d][i]) continue;
          box[d][i] = 1;
          if (holes(box) == 0) {
            grown = true;
          } else {
            box[d][i] = 0;
          }
        }
      }
    }
  }

 private:
  template <class Droppable>
  std::pair<std::size_t, std::size_t> worst_value(const Box& box,
                                                  const std::array<std::vector<std::size_t>, 5>& bad,
                                                  const std::array<std::vector<std::size_t>, 5>& total,
                                                  Droppable&& droppable) const {
    std::size_t best_d = 5, best_i = 0;
    double best_share = -1.0;
    bool best_interior = false;
    for (std::size_t d : {4, 3, 2, 1, 0}) {
      std::size_t first = n_[d], last = 0, kept = 0;
      for (std::size_t i = 0; i < n_[d]; ++i) {
        if (!box[d][i]) continue;
        first = std::min(first, i);
        last = i;
        ++kept;
      }
      if (kept < 2) continue;  // an axis keeps at least one value
      for (std::size_t i = 0; i < n_[d]; ++i) {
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
    return {best_d, best_i};
  }

  const surrogate::Table& t_;
  std::array<std::size_t, 5> n_;
};

/// Restrict `keep` to the core's axis values (empty lists: all); the values taken out go to `outside`.
void restrict_to_core(const surrogate::Axes& ax, const Plan::Priority& core, Box& keep, Box& outside) {
  const auto restrict = [&](std::size_t d, auto&& in_core) {
    for (std::size_t i = 0; i < keep[d].size(); ++i) {
      if (keep[d][i] && !in_core(i)) {
        keep[d][i] = 0;
        outside[d][i] = 1;
      }
    }
  };
  const auto has = [](const auto& list, const auto& v) {
    return list.empty() || std::find(list.begin(), list.end(), v) != list.end();
  };
  restrict(0, [&](std::size_t i) { return has(core.mesh, ax.mesh[i].label); });
  restrict(1, [&](std::size_t i) { return has(core.concentration_kg_m2, ax.concentration_kg_m2[i]); });
  restrict(2, [&](std::size_t i) { return has(core.modulus_Pa, ax.modulus_Pa[i]); });
  restrict(3, [&](std::size_t i) {
    // the τ axis holds the actual τ; the core lists nominal ones (equal with fit_rock_to_cell)
    if (core.tau.empty()) return true;
    return std::any_of(core.tau.begin(), core.tau.end(),
                       [&](double v) { return std::abs(v - ax.tau[i]) <= 1e-6 * v; });
  });
  for (std::size_t d = 0; d < 5; ++d) {
    if (std::none_of(keep[d].begin(), keep[d].end(), [](char k) { return k != 0; }))
      throw std::runtime_error("the first [[priority]] group holds no valid node yet");
  }
}

/// With a core: grow, then exchange edge values for larger slices, then grow again (assemble.hpp).
void exchange(const BoxSearch& s, const Plan::Priority& core, const Box& outside, const Box& holds_valid,
              Box& keep) {
  const auto& n = s.n();
  // What is left of the core after the shrink, on the axes the core lists: never dropped below.
  Box core_values = keep;
  const std::array<bool, 5> listed{!core.mesh.empty(), !core.concentration_kg_m2.empty(),
                                   !core.modulus_Pa.empty(), !core.tau.empty(), false};
  for (std::size_t d = 0; d < 5; ++d)
    if (!listed[d]) core_values[d].assign(n[d], 0);
  s.grow(keep, outside);
  // The ends of every axis the core does not list, before the exchanges: the only values there that an
  // exchange may trade (σ_min, σ_max).
  Box ends = s.empty();
  for (std::size_t d = 0; d < 5; ++d) {
    if (listed[d]) continue;
    const auto first = std::find(keep[d].begin(), keep[d].end(), 1);
    const auto last = std::find(keep[d].rbegin(), keep[d].rend(), 1);
    if (first != keep[d].end()) ends[d][static_cast<std::size_t>(first - keep[d].begin())] = 1;
    if (last != keep[d].rend()) ends[d][n[d] - 1 - static_cast<std::size_t>(last - keep[d].rbegin())] = 1;
  }
  // A value outside the box may come in if dropping edge values (never the core's, never leaving a gap
  // inside an axis) makes room for more nodes than they cost.
  for (bool improved = true; improved;) {
    improved = false;
    for (std::size_t d = 0; d < 5 && !improved; ++d) {
      for (std::size_t i = 0; i < n[d] && !improved; ++i) {
        if (!outside[d][i] || keep[d][i]) continue;
        Box cand = keep;
        cand[d][i] = 1;
        const bool ok = s.shrink(cand, [&](std::size_t dd, std::size_t ii, bool interior) {
          if (interior || core_values[dd][ii] || (dd == d && ii == i)) return false;
          return listed[dd] || ends[dd][ii] != 0;
        });
        if (!ok) continue;
        s.grow(cand, outside);
        if (BoxSearch::nodes(cand) > BoxSearch::nodes(keep)) {
          keep = cand;
          improved = true;
        }
      }
    }
  }
  // A value dropped earlier (by the shrink or an exchange) may fit again after the exchanges.
  s.grow(keep, holds_valid);
}

/// Per axis the kept indices, the new axes and the dropped values in words.
struct Slice {
  std::array<std::vector<std::size_t>, 5> idx;
  surrogate::Axes axes;
  std::string dropped;
};

Slice slice_axes(const surrogate::Axes& ax, const Box& keep) {
  Slice s;
  for (std::size_t d = 0; d < 5; ++d)
    for (std::size_t i = 0; i < keep[d].size(); ++i)
      if (keep[d][i]) s.idx[d].push_back(i);
  const auto note = [&s](const std::string& name, const std::string& v) {
    s.dropped += fmt::format("{}{} {}", s.dropped.empty() ? "" : "; ", name, v);
  };
  for (std::size_t i = 0; i < keep[0].size(); ++i)
    keep[0][i] ? s.axes.mesh.push_back(ax.mesh[i]) : note("mesh", ax.mesh[i].label);
  for (std::size_t i = 0; i < keep[1].size(); ++i)
    keep[1][i] ? s.axes.concentration_kg_m2.push_back(ax.concentration_kg_m2[i])
               : note("concentration_kg_m2", fmt::format("{}", ax.concentration_kg_m2[i]));
  for (std::size_t i = 0; i < keep[2].size(); ++i)
    keep[2][i] ? s.axes.modulus_Pa.push_back(ax.modulus_Pa[i])
               : note("modulus_GPa", fmt::format("{}", ax.modulus_Pa[i] * 1e-9));
  for (std::size_t i = 0; i < keep[3].size(); ++i)
    keep[3][i] ? s.axes.tau.push_back(ax.tau[i]) : note("tau", fmt::format("{:.6g}", ax.tau[i]));
  for (std::size_t i = 0; i < keep[4].size(); ++i)
    keep[4][i] ? s.axes.stress_Pa.push_back(ax.stress_Pa[i])
               : note("stress_MPa", fmt::format("{}", ax.stress_Pa[i] * 1e-6));
  return s;
}

/// Calls fn(from, to) for every kept node: flat indices on `from_axes` and on `to_axes`, with the τ
/// indices `tau_idx` (the slice's, or all of a conventional grid's).
template <class Fn>
void for_kept(const Slice& s, const surrogate::Axes& from_axes, const surrogate::Axes& to_axes,
              const std::vector<std::size_t>& tau_idx, Fn&& fn) {
  for (std::size_t a = 0; a < s.idx[0].size(); ++a)
    for (std::size_t b = 0; b < s.idx[1].size(); ++b)
      for (std::size_t c = 0; c < s.idx[2].size(); ++c)
        for (std::size_t d = 0; d < tau_idx.size(); ++d)
          for (std::size_t e = 0; e < s.idx[4].size(); ++e)
            fn(from_axes.index(s.idx[0][a], s.idx[1][b], s.idx[2][c], tau_idx[d], s.idx[4][e]),
               to_axes.index(a, b, c, d, e));
}

/// The conventional grid on the slice's mesh, c, E and σ values (all its τ).
surrogate::ConventionalGrid slice_conventional(const surrogate::ConventionalGrid& c, const Slice& s,
                                               std::size_t ns) {
  surrogate::ConventionalGrid r;
  r.axes = s.axes;
  r.axes.tau = c.axes.tau;
  const std::size_t m = r.axes.size();
  for (auto* v : {&r.porosity, &r.thickness, &r.porosity_spread, &r.thickness_spread}) v->resize(m);
  r.valid.resize(m);
  r.closed.resize(m);
  r.seeds.resize(m);
  r.seed_porosity.resize(m * ns);
  r.seed_thickness.resize(m * ns);
  r.seed_state.resize(m * ns);
  std::vector<std::size_t> all_tau(c.axes.tau.size());
  for (std::size_t i = 0; i < all_tau.size(); ++i) all_tau[i] = i;
  for_kept(s, c.axes, r.axes, all_tau, [&](std::size_t from, std::size_t to) {
    r.porosity[to] = c.porosity[from];
    r.thickness[to] = c.thickness[from];
    r.porosity_spread[to] = c.porosity_spread[from];
    r.thickness_spread[to] = c.thickness_spread[from];
    r.valid[to] = c.valid[from];
    r.closed[to] = c.closed[from];
    r.seeds[to] = c.seeds[from];
    for (std::size_t k = 0; k < ns; ++k) {
      r.seed_porosity[to * ns + k] = c.seed_porosity[from * ns + k];
      r.seed_thickness[to * ns + k] = c.seed_thickness[from * ns + k];
      r.seed_state[to * ns + k] = c.seed_state[from * ns + k];
    }
  });
  return r;
}

/// The table on the box `keep`: every dataset sliced, the provenance noting what was dropped.
surrogate::Table slice_table(const surrogate::Table& t, const Box& keep) {
  const Slice s = slice_axes(t.axes, keep);
  surrogate::Table r = surrogate::Table::allocate(s.axes);
  const std::size_t ns = t.per_seed.count();
  r.per_seed.seeds = t.per_seed.seeds;
  for (auto& v : r.per_seed.values) v.resize(r.axes.size() * ns);
  r.per_seed.state.resize(r.axes.size() * ns);
  for_kept(s, t.axes, r.axes, s.idx[3], [&](std::size_t from, std::size_t to) {
    for (std::size_t f = 0; f < surrogate::field_count; ++f) {
      r.values[f][to] = t.values[f][from];
      r.spread[f][to] = t.spread[f][from];
      for (std::size_t k = 0; k < ns; ++k)
        r.per_seed.values[f][to * ns + k] = t.per_seed.values[f][from * ns + k];
    }
    for (std::size_t k = 0; k < ns; ++k) r.per_seed.state[to * ns + k] = t.per_seed.state[from * ns + k];
    r.valid[to] = t.valid[from];
    r.closed[to] = t.is_closed(from) ? 1 : 0;
    r.seeds[to] = t.seeds[from];
  });
  if (t.conventional) r.conventional = slice_conventional(*t.conventional, s, ns);
  std::size_t valid_all = 0, closed_all = 0;
  for (std::size_t i = 0; i < t.valid.size(); ++i) {
    valid_all += t.valid[i];
    closed_all += t.is_closed(i) ? 1 : 0;
  }
  r.provenance = t.provenance;
  // Closed nodes are answers (K = 0) and may stay inside the box; a table without any reads as before.
  r.provenance.plan_text += fmt::format(
      "\n# chanfrac campaign assemble: the largest fully valid sub-grid found greedily, {} nodes (the plan "
      "grid has {} nodes, {} valid{}); dropped: {}\n",
      s.axes.size(), t.axes.size(), valid_all, closed_all > 0 ? fmt::format(", {} closed", closed_all) : "",
      s.dropped.empty() ? "none" : s.dropped);
  return r;
}

}  // namespace

surrogate::Table trim_to_valid(const surrogate::Table& t, const Plan::Priority* core) {
  const BoxSearch s(t);
  // The box: per axis the kept indices. Start from the values that hold at least one usable node.
  Box keep = s.empty();
  bool any = false;
  s.for_each([&](const Index& i) {
    if (!s.usable(i) || !t.valid[t.axes.index(i[0], i[1], i[2], i[3], i[4])]) return;
    for (std::size_t d = 0; d < 5; ++d) keep[d][i[d]] = 1;
    any = true;
  });
  if (!any) {
    throw std::runtime_error(
        "the table holds no valid node (no finished, converged DEM point inside the conductivity model's "
        "domain yet)");
  }
  const Box holds_valid = keep;  // the values with at least one valid node
  Box outside = s.empty();       // values the grow phase may try to add back
  if (core != nullptr) restrict_to_core(t.axes, *core, keep, outside);
  if (!s.shrink(keep, [](std::size_t, std::size_t, bool) { return true; })) {
    throw std::runtime_error("the table holds no fully valid sub-grid");
  }
  if (core != nullptr) exchange(s, *core, outside, holds_valid, keep);
  return slice_table(t, keep);
}

}  // namespace chanfrac::campaign
