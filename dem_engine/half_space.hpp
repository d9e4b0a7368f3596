// Periodic elastic half-space in Fourier space: the normal surface displacement of a linear elastic
// half-space z < 0 under a normal surface pressure that is periodic over a square cell of side l
// (Stanley & Kato 1997, J. Tribol. 119; Johnson, Contact Mechanics, §3; DESIGN.md §10).
//
// Continuum law, for every wave vector q = 2π (k_x, k_y)/l ≠ 0 of the cell:
//   û(q) = 2 p̂(q) / (E* |q|),   E* = E / (1 − ν²)   (plane-strain modulus),
// u positive into the half-space (a pressure pushes the surface in). The q = 0 mode is the mean
// position of the surface; it is not a property of the half-space (a uniform pressure on an infinite
// half-space has no finite displacement) and is set by the caller, so displacement() returns a field
// of zero mean over the grid.
//
// Discretisation: an n × n grid of square elements of side h = l/n; element j carries a uniform
// pressure p_j and the displacement is taken at its centre x_j. Two kernels:
//   - kLoveElement (default): the exact influence coefficients of uniformly loaded squares (Love 1929,
//     love_square_displacement) summed over all periodic images, applied through the FFT. In Fourier
//     space the piecewise-constant pressure has p̂(q) = S(q) P_k / n² with the element form factor
//     S(q) = sinc(q_x h/2) sinc(q_y h/2) and P_k the discrete Fourier transform of p_j; sampling u at
//     the centres folds every q_k + G_m (G_m = 2π m/h) onto q_k, so the discrete kernel is
//       K_k = Σ_m 2 S(q_k + G_m) / (E* |q_k + G_m|),
//     summed here over |m_x|, |m_y| ≤ kAliasOrder (the terms alternate in sign along each axis; the
//     truncated sum reproduces the real-space Love coefficients to < 1e-4 of the self-coefficient, a
//     test checks it). A smooth pressure p0 cos(qx) sampled on the elements then gives its
//     displacement with an O((qh)²) error (the elements flatten the cosine).
//   - kSpectralPoint: K_k = 2/(E* |q_k|) on the folded wave vectors |k| ≤ n/2 (the sampled continuum
//     kernel, ContactMechanics' periodic FFT half-space); exact to round-off for any grid-resolved
//     sinusoid, but it treats p_j as samples of a band-limited field, not as element loads.
// FFTs go through FFTW3 (real-to-complex, plans made once per operator with FFTW_ESTIMATE so the
// result does not depend on timing); the only file that includes fftw3.h is half_space.cpp.
#pragma once

#include <cstddef>
#include <memory>
#include <span>

namespace chanfrac::dem {

/// Which discrete influence kernel a HalfSpace applies (see the file comment).
enum class HalfSpaceKernel { kLoveElement, kSpectralPoint };

/// A periodic half-space grid. SI.
struct HalfSpaceSpec {
  double side = 0.0;      ///< l, the period in x and y [m]
  std::size_t grid = 64;  ///< n elements per side, even, ≥ 4 [-]
  double modulus = 0.0;   ///< Young's modulus E [Pa]
  double poisson = 0.25;  ///< Poisson ratio ν, in [0, 0.5) [-]
  HalfSpaceKernel kernel = HalfSpaceKernel::kLoveElement;
};

/// Plane-strain modulus E* = E / (1 − ν²) [Pa].
double plane_strain_modulus(double modulus, double poisson);

/// Love (1929): normal displacement at (x, y) of the surface of a half-space of plane-strain modulus
/// E* under a unit pressure on the square |x'|, |y'| ≤ h/2 (Johnson, Contact Mechanics, Eq. 3.25):
///   u = (1/(π E*)) Σ± g(x ± h/2, y ± h/2) with alternating signs, g(a, b) = a asinh(b/|a|) + b asinh(a/|b|)
/// [m per Pa]. Centre value 4 h ln(1 + √2)/(π E*); far field h²/(π E* r) (Boussinesq point load).
double love_square_displacement(double x, double y, double h, double plane_strain_modulus);

/// Truncation |m_x|, |m_y| ≤ kAliasOrder of the alias sum of the kLoveElement kernel.
inline constexpr int kAliasOrder = 24;

/// The pressure → displacement operator of one periodic grid. Element (i_x, i_y) is stored at
/// index i_y · n + i_x; its centre is at (i_x h, i_y h) relative to element 0 (the operator does not
/// fix an origin). Not copyable (it owns FFTW plans); movable. Thread safety: distinct objects may be
/// used from distinct threads; construction serialises on FFTW's planner.
class HalfSpace {
 public:
  /// Throws std::invalid_argument naming the field, the value and the allowed range.
  explicit HalfSpace(const HalfSpaceSpec& spec);
  ~HalfSpace();
  HalfSpace(HalfSpace&&) noexcept;
  HalfSpace& operator=(HalfSpace&&) noexcept;
  HalfSpace(const HalfSpace&) = delete;
  HalfSpace& operator=(const HalfSpace&) = delete;

  [[nodiscard]] const HalfSpaceSpec& spec() const;
  [[nodiscard]] std::size_t grid() const;
  [[nodiscard]] double spacing() const;               ///< h = l/n [m]
  [[nodiscard]] double plane_strain_modulus() const;  ///< E* [Pa]
  /// Discrete kernel K at integer wave numbers (k_x, k_y), folded into (−n/2, n/2] [m/Pa]; 0 at (0, 0).
  [[nodiscard]] double kernel(long kx, long ky) const;

  /// Displacement u_j (zero mean) at the element centres from element pressures p_j [Pa];
  /// both spans have n² entries. Throws std::invalid_argument on a size mismatch.
  void displacement(std::span<const double> pressure, std::span<double> u) const;

  /// The same operator in place on the operator's own n² buffer (no copies in and out, for the face
  /// update of every few steps): write the pressures into buffer(), call solve_in_place(), read the
  /// displacements from buffer(). displacement() is this with the two copies; the results are the same
  /// bits. The buffer belongs to the operator (one caller at a time).
  [[nodiscard]] std::span<double> buffer() const;
  void solve_in_place() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace chanfrac::dem
