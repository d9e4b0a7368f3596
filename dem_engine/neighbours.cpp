// Cell grid + Verlet skin half neighbour list, history carry-over, incidence lists, wall contact lists.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "dem_engine/world_impl.hpp"

namespace chanfrac::dem {
namespace {

double axis_lo(const Box& b, int a) { return a == 0 ? b.lo.x : (a == 1 ? b.lo.y : b.lo.z); }
double axis_hi(const Box& b, int a) { return a == 0 ? b.hi.x : (a == 1 ? b.hi.y : b.hi.z); }

}  // namespace

void World::Impl::update_shifts() {
  const Box& b = settings.box;
  const double lx = b.periodic[0] ? b.hi.x - b.lo.x : 0.0;
  const double ly = b.periodic[1] ? b.hi.y - b.lo.y : 0.0;
  const double lz = b.periodic[2] ? b.hi.z - b.lo.z : 0.0;
  for (int oz = -1; oz <= 1; ++oz) {
    for (int oy = -1; oy <= 1; ++oy) {
      for (int ox = -1; ox <= 1; ++ox) {
        shift[static_cast<std::size_t>((ox + 1) + 3 * (oy + 1) + 9 * (oz + 1))] = {ox * lx, oy * ly, oz * lz};
      }
    }
  }
}

void World::Impl::wrap_positions() {
  const Box& b = settings.box;
  std::vector<double>* pos[3] = {&p.x, &p.y, &p.z};
  std::vector<std::int32_t>* img[3] = {&p.image_x, &p.image_y, &p.image_z};
  for (int a = 0; a < 3; ++a) {
    if (!b.periodic[static_cast<std::size_t>(a)]) continue;
    const double lo = axis_lo(b, a), hi = axis_hi(b, a), len = hi - lo;
    auto& xs = *pos[a];
    auto& im = *img[a];
    for (std::size_t i = 0; i < xs.size(); ++i) {
      if (xs[i] >= lo && xs[i] < hi) continue;
      const double k = std::floor((xs[i] - lo) / len);
      xs[i] -= k * len;
      if (xs[i] >= hi) xs[i] -= len;  // rounding at the upper edge
      if (xs[i] < lo) xs[i] = lo;
      im[i] += static_cast<std::int32_t>(k);
    }
  }
}

std::uint32_t World::Impl::image_code(std::size_t a, std::size_t b) const {
  const Box& box = settings.box;
  const double d[3] = {p.x[b] - p.x[a], p.y[b] - p.y[a], p.z[b] - p.z[a]};
  int o[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    if (!box.periodic[static_cast<std::size_t>(k)]) continue;
    const double len = axis_hi(box, k) - axis_lo(box, k);
    const double r = std::round(d[k] / len);
    o[k] = r > 0.5 ? -1 : (r < -0.5 ? 1 : 0);
  }
  return static_cast<std::uint32_t>((o[0] + 1) + 3 * (o[1] + 1) + 9 * (o[2] + 1));
}

void World::Impl::find_pairs(double extra, std::vector<PairSlot>& out) const {
  out.clear();
  const std::size_t n = p.size();
  if (n < 2) return;
  const Box& box = settings.box;
  double rmax = 0.0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  const double cutoff = 2.0 * rmax + extra;
  std::array<double, 3> lo{}, cs{};
  std::array<int, 3> nc{};
  const std::vector<double>* pos[3] = {&p.x, &p.y, &p.z};
  for (int a = 0; a < 3; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    if (box.periodic[ua]) {
      lo[ua] = axis_lo(box, a);
      const double len = axis_hi(box, a) - lo[ua];
      if (!(len >= 2.0 * cutoff)) {
        throw std::invalid_argument(
            "periodic box side " + std::to_string(len) + " m on axis " + std::to_string(a) +
            " must be at least 2 x (largest diameter + skin) = " + std::to_string(2.0 * cutoff) + " m");
      }
      nc[ua] = static_cast<int>(std::floor(len / cutoff));
      cs[ua] = len / nc[ua];
    } else {
      const auto [mn, mx] = std::minmax_element(pos[a]->begin(), pos[a]->end());
      lo[ua] = *mn;
      const double len = *mx - *mn;
      if (!(len / cutoff < 1e8)) {  // also NaN: an exploded particle, not a grid to build
        const auto far = std::abs(*mx) > std::abs(*mn) ? mx : mn;
        const auto i = static_cast<std::size_t>(far - pos[a]->begin());
        throw std::runtime_error(
            "neighbour list: particle " + std::to_string(i) + " is at " + std::to_string(*far) +
            " m on axis " + std::to_string(a) + ", speed " +
            std::to_string(std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i])) +
            " m/s: the system blew up (time step too large for a crushed contact?)");
      }
      cs[ua] = cutoff;
      nc[ua] = static_cast<int>(std::floor(len / cutoff)) + 1;
    }
  }
  // Keep the grid at most a few cells per particle (sparse, unbounded systems).
  const double max_cells = std::max(27.0, 8.0 * static_cast<double>(n));
  for (;;) {
    if (static_cast<double>(nc[0]) * nc[1] * nc[2] <= max_cells) break;
    bool changed = false;
    for (std::size_t a = 0; a < 3; ++a) {
      if (box.periodic[a] || nc[a] == 1) continue;
      cs[a] *= 2.0;
      nc[a] = (nc[a] + 1) / 2;
      changed = true;
    }
    if (!changed) break;
  }
  const std::size_t ncell = static_cast<std::size_t>(nc[0]) * nc[1] * nc[2];
  std::vector<std::uint32_t> cell_of(n), start(ncell + 1, 0), list(n);
  std::vector<std::array<int, 3>> cc(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      const auto ua = static_cast<std::size_t>(a);
      int c = static_cast<int>(std::floor(((*pos[a])[i] - lo[ua]) / cs[ua]));
      cc[i][ua] = std::clamp(c, 0, nc[ua] - 1);
    }
    cell_of[i] = static_cast<std::uint32_t>((cc[i][0] * nc[1] + cc[i][1]) * nc[2] + cc[i][2]);
    ++start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) list[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
  std::vector<PairSlot> mine;
  for (std::size_t i = 0; i < n; ++i) {
    mine.clear();
    const double xi = p.x[i], yi = p.y[i], zi = p.z[i], ri = p.radius[i];
    for (int dz = -1; dz <= 1; ++dz) {
      int cz = cc[i][2] + dz, oz = 0;
      if (cz < 0 || cz >= nc[2]) {
        if (!box.periodic[2]) continue;
        oz = cz < 0 ? -1 : 1;
        cz -= oz * nc[2];
      }
      for (int dy = -1; dy <= 1; ++dy) {
        int cy = cc[i][1] + dy, oy = 0;
        if (cy < 0 || cy >= nc[1]) {
          if (!box.periodic[1]) continue;
          oy = cy < 0 ? -1 : 1;
          cy -= oy * nc[1];
        }
        for (int dx = -1; dx <= 1; ++dx) {
          int cx = cc[i][0] + dx, ox = 0;
          if (cx < 0 || cx >= nc[0]) {
            if (!box.periodic[0]) continue;
            ox = cx < 0 ? -1 : 1;
            cx -= ox * nc[0];
          }
          const auto code = static_cast<std::uint32_t>((ox + 1) + 3 * (oy + 1) + 9 * (oz + 1));
          const Vec3 s = shift[code];
          const auto c = static_cast<std::size_t>((cx * nc[1] + cy) * nc[2] + cz);
          for (std::uint32_t q = start[c]; q < start[c + 1]; ++q) {
            const std::uint32_t j = list[q];
            if (j <= i) continue;
            const double ddx = p.x[j] + s.x - xi, ddy = p.y[j] + s.y - yi, ddz = p.z[j] + s.z - zi;
            const double rc = ri + p.radius[j] + extra;
            if (ddx * ddx + ddy * ddy + ddz * ddz < rc * rc) {
              PairSlot slot;
              slot.i = static_cast<std::uint32_t>(i);
              slot.j = j;
              slot.code = code;
              mine.push_back(slot);
            }
          }
        }
      }
    }
    std::sort(mine.begin(), mine.end(), [](const PairSlot& a, const PairSlot& b) { return a.j < b.j; });
    out.insert(out.end(), mine.begin(), mine.end());
  }
}

