// Test-only fake point runner (see fake_runner.hpp).
#include "fake_runner.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <thread>

namespace chanfrac::testing {

campaign::PointResult fake_result(const campaign::PointSpec& spec) {
  campaign::PointResult r;
  r.spec = spec;
  r.tau_actual = spec.tau * (1.0 + 1e-3 * std::sin(7.0 * spec.tau));
  const double d_ave = 0.5 * (spec.d_min_m + spec.d_max_m);
  const double jitter = 0.01 * std::sin(12.9898 * static_cast<double>(spec.seed) + 78.233 * spec.tau +
                                        3.1 * spec.concentration_kg_m2 + 1e-9 * spec.modulus_Pa);
  r.initial_bonds = std::round(1000.0 * spec.concentration_kg_m2 * (1.0 + jitter));
  double unconverged_above = std::numeric_limits<double>::infinity();
  if (auto it = spec.resolution.find("fake_unconverged_above_MPa"); it != spec.resolution.end()) {
    unconverged_above = std::get<double>(it->second) * 1e6;
  }
  double rock_failures_above = std::numeric_limits<double>::infinity();  // seed 2 only
  if (auto it = spec.resolution.find("fake_rock_failures_above_MPa");
      it != spec.resolution.end() && spec.seed == 2) {
    rock_failures_above = std::get<double>(it->second) * 1e6;
  }
  double closed_above = std::numeric_limits<double>::infinity();  // τ below 0.5 only, like a crushed pillar
  if (auto it = spec.resolution.find("fake_closed_above_MPa");
      it != spec.resolution.end() && spec.tau < 0.5) {
    closed_above = std::get<double>(it->second) * 1e6;
  }
  double solid_above = std::numeric_limits<double>::infinity();  // seed 1 at τ below 0.5 only
  if (auto it = spec.resolution.find("fake_solid_above_MPa");
      it != spec.resolution.end() && spec.tau < 0.5 && spec.seed == 1) {
    solid_above = std::get<double>(it->second) * 1e6;
  }
  const double lambda_scale = spec.modulus_Pa / 1e3;  // σ at which the "aperture" would halve
  for (double s : spec.stages_Pa) {
    if (s > closed_above) break;  // the plates met: the record ends, as in the channel cell
    campaign::StageRecord st;
    st.stress_Pa = s;
    st.porosity = (0.35 + 0.1 * std::exp(-s / 20e6) + 0.02 * spec.tau / (1.0 + spec.tau)) * (1.0 + jitter);
    if (s > solid_above) st.porosity = 0;
    st.channel_aperture_m = 6e-3 * spec.tau / (1.0 + spec.tau) / (1.0 + s / lambda_scale) * (1.0 + jitter);
    st.pillar_aperture_m = 6e-3 / (1.0 + 0.5 * s / lambda_scale) * (1.0 + jitter);
    st.pillar_height_m = st.pillar_aperture_m;
    st.pillar_radius_m = 5e-3 * (1.0 + 0.01 * s / 1e6 * d_ave / 1e-3);
    st.tensile_failures = std::floor(r.initial_bonds * 0.001 * s / 1e6);
    st.shear_failures = std::floor(r.initial_bonds * 0.0005 * s / 1e6);
    st.rock_tensile_failures = s > rock_failures_above ? std::floor(s / 10e6) : 0;  // cumulative, grows
    st.rock_shear_failures = s > rock_failures_above ? 1 : 0;
    st.unbalanced_ratio = 1e-5;
    st.steps = 1000.0 + s / 1e3;
    st.converged = s <= unconverged_above;
    r.stages.push_back(st);
  }
  r.wall_seconds = 0.001;
  return r;
}

campaign::PointRunner fake_runner(FakeOptions options) {
  return [options](const campaign::PointSpec& spec, const campaign::Progress& progress) {
    const std::string key = spec.key();
    if (!options.log_file.empty()) {
      const char* rank = std::getenv("OMPI_COMM_WORLD_RANK");
      const std::string line = key + " " + (rank != nullptr ? rank : "0") + "\n";
      const int fd = ::open(options.log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
      if (fd < 0) throw std::runtime_error("fake runner: cannot open log " + options.log_file);
      const ssize_t n = ::write(fd, line.data(), line.size());  // one O_APPEND write: lines never interleave
      ::close(fd);
      if (n != static_cast<ssize_t>(line.size())) throw std::runtime_error("fake runner: short log write");
    }
    constexpr int slices = 5;
    for (int i = 0; i < slices && options.sleep_ms > 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(options.sleep_ms / slices + 1));
      progress(static_cast<double>(i + 1) / slices, "sleeping");
    }
    if (key == options.fail_key) throw std::runtime_error("fake failure for " + key);
    return fake_result(spec);
  };
}

}  // namespace chanfrac::testing
