#include "dem_engine/vtk.hpp"

#include <fstream>
#include <stdexcept>

namespace chanfrac::dem {
namespace {

std::ofstream open_vtk(const std::string& path, const char* title) {
  std::ofstream out(path);
  if (!out) throw std::invalid_argument("VTK: cannot write '" + path + "'");
  out.precision(9);
  out << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET POLYDATA\n";
  return out;
}

}  // namespace

void write_vtk_particles(const World& world, const std::string& path) {
  const ParticleState& p = world.particles();
  const std::size_t n = p.size();
  std::ofstream out = open_vtk(path, "chanfrac dem particles");
  out << "POINTS " << n << " double\n";
  for (std::size_t i = 0; i < n; ++i) out << p.x[i] << ' ' << p.y[i] << ' ' << p.z[i] << '\n';
  out << "VERTICES " << n << ' ' << 2 * n << '\n';
  for (std::size_t i = 0; i < n; ++i) out << "1 " << i << '\n';
  out << "POINT_DATA " << n << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) out << p.radius[i] << '\n';
  out << "SCALARS material int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) out << p.material[i] << '\n';
  out << "SCALARS flags int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) out << static_cast<int>(p.flags[i]) << '\n';
  out << "VECTORS velocity double\n";
  for (std::size_t i = 0; i < n; ++i) out << p.vx[i] << ' ' << p.vy[i] << ' ' << p.vz[i] << '\n';
  out << "VECTORS spin double\n";
  for (std::size_t i = 0; i < n; ++i) out << p.wx[i] << ' ' << p.wy[i] << ' ' << p.wz[i] << '\n';
  out << "VECTORS displacement double\n";
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = world.displacement(i);
    out << d.x << ' ' << d.y << ' ' << d.z << '\n';
  }
  if (!out) throw std::invalid_argument("VTK: write to '" + path + "' failed");
}

void write_vtk_bonds(const World& world, const std::string& path) {
  const ParticleState& p = world.particles();
  const BondArrays& b = world.bonds();
  const std::size_t m = b.size();
  std::ofstream out = open_vtk(path, "chanfrac dem bonds");
  out << "POINTS " << 2 * m << " double\n";
  for (std::size_t k = 0; k < m; ++k) {
    const Vec3 a = p.position(b.a[k]);
    const Vec3 e = a + world.separation(b.a[k], b.b[k]);
    out << a.x << ' ' << a.y << ' ' << a.z << '\n' << e.x << ' ' << e.y << ' ' << e.z << '\n';
  }
  out << "LINES " << m << ' ' << 3 * m << '\n';
  for (std::size_t k = 0; k < m; ++k) out << "2 " << 2 * k << ' ' << 2 * k + 1 << '\n';
  out << "CELL_DATA " << m << "\nSCALARS state int 1\nLOOKUP_TABLE default\n";
  for (std::size_t k = 0; k < m; ++k) out << static_cast<int>(b.state[k]) << '\n';
  out << "SCALARS normal_force double 1\nLOOKUP_TABLE default\n";
  for (std::size_t k = 0; k < m; ++k) out << b.fn[k] << '\n';
  out << "SCALARS sigma double 1\nLOOKUP_TABLE default\n";
  for (std::size_t k = 0; k < m; ++k) out << bond_peak_stress(b.params[k], b.load(k)).sigma << '\n';
  out << "SCALARS tau double 1\nLOOKUP_TABLE default\n";
  for (std::size_t k = 0; k < m; ++k) out << bond_peak_stress(b.params[k], b.load(k)).tau << '\n';
  if (!out) throw std::invalid_argument("VTK: write to '" + path + "' failed");
}

}  // namespace chanfrac::dem
