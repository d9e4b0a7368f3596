// Internal state of World (not part of the public API; included only by dem_engine sources).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "dem_engine/contact_law.hpp"
#include "dem_engine/pair_geometry.hpp"
#include "dem_engine/world.hpp"

namespace chanfrac::dem {

/// pair_bond entry of a pair without a fused bond.
inline constexpr std::uint32_t kNoBond = 0xFFFFFFFFU;
/// Bits of World::Impl::touch: the pair's contact carried a force / its fused bond did.
inline constexpr std::uint8_t kTouchContact = 1, kTouchBond = 2;

/// Per-pair hot data of the half neighbour list (80 bytes with the history).
struct PairSlot {
  std::uint32_t i = 0, j = 0;  ///< i < j
  std::uint32_t code = 13;     ///< periodic image code of j seen from i: (ox+1) + 3(oy+1) + 9(oz+1)
  ContactModel model = ContactModel::kLinear;
  ContactCoefficients c{};  ///< make_contact at the last build
  Vec3 h{};                 ///< shear history on j (linear: spring force [N]; Hertz–Mindlin: ξ [m])
};

/// Per-pair (or per-bond) output of the force kernel: force on j, torque on i and on j.
struct PairOut {
  double f[3];
  double ti[3];
  double tj[3];
};

/// One wall–particle entry of the wall contact list.
struct WallSlot {
  std::uint32_t wall = 0, particle = 0;
  Vec3 h{};                             ///< shear history on the particle (as PairSlot::h)
  double fx = 0.0, fy = 0.0, fz = 0.0;  ///< total force on the particle, last step [N]
  double overlap = 0.0;
};

/// Packed kinematics (AoS copy of the SoA state made at the start of each step, for the pair loops).
using KinRec = SphereKin;

/// Per-particle force/torque accumulator of the current step (AoS).
struct Acc {
  double f[3], t[3];
  void add(const Vec3& force, const Vec3& torque) {
    f[0] += force.x;
    f[1] += force.y;
    f[2] += force.z;
    t[0] += torque.x;
    t[1] += torque.y;
    t[2] += torque.z;
  }
};

struct World::Impl {
  WorldSettings settings;
  std::vector<Material> materials;
  ParticleState p;
  BondArrays bonds;
  std::vector<std::uint8_t> bond_code;  ///< periodic image code of b seen from a
  std::vector<BondFailure> failures;
  std::size_t tensile_failures = 0, shear_failures = 0;
  std::vector<Wall> walls;
  std::vector<WallState> wall_states;
  std::vector<Vec3> wall_ref;  ///< wall point at the last neighbour build

  double time = 0.0;
  std::uint64_t steps = 0;
  std::size_t rebuilds = 0;
  bool need_rebuild = true;
  double skin_used = 0.0;
  double drift2 = 0.0;  ///< largest squared drift from (rx, ry, rz) after the last step (0 after a build)

