// Node states of the response table (node_state.hpp).
#include "campaign/node_state.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace chanfrac::campaign {

std::vector<SeedState> seed_states(const PointResult& r, std::size_t stages, double d_ave_m) {
  if (r.stages.size() > stages) {
    throw std::invalid_argument("seed_states: " + std::to_string(r.stages.size()) +
                                " stages recorded but the plan has " + std::to_string(stages));
  }
  std::vector<SeedState> out(stages, SeedState::closed);  // past the record: the faces touched
  bool closed = false;
  for (std::size_t k = 0; k < r.stages.size(); ++k) {
    const StageRecord& s = r.stages[k];
    closed = closed || dem::channel_closed(s.channel_aperture_m, d_ave_m);
    const bool inside = s.porosity > 0 && s.porosity < 1 && s.channel_aperture_m > 0;
    if (closed) {
      out[k] = SeedState::closed;
    } else {
      out[k] = s.converged && inside ? SeedState::open : SeedState::unsettled;
    }
  }
  return out;
}

NodeState node_state(const std::vector<SeedState>& finished, std::size_t planned) {
  const auto n = [&finished](SeedState s) {
    return static_cast<std::size_t>(std::count(finished.begin(), finished.end(), s));
  };
  const std::size_t open = n(SeedState::open), closed = n(SeedState::closed);
  if (finished.size() < planned) return NodeState::hole;  // a seed still missing could tip it
  if (closed > open) return NodeState::closed;
  if (n(SeedState::unsettled) == 0 && open > 0) return NodeState::open;
  return NodeState::hole;
}

}  // namespace chanfrac::campaign
