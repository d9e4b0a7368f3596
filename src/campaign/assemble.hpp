#pragma once
// Assembly of the response table from the store (DESIGN.md §6, §8).
//
// Axes: meshes, concentrations, moduli and stages from the plan; the τ axis holds the points' actual
// cell τ (tau_actual), which must agree, within 1e-9 relative, among all finished points with the same
// nominal τ (otherwise std::runtime_error; a τ with no finished point keeps its nominal value). Every
// recorded stage's stress must equal the plan's σ_k within 1e-9 relative.
// Node (mesh, c, E, τ, σ_k), by the node-state rule (node_state.hpp, docs/formats.md "Node states"):
// open (valid 1) when every planned seed finished, none is unsettled and open seeds are at least as many
// as closed ones: every field is the mean over the open seeds, spread their sample standard deviation
// (n − 1; 0 for one seed), seeds their number, and all of them finite (else a hole); closed (closed 1,
// valid 0, NaN fields, seeds 0) when more seeds are closed than open; else a hole (valid 0), keeping the
// mean over the seeds that recorded stage k for inspection (NaN where none did). Per seed (schema 3,
// Table::per_seed): each seed's values where it is open (NaN elsewhere) and its state.
// The [conventional] points fill Table::conventional the same way, on the plan's conventional τ axis
// (a uniform layer's τ only sets its mass c τ/(1 + τ)). Provenance: chanfrac version and git commit, UTC
// time, plan text, rock model, geometry.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "campaign/plan.hpp"
#include "campaign/store.hpp"
#include "surrogate/table.hpp"

