#pragma once
// Helpers for the campaign tests: scratch directories, a small plan, table comparison, child processes.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "surrogate/table.hpp"

namespace chanfrac::testing {

namespace fs = std::filesystem;

/// A fresh directory under the build tree, removed first if it exists.
inline fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(CHANFRAC_BINARY_DIR) / "test-scratch" / "campaign" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

inline void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A 2 mesh × 1 c × 2 E × 3 τ × 2 seed plan (24 points, 5 stages) writing into `dir`.
inline std::string small_plan(const fs::path& dir, const std::string& extra_resolution = "") {
  return "name = \"small\"\n"
         "output = \"" +
         (dir / "table.h5").string() +
         "\"\n"
         "store = \"" +
         (dir / "store").string() +
         "\"\n"
         "rock_model = \"fake rock\"\n"
         "geometry = \"fake cell\"\n"
         "[meshes.\"40/70\"]\nradius_min_mm = 0.21\nradius_max_mm = 0.42\n"
         "[meshes.\"20/40\"]\nradius_min_mm = 0.42\nradius_max_mm = 0.84\n"
         "[axes]\n"
         "mesh = [\"40/70\", \"20/40\"]\n"
         "concentration_kg_m2 = [8]\n"
         "modulus_GPa = [24, 32]\n"
         "tau = [0.3, 0.75, 1.2]\n"
         "stress_MPa = { start = 10, step = 10, max = 50 }\n"
         "seeds = 2\n"
         "[resolution]\nrock.radius_mm = 0.5\n" +
         extra_resolution;
}

/// The small plan written into a fresh scratch directory `name`, storing and writing there; returns the plan
/// file (its directory is the test's work directory).
inline fs::path small_plan_file(const std::string& name) {
  const fs::path dir = scratch(name);
  const fs::path file = dir / "small.toml";
  write_file(file, small_plan(dir));
  return file;
}

/// Environment for `mpirun -np 2 --oversubscribe` in a test: root allowed (CI containers), more ranks than
/// cores allowed.
inline const std::map<std::string, std::string>& mpirun_env() {
  static const std::map<std::string, std::string> env{{"OMPI_ALLOW_RUN_AS_ROOT", "1"},
                                                      {"OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1"},
                                                      {"OMPI_MCA_rmaps_base_oversubscribe", "1"}};
  return env;
}

/// The `mpirun` the tests start ranks with (CAMPAIGN_MPIRUN, set by CMake to MPIEXEC_EXECUTABLE), and the
/// one guard of every test that starts ranks: empty when the ranks can be started, otherwise why not (this
/// build has no MPI, or the machine no mpirun), for the test to report and return.
inline std::string mpirun_path() {
#ifdef CAMPAIGN_MPIRUN
  return CAMPAIGN_MPIRUN;
#else
  return {};
#endif
}

inline std::string mpi_skip_reason() {
#ifndef CHANFRAC_HAVE_MPI
  return "built without MPI (CHANFRAC_WITH_MPI=OFF)";
#else
  const std::string mpirun = mpirun_path();
  if (mpirun.empty() || !fs::exists(mpirun)) return "mpirun not found";
  return {};
#endif
}

inline bool same_double(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

inline bool same_doubles(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_double(a[i], b[i])) return false;
  return true;
}

/// The schema-3 parts (closed mask, per-seed values, conventional grid): nullptr if equal.
inline const char* schema3_difference(const surrogate::Table& a, const surrogate::Table& b) {
  for (std::size_t i = 0; i < a.valid.size(); ++i)
    if (a.is_closed(i) != b.is_closed(i)) return "closed mask differs";
  if (a.per_seed.seeds != b.per_seed.seeds || a.per_seed.state != b.per_seed.state)
    return "per-seed states differ";
  for (std::size_t f = 0; f < surrogate::field_count; ++f)
    if (!same_doubles(a.per_seed.values[f], b.per_seed.values[f])) return "per-seed values differ";
  if (a.conventional.has_value() != b.conventional.has_value()) return "one table has a conventional grid";
  if (!a.conventional) return nullptr;
  const surrogate::ConventionalGrid &x = *a.conventional, &y = *b.conventional;
  if (x.axes.tau != y.axes.tau) return "conventional tau differs";
  if (!same_doubles(x.porosity, y.porosity) || !same_doubles(x.thickness, y.thickness) ||
      !same_doubles(x.porosity_spread, y.porosity_spread) ||
      !same_doubles(x.thickness_spread, y.thickness_spread))
    return "conventional values differ";
  if (x.valid != y.valid || x.closed != y.closed || x.seeds != y.seeds || x.seed_state != y.seed_state)
    return "conventional masks differ";
  if (!same_doubles(x.seed_porosity, y.seed_porosity) || !same_doubles(x.seed_thickness, y.seed_thickness))
    return "conventional per-seed values differ";
  return nullptr;
}

/// Empty if the tables hold the same axes, values, spread, mask, seeds and provenance (creation time
/// excepted), compared exactly; otherwise the first difference.
inline std::string table_difference(const surrogate::Table& a, const surrogate::Table& b) {
  if (a.axes.shape() != b.axes.shape()) return "shapes differ";
  for (std::size_t i = 0; i < a.axes.mesh.size(); ++i) {
    if (a.axes.mesh[i].label != b.axes.mesh[i].label || a.axes.mesh[i].d_ave_m != b.axes.mesh[i].d_ave_m) {
      return "mesh axis differs";
    }
  }
  if (a.axes.concentration_kg_m2 != b.axes.concentration_kg_m2) return "concentration axis differs";
  if (a.axes.modulus_Pa != b.axes.modulus_Pa) return "modulus axis differs";
  if (a.axes.tau != b.axes.tau) return "tau axis differs";
  if (a.axes.stress_Pa != b.axes.stress_Pa) return "stress axis differs";
  for (std::size_t f = 0; f < surrogate::field_count; ++f) {
    for (std::size_t i = 0; i < a.values[f].size(); ++i) {
      if (!same_double(a.values[f][i], b.values[f][i])) {
        return std::string("field ") + surrogate::field_name(static_cast<surrogate::Field>(f)) + " node " +
               std::to_string(i);
      }
      if (!same_double(a.spread[f][i], b.spread[f][i])) return "spread differs at node " + std::to_string(i);
    }
  }
  if (a.valid != b.valid) return "valid mask differs";
  if (a.seeds != b.seeds) return "seed counts differ";
  if (schema3_difference(a, b) != nullptr) return schema3_difference(a, b);
  if (a.provenance.plan_text != b.provenance.plan_text ||
      a.provenance.rock_model != b.provenance.rock_model || a.provenance.geometry != b.provenance.geometry ||
      a.provenance.git_commit != b.provenance.git_commit ||
      a.provenance.generator_version != b.provenance.generator_version) {
    return "provenance differs";
  }
  return {};
}

/// fork + exec `argv` with extra environment variables; stdout/stderr go to `log`. Returns the pid.
inline pid_t spawn(const std::vector<std::string>& argv, const fs::path& log,
                   const std::map<std::string, std::string>& env = {}) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (const auto& [k, v] : env) ::setenv(k.c_str(), v.c_str(), 1);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  return pid;
}

