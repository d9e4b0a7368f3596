// Cost model of campaign points (cost.hpp).
#include "campaign/cost.hpp"

#include <fmt/format.h>

#include <cassert>
#include <cmath>

namespace chanfrac::campaign {
namespace {

constexpr const char* kUniform = "uniform";  // the layout level of conventional points

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mean_value(const std::map<std::string, double>& m) {
  double s = 0;
  for (const auto& [k, v] : m) s += v;
  return m.empty() ? 0.0 : s / static_cast<double>(m.size());
}

}  // namespace

CostModel::Levels CostModel::levels(const PointSpec& spec) {
  // c and τ as exact hex floats: one level per value of the plan's axis.
  return {spec.mesh, fmt::format("{:a}", spec.concentration_kg_m2), fmt::format("{:a}", spec.tau),
          spec.conventional() ? kUniform : "channel"};
}

double CostModel::log_particles(const PointSpec& spec, const Levels& cell) const {
  const auto hit = log_particles_.find(cell);
  if (hit != log_particles_.end()) return hit->second;
  const double n = particles_ ? particles_(spec) : 1.0;
  const double l = std::isfinite(n) && n > 0 ? std::log(n) : 0.0;
  log_particles_.emplace(cell, l);
  return l;
}

double CostModel::particles(const PointSpec& spec) const {
  return std::exp(log_particles(spec, levels(spec)));
}

void CostModel::add(const PointSpec& spec, double wall_seconds) {
  if (!std::isfinite(wall_seconds) || !(wall_seconds > 0)) return;
  const Levels cell = levels(spec);
  log_particles(spec, cell);  // the cell's N, for the fit
  timings_[cell].push_back(wall_seconds);
  ++samples_;
  fitted_ = false;
}

bool CostModel::mesh_timed(const std::string& mesh) const {
  return std::any_of(timings_.begin(), timings_.end(), [&](const auto& t) { return t.first[0] == mesh; });
}

bool CostModel::conventional_timed() const {
  return std::any_of(timings_.begin(), timings_.end(), [](const auto& t) { return t.first[3] == kUniform; });
}

void CostModel::fit() const {
  log_per_particle_.clear();
  for (auto& t : terms_) t.clear();
  for (const auto& [cell, t] : timings_)
    log_per_particle_[cell] = std::log(median(t)) - log_particles_.at(cell);
  for (const auto& [cell, l] : log_per_particle_)
    for (std::size_t k = 0; k < kAxes; ++k) terms_[k][cell[k]] = 0;
  // One axis at a time: its term = mean over its cells of (log cost per particle − the other terms).
  const auto sweep = [this](std::size_t k) {
    std::map<std::string, std::pair<double, int>> acc;
    for (const auto& [cell, l] : log_per_particle_) {
      double others = 0;
      for (std::size_t j = 0; j < kAxes; ++j)
        if (j != k) others += terms_[j][cell[j]];
      auto& x = acc[cell[k]];
      x.first += l - others;
      x.second += 1;
    }
    double change = 0;
    for (auto& [level, v] : terms_[k]) {
      const double nv = acc[level].first / acc[level].second;
      change = std::max(change, std::abs(nv - v));
      v = nv;
    }
    return change;
  };
  for (int it = 0; it < 500; ++it) {
    double change = 0;
    for (std::size_t k = 0; k < kAxes; ++k) change = std::max(change, sweep(k));
    if (change < 1e-12) break;  // not reached in 500 sweeps: the terms are still a usable estimate
  }
  for (std::size_t k = 0; k < kAxes; ++k) mean_[k] = mean_value(terms_[k]);
  fitted_ = true;
}

double CostModel::predict(const PointSpec& spec) const {
  if (samples_ == 0) return -1.0;
  if (!fitted_) fit();
  const Levels cell = levels(spec);
  if (const auto c = timings_.find(cell); c != timings_.end()) return median(c->second);
  double l = log_particles(spec, cell);
  for (std::size_t k = 0; k < kAxes; ++k) {
    const auto t = terms_[k].find(cell[k]);
    l += t != terms_[k].end() ? t->second : mean_[k];
  }
  return std::exp(l);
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
