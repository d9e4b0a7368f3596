// One explicit time step.
//  1. pack the kinematics into an AoS copy and initialise the per-particle accumulators, two particles at a
//     time (parallel; integrate.hpp);
//  2. contact + bond kernels per pair (pair_kernels.hpp), block by block (WorldSettings::parallel_blocks):
//     pairs inside a block add straight into the accumulators, pairs across blocks and loose bonds write
//     per-pair slots that each particle gathers afterwards in index order; the summation order is fixed
//     by the blocks, not by the threads, so the trajectories are bitwise identical for any thread count
//     (blocks and particle chunks are assigned to threads dynamically, so a thread without a core stalls
//     the others by one block or chunk at most);
//  3. wall contacts and servo (serial, fixed order; walls.cpp);
//  4. leapfrog update with local damping, two particles at a time (parallel; integrate.hpp).
// The thread count of a step is step_threads(): threads() or one, whichever ran faster in the last trial.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dem_engine/integrate.hpp"
#include "dem_engine/pair_kernels.hpp"
#include "dem_engine/world_impl.hpp"

namespace chanfrac::dem {
namespace {

using namespace kernel;

/// Particles (or loose bonds) per dynamically assigned chunk of the per-particle loops: large enough that
/// taking a chunk (one atomic increment) is noise next to its work, small enough that a thread descheduled
/// by another process delays the loop's barrier by little. Per-particle work has no summation across
/// particles, so the chunking never changes a result.
constexpr int kChunk = 512;

/// Forces of block b's pairs [k0, k1): a pair whose j is inside the block (j < hi) adds its force straight
/// into the accumulators, in pair order; a pair that crosses into a later block stores it in po[k] for the
/// gather. A separate function with everything passed by value, so that the array bases live in registers
/// (inside the OpenMP region they are shared and would be reloaded after every store).
/// kBonds = false: the block has no fused bond (the contact-only kernel, fewer live registers).
/// kHertz = false: the World has no Hertz–Mindlin pair (the linear law without a per-slot model check).
template <bool kBonds, bool kHertz>
[[gnu::noinline, gnu::optimize("no-tree-slp-vectorize")]] void block_forces(
    const KinRec* kn, const Vec3* sh, PairSlot* ps, const std::uint32_t* pb, std::size_t k0, std::size_t k1,
    std::uint32_t hi, std::uint8_t* tc, Vec3* pf, PairOut* po, Acc* ac, const BondPtrs bp, Vec3* bf,
    double dt, std::vector<std::uint32_t>& failed) {
  const auto add = [&](std::size_t k, const PairForce& f) {
    if (ps[k].j < hi) {
      accumulate(ac, ps[k].i, ps[k].j, f);
    } else {
      store(po[k], f);
    }
  };
  std::size_t k0v = k0;
#if defined(__AVX__)
  // AVX builds: kLanes pairs at once (contact_lanes), their forces added in pair order as below.
  if constexpr (!kBonds && !kHertz) {
    constexpr auto kL = static_cast<std::size_t>(lanes::kLanes);
    PairForce rl[kL];
    for (; k0v + kL <= k1; k0v += kL) {
      const unsigned touched = contact_lanes(kn, sh, ps + k0v, rl, dt);
      for (std::size_t l = 0; l < kL; ++l) {
        const std::size_t k = k0v + l;
        if (!((touched >> l) & 1U)) {
          tc[k] = 0;
          continue;
        }
        tc[k] = kTouchContact;
        pf[k] = rl[l].f;
        add(k, rl[l]);
      }
    }
  }
#endif
  PairForce r;
  for (std::size_t k = k0v; k < k1; ++k) {
    std::uint8_t bits = 0;
    if constexpr (kBonds) {
      bits = pair_kernel<kHertz>(kn, sh, ps[k], bp, pb[k], r, pf + k, bf, dt, failed);
    } else {
      if (contact_kernel<kHertz>(kn, sh, ps[k], r, dt)) {
        pf[k] = r.f;
        bits = kTouchContact;
      }
    }
    tc[k] = bits;
    if (bits) add(k, r);
  }
}

/// block_forces with the kernel variant of the block (bonds) and of the World (Hertz–Mindlin pairs).
inline void run_block(bool bonds, bool hertz, const KinRec* kn, const Vec3* sh, PairSlot* ps,
                      const std::uint32_t* pb, std::size_t k0, std::size_t k1, std::uint32_t hi,
                      std::uint8_t* tc, Vec3* pf, PairOut* po, Acc* ac, const BondPtrs& bp, Vec3* bf,
                      double dt, std::vector<std::uint32_t>& failed) {
  if (hertz) {
    if (bonds) {
      block_forces<true, true>(kn, sh, ps, pb, k0, k1, hi, tc, pf, po, ac, bp, bf, dt, failed);
    } else {
      block_forces<false, true>(kn, sh, ps, pb, k0, k1, hi, tc, pf, po, ac, bp, bf, dt, failed);
    }
  } else if (bonds) {
    block_forces<true, false>(kn, sh, ps, pb, k0, k1, hi, tc, pf, po, ac, bp, bf, dt, failed);
  } else {
    block_forces<false, false>(kn, sh, ps, pb, k0, k1, hi, tc, pf, po, ac, bp, bf, dt, failed);
  }
}

/// The leapfrog of particles 2q and 2q + 1 (integrate_two; the last alone if n is odd), each gathered first
/// if kGather; their drifts enter the maximum m in particle order. Always inlined: as a called lambda it
/// copied the 30 array bases of P for integrate_two at every pair of particles.
template <bool kGather, class Gather>
[[gnu::always_inline]] inline void integrate_q(const ParticlePtrs& P, const Acc* ac, const Wall* wl,
                                               double dt, double alpha, bool damped, std::size_t q,
                                               std::size_t n, const Gather& gather, double& m) {
  const std::size_t i = 2 * q;
  if (i + 1 < n) {
    if constexpr (kGather) {
      gather(i);
      gather(i + 1);
    }
    double d0, d1;
    integrate_two(P, ac, wl, dt, alpha, damped, i, d0, d1);
    m = std::max(m, d0);
    m = std::max(m, d1);
  } else {
    if constexpr (kGather) gather(i);
    m = std::max(m, integrate_one(P, ac, wl, dt, alpha, damped, i));
  }
}

}  // namespace

int World::Impl::threads() const { return settings.threads > 0 ? settings.threads : omp_get_max_threads(); }

int World::Impl::step_threads() const {
  const int want = threads();
  if (want <= 1) return want;
  const std::uint64_t phase = steps % kThreadWindow;
  if (phase < kThreadTrial) return 1;
  if (phase < 2 * kThreadTrial) return want;
  return use_many ? want : 1;
}

void World::Impl::time_step_threads(double seconds) {
  const std::uint64_t phase = steps % kThreadWindow;
  if (phase == 0) trial_one = trial_many = 0.0;
  if (phase < kThreadTrial) {
    trial_one += seconds;
  } else if (phase < 2 * kThreadTrial) {
    trial_many += seconds;
    if (phase + 1 == 2 * kThreadTrial) use_many = trial_many < trial_one;
  }
}

void World::Impl::step_once() {
  const double dt = settings.timestep;
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("World::step: timestep = " + std::to_string(dt) + " s must be in (0, inf)");
  }
  if (need_rebuild) rebuild();
  const auto t_start = std::chrono::steady_clock::now();
  const std::size_t n = p.size();
  const std::size_t nq = (n + 1) / 2;  // particle pairs of the leapfrog loop
  const int nt = step_threads();
  const std::uint32_t* const pb = pair_bond.data();
  const std::uint32_t* const lb = loose_bonds.data();
  const std::size_t nl = loose_bonds.size();
  const std::size_t nblk = block_pair.size() - 1;
  if (thread_failed.size() < static_cast<std::size_t>(nt)) thread_failed.resize(static_cast<std::size_t>(nt));
  for (auto& v : thread_failed) v.clear();
  const double alpha = settings.local_damping;
  const Vec3 g = settings.gravity;
  const double half_skin2 = 0.25 * skin_used * skin_used;
  double maxd2 = 0.0;
  PairSlot* const ps = pairs.data();
  PairOut* const po = pair_out.data();
  PairOut* const bo = bond_out.data();
  std::uint8_t* const tc = touch.data();
  KinRec* const kn = kin.data();
  Acc* const ac = acc.data();
  const BondPtrs bp(bonds, bond_code.data());
  const Vec3* const sh = shift.data();
  Vec3* const pf = pair_f.data();
  Vec3* const bf = bond_f.data();
  const bool damped = alpha != 0.0;
  const bool hertz = any_hertz;
  // Raw pointers to the particle arrays: stores into one must not force reloads of the others' bases.
  const ParticlePtrs P{
      p.x.data(),      p.y.data(),      p.z.data(),      p.vx.data(),      p.vy.data(),
      p.vz.data(),     p.wx.data(),     p.wy.data(),     p.wz.data(),      p.fx.data(),
      p.fy.data(),     p.fz.data(),     p.tx.data(),     p.ty.data(),      p.tz.data(),
      p.ext_fx.data(), p.ext_fy.data(), p.ext_fz.data(), p.ext_tx.data(),  p.ext_ty.data(),
      p.ext_tz.data(), p.radius.data(), p.mass.data(),   p.inertia.data(), p.density_scale.data(),
      rx.data(),       ry.data(),       rz.data(),       p.flags.data(),   p.driver.data()};

