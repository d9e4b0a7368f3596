#pragma once
// The knobs of a radius-expansion pack (pack_by_radius_expansion, specimen.hpp) and their defaults, in
// one place: PackSpec carries them, and the scenario specs (channel cell, pillar) that pass them
// through from their config keys take their defaults from here.
#include <cstddef>
#include <cstdint>

namespace chanfrac::dem {

struct PackTuning {
  int growth_stages = 10;                   ///< K ≥ 1 radius-expansion stages
  double relax_ratio = 1e-3;                ///< unbalanced-force ratio threshold of a stage [-]
  std::size_t max_steps_per_stage = 20000;  ///< steps at most per stage
  std::size_t max_final_steps = 100000;     ///< relaxation steps at most at full size
  int threads = 0;                          ///< OpenMP threads of the private World (0 = default)
  std::uint64_t seed = 1;
};

}  // namespace chanfrac::dem