  // Neighbour list (sorted by (i, j)), outputs and per-particle incidence lists (CSR).
  std::vector<PairSlot> pairs;
  std::vector<PairOut> pair_out;  ///< per cross-block pair: contact + fused bond (indexed by pair)
  std::vector<std::uint32_t> pair_start, pair_inc;  ///< incidences k<<1 | (0: as i, 1: as j)
  /// Blocks (WorldSettings::parallel_blocks): block b owns particles [block_lo[b], block_lo[b+1]) and the
  /// pairs [block_pair[b], block_pair[b+1]) whose i it owns; a pair with j ≥ block_lo[b+1] crosses.
  std::vector<std::uint32_t> block_lo, block_pair;
  std::vector<std::uint8_t> block_bonds;              ///< 1 if a pair of the block has a fused bond
  std::vector<std::uint32_t> cross_start, cross_inc;  ///< cross-block pairs only (gather), k<<1 | side
  /// Bonds are fused into the pair slot of their two particles (same image) at each build, so that the
  /// geometry is computed once per pair: pair_bond[k] = bond index or kNoBond. Bonds without a slot (ends
  /// farther apart than the list's reach) are "loose" and run in their own loop after the pairs.
  std::vector<std::uint32_t> pair_bond, loose_bonds;
  std::vector<PairOut> bond_out;                    ///< per loose bond
  std::vector<std::uint32_t> bond_start, bond_inc;  ///< all intact bonds at the last build (servo stiffness)
  std::vector<std::uint32_t> loose_start, loose_inc;  ///< loose bonds only (gather)
  std::vector<WallSlot> wall_slots;
  std::vector<std::uint32_t> driven;  ///< indices of driven particles
  std::vector<std::uint8_t> touch;    ///< per pair: kTouchContact | kTouchBond of the last step
  std::vector<KinRec> kin;
  std::vector<Acc> acc;
  /// Contact force on j of each pair / bond force on j of each bond after the last step (both paths).
  std::vector<Vec3> pair_f, bond_f;
  /// Force on j of pair k's contact / of bond m during the last step (zero if it carried none).
  [[nodiscard]] Vec3 pair_force(std::size_t k) const {
    if (k >= touch.size() || !(touch[k] & kTouchContact) || k >= pair_f.size()) return {};
    return pair_f[k];
  }
  [[nodiscard]] Vec3 bond_force(std::size_t m) const {
    if (m >= bonds.size() || bonds.state[m] != BondFailureMode::kIntact || m >= bond_f.size()) return {};
    return bond_f[m];
  }
  std::vector<double> rx, ry, rz;                         ///< positions at the last build
  std::array<Vec3, 27> shift{};                           ///< image code → shift vector
  std::vector<std::vector<std::uint32_t>> thread_failed;  ///< per-thread broken bond indices
  bool any_hertz = false;  ///< a pair may be Hertz–Mindlin (the pair loop then checks each slot's model)

  int threads() const;
  /// Threads that never slow a loaded machine: results do not depend on the thread count, so a step may
  /// run on fewer threads than asked. In every window of kThreadWindow steps the first kThreadTrial run on
  /// one thread and the next kThreadTrial on threads(); the rest of the window uses whichever was faster
  /// by wall time (a thread that waits for a core at every barrier makes two threads slower than one).
  static constexpr std::uint64_t kThreadWindow = 1024, kThreadTrial = 8;
  int step_threads() const;
  void time_step_threads(double seconds);
  double trial_one = 0.0, trial_many = 0.0;  ///< wall time of the trial steps of this window [s]
  bool use_many = true;                      ///< the faster of the last window's trials
  void rebuild();
  void update_shifts();
  void wrap_positions();
  /// Candidate pairs (i < j) closer than R_i + R_j + extra, sorted by (i, j), with image codes.
  void find_pairs(double extra, std::vector<PairSlot>& out) const;
  std::uint32_t image_code(std::size_t a, std::size_t b) const;
  Vec3 image_shift(std::uint32_t code) const { return shift[code]; }
  void compute_pair_params(PairSlot& s) const;
  void step_once();
  /// Per-particle translational and rotational stiffness sums (critical step, density scaling).
  struct StiffSums {
    std::vector<double> k, krot;
  };
  StiffSums stiffness_sums();
  void wall_forces();
  void update_walls();
  /// Overlap of pair k now (from the current positions) [m].
  [[nodiscard]] double pair_overlap(std::size_t k) const;
  /// Normal tangent stiffness of pair k's contact (contact_normal_stiffness at its current overlap) [N/m].
  [[nodiscard]] double slot_normal_stiffness(std::size_t k) const {
    const PairSlot& s = pairs[k];
    return s.model == ContactModel::kLinear ? s.c.kn
                                            : contact_normal_stiffness(s.model, s.c, pair_overlap(k));
  }
};

}  // namespace chanfrac::dem
