#pragma once
// One campaign run per store (issue 19, item 3): `campaign run` (and MPI rank 0 for its rank group) holds
// an exclusive flock(2) on <store>/.lock for the whole run. The file holds the holder's pid, host and
// start time, so a second run is refused with a message naming them. flock locks belong to the open file
// description: the kernel drops the lock when the holder exits, however it dies, so a killed run never
// leaves a stale lock. (On NFS, Linux maps flock onto byte-range locks, which the server arbitrates.)
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace chanfrac::campaign {

/// The store is locked by another live run: what the lock file says about the holder. An environment
/// problem (std::system_error, EWOULDBLOCK), not bad input.
class StoreBusy : public std::system_error {
 public:
  StoreBusy(const std::string& message, std::string holder);
  const std::string& holder() const { return holder_; }

 private:
  std::string holder_;
};

class StoreLock {
 public:
  /// Creates the store directory and takes the lock. wait = false: throws StoreBusy at once if another
  /// process holds it; wait = true: blocks until it is free. Other failures: std::system_error.
  explicit StoreLock(const std::filesystem::path& store_dir, bool wait = false);
  ~StoreLock();
  StoreLock(const StoreLock&) = delete;
  StoreLock& operator=(const StoreLock&) = delete;

  /// "pid 1234 on host node17 since 2026-12-17T12:00:00Z", the text the lock file holds.
  static std::string holder_text(const std::filesystem::path& store_dir);
  static std::filesystem::path file(const std::filesystem::path& store_dir) { return store_dir / ".lock"; }

 private:
  int fd_ = -1;
};

}  // namespace chanfrac::campaign