/// Wait for a child; returns its exit code, or 128 + signal if it was killed.
inline int wait_child(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

/// Run to completion; returns the exit code.
inline int run_child(const std::vector<std::string>& argv, const fs::path& log,
                     const std::map<std::string, std::string>& env = {}) {
  return wait_child(spawn(argv, log, env));
}

/// Lines of a file, or none if it does not exist.
inline std::vector<std::string> lines(const fs::path& p) {
  std::vector<std::string> out;
  std::ifstream in(p);
  for (std::string l; std::getline(in, l);) {
    if (!l.empty()) out.push_back(l);
  }
  return out;
}

/// First word of every line of a fake-runner log: the computed keys.
inline std::vector<std::string> logged_keys(const fs::path& p) {
  std::vector<std::string> out;
  for (const auto& l : lines(p)) out.push_back(l.substr(0, l.find(' ')));
  return out;
}

/// Keys of the finished point files in a store directory.
inline std::vector<std::string> stored_keys(const fs::path& store) {
  std::vector<std::string> out;
  if (!fs::is_directory(store)) return out;
  for (const auto& e : fs::directory_iterator(store)) {
    const std::string n = e.path().filename().string();
    if (n.size() > 6 && n[0] != '.' && n.substr(n.size() - 6) == ".point")
      out.push_back(n.substr(0, n.size() - 6));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace chanfrac::testing
