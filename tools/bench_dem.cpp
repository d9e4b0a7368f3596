// Throughput benchmark of dem_engine on the peers' dense frictional pack (../shared/bench/README.md):
// 20,000 spheres d = 1 mm in a periodic cube, Hookean k_n = 1e5 N/m, gamma_n = 1.6e5 1/s,
// k_t = 2/7 k_n with history, gamma_t = gamma_n/2 (LAMMPS "NULL"), mu = 0.5, dt = 7.5e-7 s, skin 0.15 d,
// no gravity, no local damping. Prints "chanfrac <case> <threads> <particle_steps_per_s>" lines
// (median of the runs; per CPU-second = particle-steps per second of process CPU time, which is less
// sensitive to other load on a shared machine) plus the contacts and neighbour pairs per particle at start
// and the setup time (pack -> World, spatial sort, bonds, first neighbour list; not in the timed loop).
// Usage: bench_dem [--pack tools/bench/pack.xyzr.gz] [--steps 5000] [--runs 3] [--threads 1,2]
//                  [--case unbonded|bonded|both] [--blocks B (WorldSettings::parallel_blocks; default the
//                  engine's)] [--dump FILE] [--contact linear|hertz]
// --contact hertz: Hertz–Mindlin contacts (LAMMPS gran/hertz/history form) instead of the linear law, grains
// with E = 2 GPa, ν = 0.25 (E* = 1.07 GPa, G* = 0.23 GPa for two grains; tangent k_n = 2 E* √(R* δ) = 1.07e5
// N/m at δ = 1 % of d), dashpots γ_n = 3.2e9, γ_t = γ_n/2 1/(m s) (the linear γ_n / √(R* · 1e-5 m));
// everything else as for the linear law.
// --dump FILE writes the final state of the last run of each case and thread count (positions, velocities,
// spins, forces, torques of every particle as hex floats, then the bonds' loads) to FILE.<case>.<threads>,
// so two builds can be compared bit for bit (`cmp`).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem_engine/world.hpp"
#include "tool_args.hpp"

