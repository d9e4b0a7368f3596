// Periodic half-space operator: kernel tables and the FFTW3 transforms (the only file that includes
// fftw3.h; dem_engine's one non-std dependency, linked PRIVATE).
#include "dem_engine/half_space.hpp"

#include <fftw3.h>

#include <cmath>
#include <complex>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem_engine/require.hpp"

namespace chanfrac::dem {
namespace {

[[noreturn]] void bad(const std::string& field, double value, const std::string& range) {
  detail::reject("half-space", field, value, range);
}

/// FFTW's planner is not thread safe (fftw_execute is): plan creation and destruction share this lock.
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

double sinc(double x) { return x == 0.0 ? 1.0 : std::sin(x) / x; }

/// g(a, b) = a asinh(b/|a|) + b asinh(a/|b|), each term 0 when its factor is 0 (its limit).
double love_g(double a, double b) {
  double g = 0.0;
  if (a != 0.0) g += a * std::asinh(b / std::abs(a));
  if (b != 0.0) g += b * std::asinh(a / std::abs(b));
  return g;
}

/// Integer wave number k ∈ [0, n) folded into (−n/2, n/2].
long fold(long k, long n) {
  k %= n;
  if (k < 0) k += n;
  return k > n / 2 ? k - n : k;
}

}  // namespace

double plane_strain_modulus(double modulus, double poisson) {
  if (!(modulus > 0.0) || !std::isfinite(modulus)) bad("modulus", modulus, "in (0, inf) Pa");
  if (!(poisson >= 0.0) || !(poisson < 0.5)) bad("poisson", poisson, "in [0, 0.5)");
  return modulus / (1.0 - poisson * poisson);
}

double love_square_displacement(double x, double y, double h, double e_star) {
  const double p = 0.5 * h;
  const double s = love_g(x + p, y + p) - love_g(x + p, y - p) - love_g(x - p, y + p) + love_g(x - p, y - p);
  return s / (std::numbers::pi * e_star);
}

struct HalfSpace::Impl {
  HalfSpaceSpec spec;
  double e_star = 0.0;
  std::size_t n = 0, nc = 0;         ///< grid, complex columns n/2 + 1
  std::vector<double> kernel;        ///< K at (k_y ∈ [0, n), k_x ∈ [0, n/2]), index k_y nc + k_x
  std::vector<double> kernel_norm;   ///< K / n² (FFTW's c2r is unnormalised), the factor solve applies
  double* real = nullptr;            ///< n × n FFTW buffer
  fftw_complex* spectrum = nullptr;  ///< n × nc FFTW buffer
  fftw_plan forward = nullptr, backward = nullptr;

  ~Impl() {
    const std::lock_guard<std::mutex> lock(planner_mutex());
    if (forward != nullptr) fftw_destroy_plan(forward);
    if (backward != nullptr) fftw_destroy_plan(backward);
    fftw_free(real);
    fftw_free(spectrum);
  }

  /// Form factors sinc(q h/2) and wave numbers q = 2π (k + m n)/l of the aliases m ∈ [−M, M] of k.
  struct Aliases {
    std::vector<double> s, q;
  };
  [[nodiscard]] Aliases aliases(long k) const {
    Aliases a;
    const double two_pi = 2.0 * std::numbers::pi;
    const auto nd = static_cast<double>(n);
    for (int m = -kAliasOrder; m <= kAliasOrder; ++m) {
      const double t = static_cast<double>(k) / nd + m;  // q h/(2π)
      a.q.push_back(two_pi * t * nd / spec.side);
      a.s.push_back(sinc(std::numbers::pi * t));
    }
    return a;
  }

