// Cost model of campaign points (cost.hpp).
#include "campaign/cost.hpp"

#include <algorithm>
#include <cmath>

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
  timings_[{spec.mesh, spec.tau}].push_back(wall_seconds);
  ++samples_;
  fitted_ = false;
}

void CostModel::fit() const {
  log_median_.clear();
  a_mesh_.clear();
  b_tau_.clear();
  for (const auto& [cell, t] : timings_) log_median_[cell] = std::log(median(t));
  // log t_mτ = a_m + b_τ by alternating means over the timed cells (a Gauss–Seidel solution of the
  // least-squares normal equations; it converges for any connected set of cells, and the split of a
  // constant between a and b does not change a prediction).
  for (const auto& [cell, l] : log_median_) {
    a_mesh_[cell.first] = 0;
    b_tau_[cell.second] = 0;
  }
  for (int it = 0; it < 200; ++it) {
    std::map<std::string, std::pair<double, int>> sa;
    for (const auto& [cell, l] : log_median_) {
      auto& s = sa[cell.first];
      s.first += l - b_tau_[cell.second];
      s.second += 1;
    }
    for (auto& [m, a] : a_mesh_) a = sa[m].first / sa[m].second;
    std::map<double, std::pair<double, int>> sb;
    for (const auto& [cell, l] : log_median_) {
      auto& s = sb[cell.second];
      s.first += l - a_mesh_[cell.first];
      s.second += 1;
    }
    double change = 0;
    for (auto& [t, b] : b_tau_) {
      const double nb = sb[t].first / sb[t].second;
      change = std::max(change, std::abs(nb - b));
      b = nb;
    }
    if (change < 1e-12) break;
  }
  a_mean_ = mean_value(a_mesh_);
  b_mean_ = mean_value(b_tau_);
  fitted_ = true;
}

double CostModel::predict(const PointSpec& spec) const {
  if (samples_ == 0) return -1.0;
  if (!fitted_) fit();
  if (const auto c = log_median_.find({spec.mesh, spec.tau}); c != log_median_.end()) {
    return std::exp(c->second);
  }
  const auto a = a_mesh_.find(spec.mesh);
  const auto b = b_tau_.find(spec.tau);
  return std::exp((a != a_mesh_.end() ? a->second : a_mean_) + (b != b_tau_.end() ? b->second : b_mean_));
}

double estimate_seconds_left(const CostModel& model, const std::vector<const PointSpec*>& remaining,
                             const std::vector<double>& elapsed, unsigned workers) {
  if (model.samples() == 0) return -1.0;
  if (remaining.empty()) return 0.0;
  double sum = 0, longest = 0;
  for (std::size_t i = 0; i < remaining.size(); ++i) {
    const double ran = elapsed.empty() ? 0.0 : elapsed[i];
    // A point that has run longer than predicted is assumed to be nearly done, not done.
    const double left = std::max(model.predict(*remaining[i]) - ran, 0.0);
    sum += left;
    longest = std::max(longest, left);
  }
  return std::max(sum / static_cast<double>(std::max(workers, 1U)), longest);
}

}  // namespace chanfrac::campaign