namespace {

using chanfrac::dem::Box;
using chanfrac::dem::Material;
using chanfrac::dem::Vec3;
using chanfrac::dem::World;
using chanfrac::dem::WorldSettings;

struct Pack {
  double side = 0.0;
  std::vector<double> v;  ///< x y z r vx vy vz per sphere
};

Pack read_pack(const std::string& path) {
  const bool gz = path.size() > 3 && path.substr(path.size() - 3) == ".gz";
  const std::string cmd = (gz ? "gzip -dc '" : "cat '") + path + "'";
  FILE* f = popen(cmd.c_str(), "r");
  if (f == nullptr) throw std::runtime_error("cannot run: " + cmd);
  std::string text;
  char buf[1 << 16];
  std::size_t got = 0;
  while ((got = fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, got);
  if (pclose(f) != 0 || text.empty()) throw std::runtime_error("cannot read pack: " + path);
  std::istringstream in(text);
  Pack p;
  in >> p.side;
  double x = 0.0;
  while (in >> x) p.v.push_back(x);
  if (p.v.size() % 7 != 0 || p.v.empty()) throw std::runtime_error("pack: expected 7 numbers per sphere");
  return p;
}

World make_world(const Pack& pack, int threads, bool bonded, int blocks, bool hertz) {
  // k_particle = kn_factor * D * E_c = 2e5 N/m so that the series contact is k_n = 1e5 N/m.
  Material m;
  m.name = "bench";
  m.density = 2650.0;
  m.contact_modulus = 1e8;
  m.kn_factor = 2.0;
  m.ks_factor = 2.0 * 2.0 / 7.0;
  m.friction = 0.5;
  m.bond_modulus = 1e8;  // k̄_n A = (E_c/D) π R² ≈ 7.9e4 N/m: same order as k_n
  m.bond_kn_factor = 1.0;
  m.bond_ks_factor = 1.0;
  m.bond_tensile_strength = 1e30;  // no bond breaks
  m.bond_shear_strength = 1e30;
  if (hertz) {
    m.contact_model = chanfrac::dem::ContactModel::kHertzMindlin;
    m.youngs_modulus = 2e9;
    m.poisson_ratio = 0.25;
  }
  WorldSettings s;
  s.timestep = 7.5e-7;
  s.local_damping = 0.0;
  s.damping =
      hertz ? chanfrac::dem::ContactDamping{3.2e9, 1.6e9} : chanfrac::dem::ContactDamping{1.6e5, 0.8e5};
  s.box = Box{{0.0, 0.0, 0.0}, {pack.side, pack.side, pack.side}, {true, true, true}};
  s.neighbour.skin = 0.15e-3;
  s.threads = threads;
  if (blocks > 0) s.parallel_blocks = blocks;
  World w(s, {m});
  for (std::size_t k = 0; k < pack.v.size(); k += 7) {
    const auto i = w.add_particle({pack.v[k], pack.v[k + 1], pack.v[k + 2]}, pack.v[k + 3], 0);
    w.particles().set_velocity(i, {pack.v[k + 4], pack.v[k + 5], pack.v[k + 6]});
  }
  w.sort_particles_spatially();  // LAMMPS sorts atoms spatially by default too
  if (bonded) w.bond_neighbours(0.0, [](std::size_t, std::size_t) { return true; });
  (void)w.critical_timestep();  // builds the neighbour list outside the timed loop (LAMMPS setup)
  return w;
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Writes every particle's x, v, ω, F, T and every bond's load as exact hex floats.
void dump_state(const World& w, const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write " + path);
  const auto& p = w.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::fprintf(f, "%a %a %a %a %a %a %a %a %a %a %a %a %a %a %a\n", p.x[i], p.y[i], p.z[i], p.vx[i],
                 p.vy[i], p.vz[i], p.wx[i], p.wy[i], p.wz[i], p.fx[i], p.fy[i], p.fz[i], p.tx[i], p.ty[i],
                 p.tz[i]);
  }
  const auto& b = w.bonds();
  for (std::size_t k = 0; k < b.size(); ++k) {
    std::fprintf(f, "bond %u %u %d %a %a %a %a %a %a %a %a\n", b.a[k], b.b[k], static_cast<int>(b.state[k]),
                 b.fn[k], b.fsx[k], b.fsy[k], b.fsz[k], b.twist[k], b.bendx[k], b.bendy[k], b.bendz[k]);
  }
  std::fclose(f);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

constexpr const char* usage =
    "bench_dem: particle-steps per second of the DEM engine on the reference pack (docs/performance.md).\n"
    "Usage: bench_dem [--pack FILE.xyzr.gz] [--steps 5000] [--runs 3] [--threads 1,2]\n"
    "                 [--case unbonded|bonded|both] [--blocks B] [--dump FILE] [--contact linear|hertz]\n"
    "  --pack     sphere pack, 'side' then x y z r vx vy vz per sphere (default tools/bench/pack.xyzr.gz)\n"
    "  --steps    time steps per run;  --runs  runs per case (the median is printed)\n"
    "  --threads  comma-separated OpenMP thread counts;  --case  unbonded, bonded (P&C bonds) or both\n"
    "  --blocks   WorldSettings::parallel_blocks (default: the engine's)\n"
    "  --dump     write the final state as hex floats (bitwise comparison of two builds)\n"
    "  --contact  linear (the paper's law) or hertz (Hertz-Mindlin, LAMMPS gran/hertz/history form)\n"
    "Example: bench_dem --steps 2000 --runs 3 --threads 1\n"
    "Runs for minutes: a benchmark, never a test. Exit codes: 0 ok, 2 bad option, 3 error.\n";

int main(int argc, char** argv) {
  if (chanfrac::tools::help_or_version(argc, argv, "bench_dem", usage)) return 0;
  try {
    std::string pack_path = std::string(CHANFRAC_SOURCE_DIR) + "/tools/bench/pack.xyzr.gz";
    std::size_t steps = 5000;
    int runs = 3;
    std::vector<int> threads{1, 2};
    std::string which = "both";
    int blocks = 0;  // 0 = the engine's default
    std::string dump;
    bool hertz = false;
    if (argc % 2 == 0)
      throw std::invalid_argument(std::string("option ") + argv[argc - 1] + " needs a value");
    for (int a = 1; a + 1 < argc; a += 2) {
      const std::string k = argv[a], v = argv[a + 1];
      if (k == "--pack") {
        pack_path = v;
      } else if (k == "--steps") {
        steps = std::stoul(v);
      } else if (k == "--runs") {
        runs = std::stoi(v);
      } else if (k == "--blocks") {
        blocks = std::stoi(v);
      } else if (k == "--contact") {
        if (v != "linear" && v != "hertz")
          throw std::invalid_argument("--contact " + v + ": use linear or hertz");
        hertz = v == "hertz";
      } else if (k == "--dump") {
        dump = v;
      } else if (k == "--case") {
        which = v;
      } else if (k == "--threads") {
        threads.clear();
        std::istringstream t(v);
        std::string item;
        while (std::getline(t, item, ',')) threads.push_back(std::stoi(item));
      } else {
        throw std::invalid_argument("unknown option " + k);
      }
    }
    const Pack pack = read_pack(pack_path);
    const double n = static_cast<double>(pack.v.size() / 7);
    {
      const auto t0 = std::chrono::steady_clock::now();
      World w = make_world(pack, 1, false, blocks, hertz);
      const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::size_t pairs = 0;
      w.for_each_contact([&](const chanfrac::dem::ContactInfo&) { ++pairs; });
      std::printf(
          "chanfrac particles %.0f contacts_per_particle %.4f neighbour_pairs_per_particle %.4f setup_s %.3f "
          "parallel_blocks %d contact %s\n",
          n, 2.0 * static_cast<double>(w.contact_count()) / n, static_cast<double>(pairs) / n, setup,
          w.settings().parallel_blocks, hertz ? "hertz-mindlin" : "linear");
    }
    for (const bool bonded : {false, true}) {
      if ((bonded && which == "unbonded") || (!bonded && which == "bonded")) continue;
      for (const int t : threads) {
        std::vector<double> rates, cpu_rates, setups;
        std::size_t bonds = 0, rebuilds = 0;
        double ke = 0.0;
        for (int r = 0; r < runs; ++r) {
          const auto s0 = std::chrono::steady_clock::now();
          World w = make_world(pack, t, bonded, blocks, hertz);
          setups.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count());
          bonds = w.bonds().size();
          const double c0 = cpu_seconds();
          const auto t0 = std::chrono::steady_clock::now();
          w.step(steps);
          const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          rates.push_back(n * static_cast<double>(steps) / sec);
          cpu_rates.push_back(n * static_cast<double>(steps) / (cpu_seconds() - c0));
          rebuilds = w.neighbour_rebuilds();
          ke = w.kinetic_energy();
          if (!dump.empty() && r + 1 == runs) {
            dump_state(w, dump + (bonded ? ".bonded." : ".unbonded.") + std::to_string(t));
          }
        }
        std::printf(
            "chanfrac %s %d %.4g   (per CPU-second %.4g; setup %.3f s; bonds %zu, list builds %zu, final KE "
            "%.6g J, runs %d)\n",
            bonded ? "bonded" : "unbonded", t, median(rates), median(cpu_rates), median(setups), bonds,
            rebuilds, ke, runs);
        std::fflush(stdout);
      }
    }
    return 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << "bench_dem: " << e.what() << " (see bench_dem --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bench_dem: " << e.what() << '\n';
    return 3;
  }
}
