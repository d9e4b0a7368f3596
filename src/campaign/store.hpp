#pragma once
// The campaign store (DESIGN.md §8): one small text file per finished point, written atomically, so that
// a killed campaign loses at most the points in flight and a restart skips every finished point.
//
// <dir>/<key>.point       the finished point (status ok or failed), format below
// <dir>/<key>.running     marker while a process works on the point: pid, host, start time (UTC)
// <dir>/.<key>.point.tmp-<host>-<pid>   temporary, renamed onto <key>.point once complete and fsync'ed
// <dir>/.lock             held (flock) by the one run working on the store (store_lock.hpp)
//
// Point file format (UTF-8 text, one record per line, numbers in shortest round-trip form):
//   chanfrac-point 2
//   key m20-40_c8_E32_t0.75_s1
//   spec_hash 9f3c0a1b2c3d4e5f          FNV-1a 64 of everything that determines the result (see spec_hash)
//   plan default                        plan name (informative)
//   status ok                           or "failed"
//   message <text>                      failed only; '\' and newlines escaped as \\ \n \r
//   host node17
//   finished_utc 2026-12-12T06:30:00Z
//   build 5c736857fb39                  git commit of the chanfrac that computed it (format 2)
//   wall_seconds 12.5
//   tau_actual 0.7502
//   initial_bonds 12345
//   stages 24
//   columns stress_Pa porosity channel_aperture_m pillar_aperture_m pillar_height_m pillar_radius_m
//           tensile_failures shear_failures rock_tensile_failures rock_shear_failures
//           unbalanced_ratio steps converged                                     (one line)
//   <stages rows of 13 space-separated values; converged is 0 or 1>
//   end 0123456789abcdef                FNV-1a 64 of every byte before this line
// Format 1 (written before the rock-plate failure counts were recorded) is still read: the same lines
// with 11 columns, no rock_* ones; its rock failure counts read as NaN (unknown). Every format-1 file
// predates point_model_revision 2, so in a campaign it looks up as foreign (recomputed); reading it is
// for inspecting old stores (tools, tests).
// A file that does not parse, lacks the end line or fails its checksum is "torn"; one whose key or
// spec_hash differs from the plan's point is "foreign". Both are recomputed by `campaign run`.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "campaign/point.hpp"

namespace chanfrac::campaign {

/// FNV-1a 64-bit hash of `data` (continuing from `h`).
std::uint64_t fnv1a(std::string_view data, std::uint64_t h = 0xcbf29ce484222325ULL);

/// Hash of everything in the spec that determines the DEM result: mesh label and diameters, concentration,
/// E, nominal τ, seed, stages, the resolution map (exact binary values) and point_model_revision.
std::uint64_t spec_hash(const PointSpec& spec);

enum class PointStatus { ok, failed };

/// One point as read back from the store.
struct StoredPoint {
  PointStatus status = PointStatus::ok;
  std::string key;
  std::uint64_t spec_hash = 0;
  std::string plan_name;
  std::string message;  ///< why the point failed (status failed)
  std::string host;
  std::string finished_utc;
  std::string build;   ///< git commit of the computing binary; "unknown" in format 1
  PointResult result;  ///< result.spec is not stored; the reader fills it from the plan
};

/// Serialise a stored point into the file format above.
std::string format_point(const StoredPoint& p);
/// Parse a point file. Throws std::runtime_error describing the first problem (torn file).
StoredPoint parse_point(std::string_view text);

/// A "running" marker.
struct RunningMarker {
  std::string key;
  long pid = 0;
  std::string host;
  std::string started_utc;
  bool stale = false;  ///< on this host and the process no longer exists
};

/// What the store holds for a point.
struct Lookup {
  enum class State { missing, ok, failed, torn, foreign } state = State::missing;
  StoredPoint point;    ///< valid for ok and failed (result.spec filled from the queried spec)
  std::string problem;  ///< why a file is torn or foreign
};

class Store {
 public:
  /// Does not touch the file system; create() makes the directory.
  explicit Store(std::filesystem::path dir) : dir_(std::move(dir)) {}
  void create() const { std::filesystem::create_directories(dir_); }
  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path point_file(const std::string& key) const;
  std::filesystem::path marker_file(const std::string& key) const;

  /// Record a finished point (atomic: temporary file, fsync, rename, fsync of the directory).
  void write_ok(const PointResult& result, const std::string& plan_name) const;
  /// Record a point whose runner threw.
  void write_failed(const PointSpec& spec, const std::string& plan_name, const std::string& message) const;

  Lookup lookup(const PointSpec& spec) const;

  void mark_running(const std::string& key) const;
  void clear_running(const std::string& key) const;
  /// All running markers in the directory.
  std::vector<RunningMarker> running() const;
  /// Delete temporaries whose writer is gone, read from their names (.<file>.tmp-<host>-<pid>): those of
  /// this host whose process no longer exists, and with `other_hosts` (the caller holds the store lock
  /// and none of its own ranks has started writing) those of every other host. A live writer's
  /// temporary is never touched. Returns how many were removed.
  std::size_t remove_temporaries(bool other_hosts = false) const;

  /// Test seam (fault injection): called with the target before every write; may throw, e.g. a
  /// std::system_error(ENOSPC) to act as a full disk.
  std::function<void(const std::filesystem::path&)> before_write;

 private:
  void write_atomic(const std::filesystem::path& target, const std::string& text, bool durable) const;
  std::filesystem::path dir_;
};

/// This machine's host name.
std::string host_name();

}  // namespace chanfrac::campaign
