// The proppant mesh catalogue (see mesh.hpp).
#include "model/mesh.hpp"

#include <array>
#include <stdexcept>
#include <utility>

namespace chanfrac::model {

namespace {

// Sieve openings [mm] (API RP 19C / ISO 13503-2; DESIGN.md §3) and the paper's Table 2 numbers [mm].
constexpr std::array<ProppantMesh, 3> meshes{{
    {"40/70", 0.212, 0.42, 0.21, 0.42},
    {"30/50", 0.30, 0.60, 0.30, 0.60},
    {"20/40", 0.42, 0.84, 0.42, 0.84},
}};

constexpr std::array<std::pair<GrainSize, std::string_view>, 2> grain_names{{
    {GrainSize::paper_radius, "paper-radius"},
    {GrainSize::sieve_diameter, "sieve-diameter"},
}};

}  // namespace

std::string_view grain_size_name(GrainSize g) {
  for (const auto& [value, name] : grain_names) {
    if (value == g) return name;
  }
  throw std::invalid_argument("grain size reading out of range");
}

std::string grain_size_names() {
  std::string out;
  for (const auto& [value, name] : grain_names) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

GrainSize grain_size_from_name(std::string_view name) {
  for (const auto& [value, n] : grain_names) {
    if (n == name) return value;
  }
  throw std::invalid_argument("grain size \"" + std::string(name) + "\" is not one of the readings (" +
                              grain_size_names() + ")");
}

GrainDiameters dem_grain_diameters(const ProppantMesh& m, GrainSize g) {
  // paper-radius: written as the campaign plans always computed it (value_mm × (2 × 1e-3)), so the
  // diameters, and with them the stored points' spec hashes, are bit-identical.
  if (g == GrainSize::paper_radius) return {m.table2_min_mm * (2.0 * 1e-3), m.table2_max_mm * (2.0 * 1e-3)};
  return {m.sieve_min_mm * (1.0 * 1e-3), m.sieve_max_mm * (1.0 * 1e-3)};
}

std::span<const ProppantMesh> proppant_meshes() { return meshes; }

std::string proppant_mesh_labels() {
  std::string known;
  for (const ProppantMesh& m : meshes) known += (known.empty() ? "" : ", ") + std::string(m.label);
  return known;
}

bool is_proppant_mesh(std::string_view label) {
  for (const ProppantMesh& m : meshes) {
    if (m.label == label) return true;
  }
  return false;
}

const ProppantMesh& proppant_mesh(std::string_view label) {
  for (const ProppantMesh& m : meshes) {
    if (m.label == label) return m;
  }
  throw std::invalid_argument("proppant mesh \"" + std::string(label) +
                              "\" is not one of the known meshes (" + proppant_mesh_labels() + ")");
}

double d_ave_m(std::string_view label) { return proppant_mesh(label).d_ave_m(); }

}  // namespace chanfrac::model
