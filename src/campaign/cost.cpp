// Cost model of campaign points (cost.hpp).
#include "campaign/cost.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <type_traits>

namespace chanfrac::campaign {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

template <class Map>
double mean_value(const Map& m) {
  double s = 0;
  for (const auto& [k, v] : m) s += v;
  return m.empty() ? 0.0 : s / static_cast<double>(m.size());
}

}  // namespace

void CostModel::add(const PointSpec& spec, double wall_seconds) {
  if (!std::isfinite(wall_seconds) || !(wall_seconds > 0)) return;
  timings_[{spec.mesh, spec.concentration_kg_m2, spec.tau}].push_back(wall_seconds);
  ++samples_;
  fitted_ = false;
}

void CostModel::fit() const {
  log_median_.clear();
  a_mesh_.clear();
  g_conc_.clear();
  b_tau_.clear();
  for (const auto& [cell, t] : timings_) log_median_[cell] = std::log(median(t));
  for (const auto& [cell, l] : log_median_) {
    a_mesh_[std::get<0>(cell)] = 0;
    g_conc_[std::get<1>(cell)] = 0;
    b_tau_[std::get<2>(cell)] = 0;
  }
  // One axis at a time: its term = mean over its cells of (log median − the other two terms).
  const auto sweep = [this](auto& terms, auto key, auto others) {
    using Key = typename std::decay_t<decltype(terms)>::key_type;
    std::map<Key, std::pair<double, int>> acc;
    for (const auto& [cell, l] : log_median_) {
      auto& x = acc[key(cell)];
      x.first += l - others(cell);
      x.second += 1;
    }
    double change = 0;
    for (auto& [k, v] : terms) {
      const double nv = acc[k].first / acc[k].second;
      change = std::max(change, std::abs(nv - v));
      v = nv;
    }
    return change;
  };
  for (int it = 0; it < 500; ++it) {
    double change = sweep(
        a_mesh_, [](const Cell& c) { return std::get<0>(c); },
        [this](const Cell& c) { return g_conc_[std::get<1>(c)] + b_tau_[std::get<2>(c)]; });
    change = std::max(
        change, sweep(
                    g_conc_, [](const Cell& c) { return std::get<1>(c); },
                    [this](const Cell& c) { return a_mesh_[std::get<0>(c)] + b_tau_[std::get<2>(c)]; }));
    change = std::max(
        change, sweep(
                    b_tau_, [](const Cell& c) { return std::get<2>(c); },
                    [this](const Cell& c) { return a_mesh_[std::get<0>(c)] + g_conc_[std::get<1>(c)]; }));
    if (change < 1e-12) break;  // not reached in 500 sweeps: the terms are still a usable estimate
  }
  a_mean_ = mean_value(a_mesh_);
  g_mean_ = mean_value(g_conc_);
  b_mean_ = mean_value(b_tau_);
  fitted_ = true;
}

double CostModel::predict(const PointSpec& spec) const {
  if (samples_ == 0) return -1.0;
  if (!fitted_) fit();
  if (const auto c = log_median_.find({spec.mesh, spec.concentration_kg_m2, spec.tau});
      c != log_median_.end()) {
    return std::exp(c->second);
  }
  const auto a = a_mesh_.find(spec.mesh);
  const auto g = g_conc_.find(spec.concentration_kg_m2);
  const auto b = b_tau_.find(spec.tau);
  return std::exp((a != a_mesh_.end() ? a->second : a_mean_) + (g != g_conc_.end() ? g->second : g_mean_) +
                  (b != b_tau_.end() ? b->second : b_mean_));
}

double estimate_seconds_left(const CostModel& model, const std::vector<const PointSpec*>& remaining,
                             const std::vector<double>& elapsed, unsigned workers) {
  if (model.samples() == 0) return -1.0;
  if (remaining.empty()) return 0.0;
  assert(elapsed.empty() || elapsed.size() == remaining.size());
  double sum = 0, longest = 0;
  for (std::size_t i = 0; i < remaining.size(); ++i) {
    const double ran = elapsed.empty() ? 0.0 : elapsed[i];
    const double left = std::max(model.predict(*remaining[i]) - ran, 0.0);
    sum += left;
    longest = std::max(longest, left);
  }
  return makespan_seconds(sum, longest, workers);
}

}  // namespace chanfrac::campaign
