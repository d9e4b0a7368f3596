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

void write_vtk_faces(const FractureFaces& faces, const std::string& path) {
  const RockFace* both[2] = {&faces.bottom(), &faces.top()};
  const std::size_t n = faces.bottom().grid(), m = n + 1, per = m * m;
  std::ofstream out = open_vtk(path, "chanfrac dem fracture faces");
  out << "POINTS " << 2 * per << " double\n";
  for (const RockFace* f : both) {
    for (std::size_t iy = 0; iy < m; ++iy) {
      for (std::size_t ix = 0; ix < m; ++ix) {
        // Node n is node 0 of the next periodic image: shifted by one cell side.
        const Vec3 q = f->node_position(ix % n, iy % n);
        const double sx = ix == n ? f->spec().side : 0.0, sy = iy == n ? f->spec().side : 0.0;
        out << q.x + sx << ' ' << q.y + sy << ' ' << q.z << '\n';
      }
    }
  }
  const std::size_t quads = 2 * n * n;
  out << "POLYGONS " << quads << ' ' << 5 * quads << '\n';
  for (std::size_t k = 0; k < 2; ++k) {
    for (std::size_t iy = 0; iy < n; ++iy) {
      for (std::size_t ix = 0; ix < n; ++ix) {
        const std::size_t a = k * per + iy * m + ix;
        out << "4 " << a << ' ' << a + 1 << ' ' << a + m + 1 << ' ' << a + m << '\n';
      }
    }
  }
  const auto field = [&](const char* name, auto&& value) {
    out << "SCALARS " << name << " double 1\nLOOKUP_TABLE default\n";
    for (std::size_t k = 0; k < 2; ++k) {
      for (std::size_t iy = 0; iy < m; ++iy) {
        for (std::size_t ix = 0; ix < m; ++ix) out << value(*both[k], k, (iy % n) * n + ix % n) << '\n';
      }
    }
  };
  out << "POINT_DATA " << 2 * per << '\n';
  field("displacement", [](const RockFace& f, std::size_t, std::size_t j) { return f.displacement()[j]; });
  field("pressure", [](const RockFace& f, std::size_t, std::size_t j) { return f.pressure()[j]; });
  field("face", [](const RockFace&, std::size_t k, std::size_t) { return static_cast<double>(k); });
  if (!out) throw std::invalid_argument("VTK: write to '" + path + "' failed");
}

}  // namespace chanfrac::dem