  /// K at folded integer wave numbers (kx, ky) ≠ (0, 0) [m/Pa].
  [[nodiscard]] double compute_kernel(const Aliases& ax, const Aliases& ay) const {
    if (spec.kernel == HalfSpaceKernel::kSpectralPoint) {
      const std::size_t c = kAliasOrder;  // the m = 0 entries
      return 2.0 / (e_star * std::sqrt(ax.q[c] * ax.q[c] + ay.q[c] * ay.q[c]));
    }
    double sum = 0.0;
    for (std::size_t i = 0; i < ax.q.size(); ++i) {
      double row = 0.0;
      for (std::size_t j = 0; j < ay.q.size(); ++j) {
        row += ay.s[j] / std::sqrt(ax.q[i] * ax.q[i] + ay.q[j] * ay.q[j]);
      }
      sum += ax.s[i] * row;
    }
    return 2.0 * sum / e_star;
  }
};

HalfSpace::HalfSpace(const HalfSpaceSpec& spec) : impl_(std::make_unique<Impl>()) {
  if (!(spec.side > 0.0) || !std::isfinite(spec.side)) bad("side", spec.side, "in (0, inf) m");
  if (spec.grid < 4 || spec.grid > 4096 || spec.grid % 2 != 0) {
    bad("grid", static_cast<double>(spec.grid), "an even number in [4, 4096]");
  }
  Impl& m = *impl_;
  m.spec = spec;
  m.e_star = dem::plane_strain_modulus(spec.modulus, spec.poisson);
  m.n = spec.grid;
  m.nc = m.n / 2 + 1;
  const auto n = static_cast<long>(m.n);
  m.kernel.assign(m.n * m.nc, 0.0);
  std::vector<Impl::Aliases> table;  // per folded wave number |k| ≤ n/2 (K is even in k_x and k_y)
  for (long k = 0; k <= n / 2; ++k) table.push_back(m.aliases(k));
  for (long ky = 0; ky <= n / 2; ++ky) {
    for (long kx = 0; kx < static_cast<long>(m.nc); ++kx) {
      if (kx == 0 && ky == 0) continue;
      const double k =
          m.compute_kernel(table[static_cast<std::size_t>(kx)], table[static_cast<std::size_t>(ky)]);
      m.kernel[static_cast<std::size_t>(ky) * m.nc + static_cast<std::size_t>(kx)] = k;
      if (ky > 0 && ky < n / 2)
        m.kernel[static_cast<std::size_t>(n - ky) * m.nc + static_cast<std::size_t>(kx)] = k;
    }
  }
  // FFTW's c2r is unnormalised: divide by n² once, with the kernel (the same product K · (1/n²) that
  // solve_in_place would otherwise form for every mode at every update).
  const double norm = 1.0 / static_cast<double>(m.n * m.n);
  m.kernel_norm.resize(m.kernel.size());
  for (std::size_t k = 0; k < m.kernel.size(); ++k) m.kernel_norm[k] = m.kernel[k] * norm;
  const std::lock_guard<std::mutex> lock(planner_mutex());
  m.real = fftw_alloc_real(m.n * m.n);
  m.spectrum = fftw_alloc_complex(m.n * m.nc);
  const int ni = static_cast<int>(m.n);
  m.forward = fftw_plan_dft_r2c_2d(ni, ni, m.real, m.spectrum, FFTW_ESTIMATE);
  m.backward = fftw_plan_dft_c2r_2d(ni, ni, m.spectrum, m.real, FFTW_ESTIMATE);
  if (m.forward == nullptr || m.backward == nullptr)
    throw std::runtime_error("half-space: FFTW planning failed");
}

HalfSpace::~HalfSpace() = default;
HalfSpace::HalfSpace(HalfSpace&&) noexcept = default;
HalfSpace& HalfSpace::operator=(HalfSpace&&) noexcept = default;

const HalfSpaceSpec& HalfSpace::spec() const { return impl_->spec; }
std::size_t HalfSpace::grid() const { return impl_->n; }
double HalfSpace::spacing() const { return impl_->spec.side / static_cast<double>(impl_->n); }
double HalfSpace::plane_strain_modulus() const { return impl_->e_star; }

double HalfSpace::kernel(long kx, long ky) const {
  const auto n = static_cast<long>(impl_->n);
  kx = fold(kx, n);
  ky = fold(ky, n);
  if (kx < 0) {  // K is even in each wave number
    kx = -kx;
  }
  if (ky < 0) ky += n;
  return impl_->kernel[static_cast<std::size_t>(ky) * impl_->nc + static_cast<std::size_t>(kx)];
}

std::span<double> HalfSpace::buffer() const { return {impl_->real, impl_->n * impl_->n}; }

void HalfSpace::solve_in_place() const {
  Impl& m = *impl_;
  fftw_execute(m.forward);
  const double* const kn = m.kernel_norm.data();
  for (std::size_t k = 0; k < m.n * m.nc; ++k) {
    m.spectrum[k][0] *= kn[k];
    m.spectrum[k][1] *= kn[k];
  }
  fftw_execute(m.backward);
}

void HalfSpace::displacement(std::span<const double> pressure, std::span<double> u) const {
  Impl& m = *impl_;
  const std::size_t nn = m.n * m.n;
  if (pressure.size() != nn) bad("pressure size", static_cast<double>(pressure.size()), "grid^2");
  if (u.size() != nn) bad("displacement size", static_cast<double>(u.size()), "grid^2");
  for (std::size_t j = 0; j < nn; ++j) m.real[j] = pressure[j];
  solve_in_place();
  for (std::size_t j = 0; j < nn; ++j) u[j] = m.real[j];
}

}  // namespace chanfrac::dem