namespace chanfrac::campaign {

struct Assembly {
  surrogate::Table table;
  std::size_t points_ok = 0, points_failed = 0, points_missing = 0;  ///< missing includes torn/foreign
  std::vector<std::string> failed_keys;
  std::vector<std::string> missing_keys;  ///< no point file at all
  /// Point files that exist but are torn (corrupt) or foreign (another spec): the problem text per file.
  /// Counted in points_missing; `campaign run` recomputes them.
  std::vector<std::string> unreadable;
  std::size_t valid_nodes = 0, nodes = 0;
  std::size_t closed_nodes = 0;  ///< nodes whose fracture closed (node_state.hpp): answers, K = 0
  /// The conventional reference grid (plan section [conventional]; 0 without one).
  std::size_t conventional_nodes = 0, conventional_valid_nodes = 0, conventional_closed_nodes = 0;
  /// Finished points whose rock plates lost bonds (a quality signal, not a validity rule: at small τ the
  /// pillar stress can break the rock physically), with the largest cumulative count and where it first
  /// happened. Points of store format 1 did not record it and are counted in rock_failures_unknown.
  struct RockFailure {
    std::string key;
    double first_stress_Pa = 0;  ///< first stage with a rock bond failure
    double count = 0;            ///< tensile + shear at the last stage
  };
  std::vector<RockFailure> rock_failures;
  std::size_t rock_failures_unknown = 0;
  /// Finished points whose record ends before the plan's last stage: the channel cell stops loading
  /// when the plate faces meet over a crushed pillar (its only early stop;
  /// dem::ChannelCellResult::closed_at_stress), at the stage after the last one recorded. Their nodes
  /// from closed_at_Pa up are invalid because the fracture is closed there (no pillar slab, no
  /// porosity), not because data is missing.
  struct Closure {
    std::string key;
    std::string mesh;
    double concentration_kg_m2 = 0, tau = 0;  ///< nominal τ
    double closed_at_Pa = 0;                  ///< the first stage not recorded
  };
  std::vector<Closure> closures;
  /// Finished points with a recorded stage outside the conductivity model's domain (model::evaluate):
  /// finite porosity not in (0, 1) or finite channel aperture not > 0 (NaN stages are invalid too, by the
  /// finiteness rule, but not listed here). Crushed pillars of the soft proppant (E_c ≈ 85 MPa) at small τ
  /// (0.03 and 0.1; once at 0.3 and 60 MPa) overlap until the measurement spheres are solid and record
  /// φ = 0, for one to six stages before the plates meet; where the plates already overlap, w_f < 0.
  /// Such a stage is data, not a fault, but a node with any seed outside the domain is invalid: averaged
  /// with a porous seed, the 0 would bias the node's mean (which alone would pass the model's check).
  /// φ = 0 here is a saturated measurement of overlapping soft grains, not an impermeable pillar, so it
  /// is not read as k_p = 0.
  struct OutsideModel {
    std::string key;
    std::string mesh;
    double concentration_kg_m2 = 0, tau = 0;      ///< nominal τ
    double first_stress_Pa = 0;                   ///< the first recorded stage outside the domain
    double porosity = 0, channel_aperture_m = 0;  ///< recorded there
    std::size_t stages = 0;                       ///< recorded stages outside the domain
  };
  std::vector<OutsideModel> outside_model;
  /// With plan.trim_table: what assemble_and_write wrote to plan.output (shape and dropped values).
  std::string trimmed;
  /// With plan.output_per_mesh: per mesh of the plan, the file and its shape, or why it was not written.
  struct PerMesh {
    std::string mesh;
    std::filesystem::path file;
    bool written = false;
    std::string shape;  ///< as `trimmed`, or the reason it was not written
  };
  std::vector<PerMesh> per_mesh;
};

/// Build the table from whatever the store holds (missing and failed points leave invalid nodes).
Assembly assemble(const Plan& plan, const Store& store);

/// The table restricted to a sub-grid without holes (every node valid or closed, so a surrogate on it never
/// meets a hole; closed nodes are answers, K = 0): starting from the axis values that hold a valid node, the
/// value (on any axis) whose slice has the largest share of holes is dropped until none is left (ties:
/// interior values first, so axis ranges survive; then σ, τ, E, c, mesh). Greedy, so not always the
/// largest such box. Throws std::runtime_error if no node is valid. The provenance plan text gets a trailing
/// TOML comment listing the dropped values. The per-seed values and the conventional grid (on the kept
/// mesh, c, E and σ values, all its τ, holes included) are sliced with it.
/// With a `core` (assemble_and_write passes the plan's first [[priority]] group, the points run first):
/// the box starts from the core's axis values, is shrunk as above, then every other axis value that
/// keeps the box free of holes is added back. So the table always covers what the campaign ran first
/// (data/plans/default.toml: the Shengli wells' 30/50, 8 kg/m2, E 32-40 GPa) instead of whichever slice
/// has the most nodes. Then exchanges: a value outside the box comes in if dropping edge values and
/// growing again yields more nodes; repeated until none does. Only edge values are dropped (no new gap
/// inside an axis), never the core's values on the axes the core lists, and on the other axes (σ
/// always) only the two end values the box had before the exchanges: at most σ_min and σ_max are traded,
/// so the stress range the core was run over survives (the default table trades σ 60 MPa, where a few
/// τ 0.3 points closed or did not converge, for a whole concentration; A11-X6 at 56 MPa stays inside).
/// Last, every value holding a valid node that keeps the box free of holes is added back.
surrogate::Table trim_to_valid(const surrogate::Table& t, const Plan::Priority* core = nullptr);

/// assemble() and write the table to plan.output (atomically, via surrogate::write_table): the full
/// plan grid with its mask, or, with plan.trim_table, trim_to_valid(table, first [[priority]]) of it (full
/// grid then also to plan.output_grid if set). With plan.output_per_mesh, whenever plan.output is written,
/// also per mesh m that plan.output lacks: trim_to_valid with the first [[priority]] restricted to m as the
/// core (or, if that finds no fully valid box, with m alone), so the table holds m and other meshes join only
/// if the box stays fully valid; written to plan.per_mesh_file(m). A mesh plan.output holds, or with no valid
/// node, gets no file (an older file of that name is removed, never left stale); Assembly::per_mesh says
/// which and why. `chanfrac design` names the file for a well whose mesh its table lacks.
Assembly assemble_and_write(const Plan& plan, const Store& store);

/// "[nm, nc, ne, nt, ns] = N nodes: mesh ...; c ... kg/m^2; E ... GPa; tau ...; sigma a-b MPa".
std::string shape_text(const surrogate::Axes& x);

}  // namespace chanfrac::campaign
