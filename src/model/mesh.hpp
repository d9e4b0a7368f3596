#pragma once
// The proppant mesh catalogue (DESIGN.md §3): the one home of the mesh labels and their sizes, read by the
// analytical model, the well reader, the campaign plan, the pillar command and the report.
//
// Sizes follow the sieve standard (API RP 19C / ISO 13503-2): a 20/40 proppant passes the 20-mesh sieve
// and stays on the 40-mesh, so its grain diameters lie between the two openings:
//   20/40: 0.42–0.84 mm (d_ave 0.63 mm),  30/50: 0.30–0.60 mm (0.45),  40/70: 0.212–0.42 mm (0.316).
// d_ave = (d_min + d_max)/2, the "average diameter of proppants" of Eq. 6. The analytical model always
// uses this sieve d_ave, whatever grain size the DEM used (design/design.hpp, analytic_d_ave_m).
//
// The DEM grain size is a separate choice, the GrainSize reading of the paper's Table 2, which lists
// 0.21–0.42, 0.3–0.6 and 0.42–0.84 mm under "Particle radius (D/2)":
//   paper-radius:   the Table 2 numbers are radii, grain diameters are twice them (the first table's
//                   reading: 40/70 grains 0.42–0.84 mm, i.e. twice the sieve size);
//   sieve-diameter: grain diameters are the sieve diameters above.
// A table records its reading in the root attribute `grain_size`; a table without it (every table made
// before the attribute existed) was made by the paper-radius reading (surrogate/table_io.hpp).
#include <span>
#include <string>
#include <string_view>

namespace chanfrac::model {

/// How the DEM reads the paper's Table 2 grain sizes (DESIGN.md §3, §10).
enum class GrainSize { paper_radius, sieve_diameter };

/// "paper-radius" / "sieve-diameter".
std::string_view grain_size_name(GrainSize g);

/// The reading named `name`; throws std::invalid_argument naming the value and the allowed names.
GrainSize grain_size_from_name(std::string_view name);

/// "paper-radius, sieve-diameter" (for messages and help texts).
std::string grain_size_names();

/// One proppant size class.
struct ProppantMesh {
  std::string_view label;  ///< "40/70", "30/50", "20/40"
  double sieve_min_mm;     ///< opening of the finer sieve (grains stay on it)
  double sieve_max_mm;     ///< opening of the coarser sieve (grains pass it)
  double table2_min_mm;    ///< the paper's Table 2 numbers ("Particle radius (D/2)")
  double table2_max_mm;

  double d_min_m() const { return sieve_min_mm * 1e-3; }  ///< sieve diameter range [m]
  double d_max_m() const { return sieve_max_mm * 1e-3; }
  double d_ave_m() const { return 0.5 * (d_min_m() + d_max_m()); }  ///< sieve d_ave [m] (Eq. 6)
};

/// DEM grain diameter range [m] of a mesh under a reading.
struct GrainDiameters {
  double d_min_m;
  double d_max_m;
};
GrainDiameters dem_grain_diameters(const ProppantMesh& m, GrainSize g);

/// The catalogue, finest first.
std::span<const ProppantMesh> proppant_meshes();

/// The known labels, finest first, as "40/70, 30/50, 20/40".
std::string proppant_mesh_labels();

/// The mesh with this label; throws std::invalid_argument naming the label and the known labels.
const ProppantMesh& proppant_mesh(std::string_view label);

/// True if the label is in the catalogue.
bool is_proppant_mesh(std::string_view label);

/// Sieve d_ave [m] of a mesh label (proppant_mesh(label).d_ave_m()).
double d_ave_m(std::string_view label);

}  // namespace chanfrac::model
