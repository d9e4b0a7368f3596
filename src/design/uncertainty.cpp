// Parametric bootstrap of the τ band over the table's seed spread (method in uncertainty.hpp).
#include "design/uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace chanfrac::design {

namespace {

using surrogate::Field;
using surrogate::Table;

/// Value at quantile q of sorted samples (linear between order statistics).
double quantile(const std::vector<double>& sorted, double q) {
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= sorted.size()) return sorted.back();
  const double u = pos - static_cast<double>(i);
  return sorted[i] + u * (sorted[i + 1] - sorted[i]);
}

Interval central(std::vector<double> v, double coverage) {
  std::sort(v.begin(), v.end());
  const double tail = 0.5 * (1.0 - coverage);
  return {quantile(v, tail), quantile(v, 1.0 - tail)};
}

bool has_spread(const Table& t) {
  for (const Field f : {Field::porosity, Field::channel_aperture}) {
    const auto& sp = t.spread[static_cast<int>(f)];
    for (std::size_t i = 0; i < sp.size(); ++i) {
      if (t.valid[i] && t.seeds[i] > 1 && sp[i] > 0.0) return true;
    }
  }
  return false;
}

/// Per-seed values of φ and w_f at some valid node with two or more open seeds (schema 3).
bool has_seed_values(const Table& t) {
  const std::size_t ns = t.per_seed.count();
  if (ns < 2) return false;
  const auto& phi = t.per_seed.values[static_cast<int>(Field::porosity)];
  for (std::size_t i = 0; i < t.valid.size(); ++i) {
    if (!t.valid[i]) continue;
    std::size_t open = 0;
    for (std::size_t s = 0; s < ns; ++s) open += std::isfinite(phi[i * ns + s]) ? 1 : 0;
    if (open >= 2) return true;
  }
  return false;
}

/// A replicate's starting copy: the node values only. The per-seed values of the main grid and of the
/// conventional reference go together (a conventional grid keeps nodes × seeds values only while the main
/// grid says how many seeds there are; the surrogate's check rejects one without the other).
Table node_values_only(const Table& base) {
  Table t = base;
  t.per_seed = {};
  if (t.conventional) {
    t.conventional->seed_porosity.clear();
    t.conventional->seed_thickness.clear();
    t.conventional->seed_state.clear();
  }
  return t;
}

/// One replicate by seed resampling: at every valid node the open seeds (finite per-seed φ) drawn with
/// replacement; φ and w_f the means of the same draws.
Table resample_seeds(const Table& base, std::mt19937_64& rng) {
  Table t = node_values_only(base);  // the replicate's surrogate needs only the node values
  const std::size_t ns = base.per_seed.count();
  const auto& phi = base.per_seed.values[static_cast<int>(Field::porosity)];
  const auto& w = base.per_seed.values[static_cast<int>(Field::channel_aperture)];
  std::vector<std::size_t> open;
  for (std::size_t i = 0; i < t.valid.size(); ++i) {
    if (!base.valid[i]) continue;
    open.clear();
    for (std::size_t s = 0; s < ns; ++s)
      if (std::isfinite(phi[i * ns + s]) && std::isfinite(w[i * ns + s])) open.push_back(i * ns + s);
    if (open.size() < 2) continue;
    std::uniform_int_distribution<std::size_t> pick(0, open.size() - 1);
    double sum_phi = 0.0, sum_w = 0.0;
    for (std::size_t k = 0; k < open.size(); ++k) {
      const std::size_t j = open[pick(rng)];
      sum_phi += phi[j];
      sum_w += w[j];
    }
    const auto n = static_cast<double>(open.size());
    t.values[static_cast<int>(Field::porosity)][i] = sum_phi / n;
    t.values[static_cast<int>(Field::channel_aperture)][i] = sum_w / n;
  }
  return t;
}

/// One replicate: φ and w_f redrawn at every valid node from N(mean, s/√n).
Table replicate(const Table& base, std::mt19937_64& rng) {
  Table t = node_values_only(base);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (const Field f : {Field::porosity, Field::channel_aperture}) {
    auto& v = t.values[static_cast<int>(f)];
    const auto& sp = base.spread[static_cast<int>(f)];
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!base.valid[i] || base.seeds[i] < 2 || !(sp[i] > 0.0)) continue;
      v[i] += normal(rng) * sp[i] / std::sqrt(static_cast<double>(base.seeds[i]));
      v[i] = f == Field::porosity ? std::clamp(v[i], 1e-6, 1.0 - 1e-6) : std::max(v[i], 1e-9);
    }
  }
  return t;
}

}  // namespace

Uncertainty seed_uncertainty(const surrogate::Surrogate& s, const Conditions& c, const Options& o,
                             const UncertaintyOptions& u) {
  if (u.replicates < 10) {
    throw std::invalid_argument("uncertainty replicates = " + std::to_string(u.replicates) +
                                " must be >= 10");
  }
  if (!(u.coverage > 0.0 && u.coverage < 1.0)) {
    throw std::invalid_argument("uncertainty coverage = " + std::to_string(u.coverage) +
                                " is outside the allowed range (0, 1)");
  }
  Uncertainty out;
  out.replicates = u.replicates;
  out.coverage = u.coverage;
  const bool by_seed = has_seed_values(s.table());
  out.spread_available = by_seed || has_spread(s.table());
  out.method = by_seed ? uncertainty_seed_method_text : uncertainty_method_text;
  if (!out.spread_available) {
    const Band b = tau_band(s, c, o);
    out.tau_star = {b.tau_star, b.tau_star};
    out.band_lo = {b.band_lo, b.band_lo};
    out.band_hi = {b.band_hi, b.band_hi};
    out.K_star_m3 = {b.K_star_m3, b.K_star_m3};
    return out;
  }
  // Replicates use a coarser search than the design (32 grid points, 60 DIRECT-L evaluations): the
  // local polish still reaches the optimum of each replicate's curve, and the cost falls ~3x.
  Options coarse = o;
  coarse.samples = std::min(o.samples, 32);
  coarse.global_evaluations = std::min(o.global_evaluations, 60);
  coarse.uncertainty.reset();
  std::mt19937_64 rng(u.seed);
  std::vector<double> ts, los, his, Ks;
  for (int k = 0; k < u.replicates; ++k) {
    const surrogate::Surrogate rep(by_seed ? resample_seeds(s.table(), rng) : replicate(s.table(), rng));
    const Band b = tau_band(rep, c, coarse);
    ts.push_back(b.tau_star);
    los.push_back(b.band_lo);
    his.push_back(b.band_hi);
    Ks.push_back(b.K_star_m3);
  }
  out.tau_star = central(std::move(ts), u.coverage);
  out.band_lo = central(std::move(los), u.coverage);
  out.band_hi = central(std::move(his), u.coverage);
  out.K_star_m3 = central(std::move(Ks), u.coverage);
  return out;
}

int decimals_for_width(double width, int fallback) {
  if (!(width > 0.0) || !std::isfinite(width)) return fallback;
  return -static_cast<int>(std::floor(std::log10(width)));
}

}  // namespace chanfrac::design