  // Without walls nothing needs the complete force set between the gather and the update, so the two are
  // fused into one loop (one barrier less per step; barriers are what costs on a loaded machine).
  const bool has_walls = !walls.empty();

  // Every particle's forces are summed in one fixed order, whatever the number of threads: first its
  // block's internal pairs in pair order (block_forces), then its cross-block pairs in pair order, then
  // its loose bonds in bond order (gather). Hence 1 and N threads give bitwise-identical trajectories.
#pragma omp parallel num_threads(nt) reduction(max : maxd2)
  {
    // Thread-local copy of the array bases (the shared one's address escapes into the OpenMP data block,
    // so the compiler would reload the bases after every store).
    const ParticlePtrs Pl = P;
    const Wall* const wl = walls.data();
    // The gather's incidence lists by raw pointer as well (members would be reloaded through `this`).
    const std::uint32_t *const cs = cross_start.data(), *const ci = cross_inc.data(),
                               *const ls = loose_start.data(), *const li = loose_inc.data();
    const BondFailureMode* const bst = bp.state;
    const auto gather = [&](std::size_t i) {
      Acc a = ac[i];
      for (std::uint32_t q = cs[i], e = cs[i + 1]; q < e; ++q) {
        const std::uint32_t inc = ci[q];
        if (tc[inc >> 1U]) add_out(a, po[inc >> 1U], (inc & 1U) != 0);
      }
      for (std::uint32_t q = ls[i], e = ls[i + 1]; q < e; ++q) {
        const std::uint32_t inc = li[q];
        if (bst[inc >> 1U] == BondFailureMode::kIntact) add_out(a, bo[inc >> 1U], (inc & 1U) != 0);
      }
      ac[i] = a;
    };
#pragma omp for schedule(dynamic, kChunk / 2)
    for (std::size_t q = 0; q < nq; ++q) {
      if (2 * q + 1 < n) {
        pack_two(Pl, kn, ac, g, 2 * q);
      } else {
        pack_one(Pl, kn, ac, g, 2 * q);
      }
    }

    auto& failed = thread_failed[static_cast<std::size_t>(omp_get_thread_num())];
    // A block's direct adds touch only its own particles, so blocks may go to any thread in any order:
    // dynamic, so that a thread that lost its core to another process holds up at most the block it is
    // in, while the others take the rest (the summation order is the blocks', not the threads').
#pragma omp for schedule(dynamic, 1) nowait
    for (std::size_t b = 0; b < nblk; ++b) {
      run_block(block_bonds[b] != 0, hertz, kn, sh, ps, pb, block_pair[b], block_pair[b + 1], block_lo[b + 1],
                tc, pf, po, ac, bp, bf, dt, failed);
    }
#pragma omp for schedule(dynamic, kChunk)
    for (std::size_t q = 0; q < nl; ++q) {
      PairForce r;
      const std::uint32_t m = lb[q];
      const int st = bond_kernel(kn, sh, bp, m, r, dt);
      if (st == 1) {
        bf[m] = r.f;
        store(bo[m], r);
      } else if (st == 2) {
        failed.push_back(m);
      }
    }
    if (has_walls) {
#pragma omp for schedule(dynamic, kChunk)
      for (std::size_t i = 0; i < n; ++i) gather(i);
#pragma omp single
      {
        wall_forces();
        update_walls();
      }
#pragma omp for schedule(dynamic, kChunk / 2)
      for (std::size_t q = 0; q < nq; ++q)
        integrate_q<false>(Pl, ac, wl, dt, alpha, damped, q, n, gather, maxd2);
    } else {
#pragma omp for schedule(dynamic, kChunk / 2)
      for (std::size_t q = 0; q < nq; ++q)
        integrate_q<true>(Pl, ac, wl, dt, alpha, damped, q, n, gather, maxd2);
    }
  }