void World::Impl::compute_pair_params(PairSlot& s) const {
  const auto inert = [&](std::uint32_t i) {
    return p.has(i, kFlagFixed) || p.has(i, kFlagDriven) ? std::numeric_limits<double>::infinity()
                                                         : p.mass[i] * p.density_scale[i];
  };
  const ContactSetup c =
      make_contact(materials[p.material[s.i]], p.radius[s.i], materials[p.material[s.j]], p.radius[s.j],
                   effective_mass(inert(s.i), inert(s.j)), settings.damping);
  s.model = c.model;
  s.c = c.c;
}

void World::Impl::rebuild() {
  const std::size_t n = p.size();
  update_shifts();
  wrap_positions();
  double rmax = 0.0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  skin_used = settings.neighbour.skin > 0.0 ? settings.neighbour.skin : 0.15 * 2.0 * rmax;

  // New half list; carry the shear history of pairs present before (matched by (i, j)).
  std::vector<PairSlot> fresh;
  find_pairs(skin_used, fresh);
  {
    std::size_t o = 0;
    for (auto& s : fresh) {
      while (o < pairs.size() && (pairs[o].i < s.i || (pairs[o].i == s.i && pairs[o].j < s.j))) ++o;
      if (o < pairs.size() && pairs[o].i == s.i && pairs[o].j == s.j) {
        s.h = pairs[o].h;
      }
      compute_pair_params(s);
    }
  }
  pairs.swap(fresh);
  pair_f.assign(pairs.size(), Vec3{});

  // Incidence lists: each particle's pairs in increasing pair index (fixed summation order).
  const auto build_csr = [n](std::size_t count, auto&& ends, std::vector<std::uint32_t>& start,
                             std::vector<std::uint32_t>& inc) {
    start.assign(n + 1, 0);
    for (std::size_t k = 0; k < count; ++k) {
      const auto [a, b, use] = ends(k);
      if (!use) continue;
      ++start[a + 1];
      ++start[b + 1];
    }
    for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
    inc.assign(start[n], 0);
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < count; ++k) {
      const auto [a, b, use] = ends(k);
      if (!use) continue;
      inc[fill[a]++] = static_cast<std::uint32_t>(k << 1U);
      inc[fill[b]++] = static_cast<std::uint32_t>((k << 1U) | 1U);
    }
  };
  struct Ends {
    std::uint32_t a, b;
    bool use;
  };
  build_csr(
      pairs.size(),
      [&](std::size_t k) {
        return Ends{pairs[k].i, pairs[k].j, true};
      },
      pair_start, pair_inc);

  // Blocks: contiguous particle ranges; pairs are sorted by i, so each block's pairs are one range.
  const auto nblk = static_cast<std::size_t>(settings.parallel_blocks);
  block_lo.assign(nblk + 1, 0);
  block_pair.assign(nblk + 1, 0);
  for (std::size_t b = 0; b <= nblk; ++b) {
    block_lo[b] = static_cast<std::uint32_t>(b * n / nblk);
    block_pair[b] = pair_start.empty() ? 0 : [&] {
      // first pair whose i is ≥ block_lo[b]
      std::size_t lo = 0, hi = pairs.size();
      while (lo < hi) {
        const std::size_t mid = (lo + hi) / 2;
        if (pairs[mid].i < block_lo[b])
          lo = mid + 1;
        else
          hi = mid;
      }
      return static_cast<std::uint32_t>(lo);
    }();
  }
  std::vector<std::uint8_t> crosses(pairs.size(), 0);
  for (std::size_t b = 0; b < nblk; ++b) {
    for (std::uint32_t k = block_pair[b]; k < block_pair[b + 1]; ++k)
      crosses[k] = pairs[k].j >= block_lo[b + 1];
  }
  build_csr(
      pairs.size(),
      [&](std::size_t k) {
        return Ends{pairs[k].i, pairs[k].j, crosses[k] != 0};
      },
      cross_start, cross_inc);
  pair_out.resize(pairs.size());  // read only where this step wrote it (touch bits), so no re-zeroing

  bond_code.resize(bonds.size());
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    bond_code[k] = static_cast<std::uint8_t>(image_code(bonds.a[k], bonds.b[k]));
  }
  build_csr(
      bonds.size(),
      [&](std::size_t k) {
        return Ends{bonds.a[k], bonds.b[k], bonds.state[k] == BondFailureMode::kIntact};
      },
      bond_start, bond_inc);
  // Fuse each intact bond into the slot of its pair (same particles, same image); the rest are loose.
  pair_bond.assign(pairs.size(), kNoBond);
  std::vector<bool> fused(bonds.size(), false);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const PairSlot& s = pairs[k];
    for (std::uint32_t q = bond_start[s.i]; q < bond_start[s.i + 1]; ++q) {
      const std::uint32_t inc = bond_inc[q];
      const std::uint32_t m = inc >> 1U;
      if ((inc & 1U) == 0 && bonds.b[m] == s.j && bond_code[m] == s.code && !fused[m]) {
        pair_bond[k] = m;
        fused[m] = true;
        break;
      }
    }
  }
  block_bonds.assign(block_pair.size() - 1, 0);
  for (std::size_t b = 0; b + 1 < block_pair.size(); ++b) {
    for (std::uint32_t k = block_pair[b]; k < block_pair[b + 1]; ++k) {
      if (pair_bond[k] != kNoBond) {
        block_bonds[b] = 1;
        break;
      }
    }
  }
  loose_bonds.clear();
  for (std::size_t m = 0; m < bonds.size(); ++m) {
    if (bonds.state[m] == BondFailureMode::kIntact && !fused[m])
      loose_bonds.push_back(static_cast<std::uint32_t>(m));
  }
  build_csr(
      loose_bonds.size(),
      [&](std::size_t q) {
        return Ends{bonds.a[loose_bonds[q]], bonds.b[loose_bonds[q]], true};
      },
      loose_start, loose_inc);
  // loose_inc holds positions in loose_bonds; store bond indices instead (order is unchanged: ascending).
  for (auto& inc : loose_inc) inc = (loose_bonds[inc >> 1U] << 1U) | (inc & 1U);
  bond_out.resize(bonds.size());  // idem, loose bonds only
  bond_f.assign(bonds.size(), Vec3{});

  // Wall contact candidates, sorted by (wall, particle), history carried over.
  std::vector<WallSlot> wfresh;
  driven.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (p.has(i, kFlagDriven)) driven.push_back(static_cast<std::uint32_t>(i));
  }
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wl = walls[w];
    for (std::size_t i = 0; i < n; ++i) {
      if (p.has(i, kFlagDriven)) continue;
      const double d = (p.x[i] - wl.point.x) * wl.normal.x + (p.y[i] - wl.point.y) * wl.normal.y +
                       (p.z[i] - wl.point.z) * wl.normal.z;
      if (d < p.radius[i] + skin_used) {
        WallSlot s;
        s.wall = static_cast<std::uint32_t>(w);
        s.particle = static_cast<std::uint32_t>(i);
        wfresh.push_back(s);
      }
    }
  }
  {
    std::size_t o = 0;
    for (auto& s : wfresh) {
      while (o < wall_slots.size() &&
             (wall_slots[o].wall < s.wall ||
              (wall_slots[o].wall == s.wall && wall_slots[o].particle < s.particle))) {
        ++o;
      }
      if (o < wall_slots.size() && wall_slots[o].wall == s.wall && wall_slots[o].particle == s.particle) {
        s.h = wall_slots[o].h;
      }
    }
  }
  wall_slots.swap(wfresh);
  touch.assign(pairs.size(), 0);
  kin.resize(n);
  acc.resize(n);

  rx = p.x;
  ry = p.y;
  rz = p.z;
  wall_ref.resize(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) wall_ref[w] = walls[w].point;
  need_rebuild = false;
  drift2 = 0.0;
  ++rebuilds;
}

}  // namespace chanfrac::dem
