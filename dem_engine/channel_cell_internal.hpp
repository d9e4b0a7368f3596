// Internal to dem_engine: the channel cell's shared parts (scenario_channel_cell.cpp runs the stages,
// channel_cell_build.cpp builds the plates, channel_cell_measure.cpp measures). Geometry and
// measurements are documented in scenario_channel_cell.hpp.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem_engine/rock_face.hpp"
#include "dem_engine/scenario_channel_cell.hpp"
#include "dem_engine/world.hpp"

namespace chanfrac::dem::channel_cell {

inline constexpr std::uint16_t kRock = 0;
inline constexpr std::uint16_t kProppant = 1;

/// Everything the stages need to measure the cell.
struct Cell {
  double l = 0.0;        ///< cell side
  double a = 0.0;        ///< lattice constant
  double r = 0.0;        ///< pillar radius (mould); a uniform layer: l/2, the measurement footprint
  double h0 = 0.0;       ///< faces apart before loading: the pillar height, or the uniform layer's
  bool uniform = false;  ///< a uniform layer (CellLayout::kUniform), not a pillar
  std::size_t top_wall = 0, bottom_wall = 0;
  std::size_t proppant_first = 0, proppant_count = 0;
  std::vector<std::size_t> top_surface, bottom_surface;  ///< tracked plate faces
  std::size_t top_plate_first = 0, top_plate_count = 0;
  std::vector<std::size_t> top_back;  ///< PlateBacking::kPressure: the top plate's loaded back layer
  double requested_sphere_radius = 0.0;
  const FractureFaces* faces = nullptr;  ///< half-space rock (then no plates, walls or surfaces)

  /// Top / bottom platen stress over l² (half-space: the faces' normal force; pressure backing: the
  /// applied force on the top back layer), compression positive.
  [[nodiscard]] double top_stress(const World& w) const {
    if (faces != nullptr) return faces->top().totals().force / (l * l);
    if (!top_back.empty()) {
      double f = 0.0;
      for (std::size_t i : top_back) f -= w.particles().ext_fz[i];
      return f / (l * l);
    }
    return w.wall_state(top_wall).stress;
  }
  [[nodiscard]] double bottom_stress(const World& w) const {
    return faces != nullptr ? faces->bottom().totals().force / (l * l) : w.wall_state(bottom_wall).stress;
  }

  [[nodiscard]] double wrap(double v) const { return v - l * std::round(v / l); }
  [[nodiscard]] bool is_proppant(std::size_t i) const {
    return i >= proppant_first && i < proppant_first + proppant_count;
  }
};

/// The faces of the two plates meet over the pillar footprint (measure()).
class PlatesTouch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws std::invalid_argument "channel cell: <field> = <value> must be <range>".
[[noreturn]] void bad(const std::string& field, double value, const std::string& range);

/// Adds one plate (a bonded BCC slab of L layers) with its back layer glued to `wall` and its face
/// (the layer towards the pillar) tracked. `face_up`: the face is the top layer (bottom plate). The top
/// plate under PlateBacking::kPressure keeps its back layer free and lists it in c.top_back.
void add_plate(World& world, const ChannelCellSpec& spec, Cell& c, double z_lo, double z_hi, bool face_up,
               std::size_t wall);

/// Cell side rounded to whole rock lattice constants (bcc_periodic_extent of `nominal_side`), raised by
/// whole lattice constants until l ≥ 2r [m].
double lattice_cell_side(double nominal_side, double pillar_radius, double rock_radius);

/// Rock radius fitted to a nominal cell side: R = l √3 / (4 n), n = max(2, round(l / a(rock_radius))) [m].
double fitted_rock_radius(double nominal_side, double rock_radius);

/// All per-stage measurements except the loading bookkeeping (stress, steps, convergence). Throws
/// PlatesTouch when the faces meet over the pillar.
void measure(const World& world, const Cell& c, ChannelCellStage& s);

}  // namespace chanfrac::dem::channel_cell
