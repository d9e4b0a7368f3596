// Node states of the response table (campaign/node_state.hpp): when a seed's record is closed, open or
// unsettled, and how a node's seeds vote. Closed-form cases, no DEM run.
#include <doctest/doctest.h>

#include <stdexcept>
#include <vector>

#include "campaign/node_state.hpp"

using namespace chanfrac::campaign;

namespace {

StageRecord stage(double stress, double porosity, double aperture, bool converged = true) {
  StageRecord s;
  s.stress_Pa = stress;
  s.porosity = porosity;
  s.channel_aperture_m = aperture;
  s.converged = converged;
  return s;
}

constexpr SeedState O = SeedState::open;
constexpr SeedState C = SeedState::closed;
constexpr SeedState U = SeedState::unsettled;

}  // namespace

TEST_CASE("a seed closes when the channel aperture reaches a tenth of d_ave, or its record ends") {
  const double d = 1e-3;  // d_ave 1 mm: closed at w_f <= 0.1 mm
  PointResult r;
  r.stages = {stage(5e6, 0.4, 2e-3), stage(10e6, 0.3, 0.101e-3), stage(15e6, 0.3, 0.09e-3),
              stage(20e6, 0.3, 0.2e-3)};  // reopened by the measurement's noise: still closed
  CHECK(seed_states(r, 4, d) == std::vector<SeedState>{O, O, C, C});
  CHECK(seed_states(r, 6, d) == std::vector<SeedState>{O, O, C, C, C, C});  // stopped early: closed
  r.stages[1].converged = false;
  r.stages[0].porosity = 0.0;  // outside the model's domain, not closed: unsettled
  CHECK(seed_states(r, 4, d) == std::vector<SeedState>{U, U, C, C});
  r.stages[2].converged = false;  // closure does not need convergence
  CHECK(seed_states(r, 4, d)[2] == C);
  PointResult faces_met;  // the faces touched over the pillar at the second stage
  faces_met.stages = {stage(5e6, 0.4, 2e-3)};
  CHECK(seed_states(faces_met, 3, d) == std::vector<SeedState>{O, C, C});
  CHECK(seed_states(PointResult{}, 2, d) == std::vector<SeedState>{C, C});
  CHECK(closed_aperture_fraction == 0.1);
  CHECK_THROWS_AS((void)seed_states(r, 3, d), std::invalid_argument);
}

TEST_CASE("a node is closed by a majority of closed seeds, open when its seeds are settled, else a hole") {
  CHECK(node_state({O, O, O}, 3) == NodeState::open);
  CHECK(node_state({O, O, C}, 3) == NodeState::open);  // the open seeds' mean, K > 0
  CHECK(node_state({O, C, C}, 3) == NodeState::closed);
  CHECK(node_state({C, C, U}, 3) == NodeState::closed);
  CHECK(node_state({O, C}, 2) == NodeState::open);  // a tie stays open
  CHECK(node_state({O, C, U}, 3) == NodeState::hole);
  CHECK(node_state({O, O, U}, 3) == NodeState::hole);  // unconverged: the only holes of a finished node
  CHECK(node_state({C, C}, 3) == NodeState::hole);     // a seed missing could tip it
  CHECK(node_state({O, O}, 3) == NodeState::hole);
  CHECK(node_state({}, 1) == NodeState::hole);
  CHECK(node_state({U}, 1) == NodeState::hole);
  CHECK(node_state({C}, 1) == NodeState::closed);
}