  // Failure log, in bond order (independent of the thread count). Positions from the packed copy of the
  // state at the start of the step, i.e. where the bond broke.
  {
    std::size_t nfail = 0;
    for (const auto& v : thread_failed) nfail += v.size();
    if (nfail > 0) {
      std::vector<std::uint32_t> all;
      all.reserve(nfail);
      for (const auto& v : thread_failed) all.insert(all.end(), v.begin(), v.end());
      std::sort(all.begin(), all.end());
      for (std::uint32_t m : all) {
        const std::size_t a = bonds.a[m], b = bonds.b[m];
        const Vec3 xa{kin[a].x, kin[a].y, kin[a].z};
        const Vec3 d = Vec3{kin[b].x, kin[b].y, kin[b].z} + shift[bond_code[m]] - xa;
        const double r = norm(d);
        const double overlap = kin[a].r + kin[b].r - r;
        const Vec3 pos = xa + (kin[a].r - 0.5 * overlap) / r * d;
        const BondStress st = bond_peak_stress(bonds.params[m], bonds.load(m));
        failures.push_back({m, a, b, bonds.state[m], pos, time, steps, st.sigma, st.tau});
        if (bonds.state[m] == BondFailureMode::kTension) {
          ++tensile_failures;
        } else {
          ++shear_failures;
        }
      }
    }
  }

  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Vec3 dx = walls[w].velocity * dt;
    walls[w].point += dx;
    wall_states[w].displacement += dx;
    const Vec3 moved = walls[w].point - wall_ref[w];
    if (dot(moved, moved) > half_skin2) need_rebuild = true;
  }
  drift2 = maxd2;
  if (maxd2 > half_skin2) need_rebuild = true;
  if (threads() > 1) {
    time_step_threads(std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count());
  }
  time += dt;
  ++steps;
}

}  // namespace chanfrac::dem
