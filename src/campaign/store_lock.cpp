// StoreLock: flock on <store>/.lock, holder recorded in the file.
#include "campaign/store_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>

#include "campaign/store.hpp"
#include "text/utc_time.hpp"

namespace chanfrac::campaign {
namespace fs = std::filesystem;

StoreBusy::StoreBusy(const std::string& message, std::string holder)
    : std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again), message),
      holder_(std::move(holder)) {}

std::string StoreLock::holder_text(const fs::path& store_dir) {
  std::ifstream in(file(store_dir));
  std::string pid, host, since, word;
  while (in >> word) {
    if (word == "pid") in >> pid;
    if (word == "host") in >> host;
    if (word == "started_utc") in >> since;
  }
  if (pid.empty()) return "a process that has not written its name yet";
  return fmt::format("pid {} on host {} since {}", pid, host, since);
}

StoreLock::StoreLock(const fs::path& store_dir, bool wait) {
  fs::create_directories(store_dir);
  const fs::path f = file(store_dir);
  fd_ = ::open(f.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::system_error(errno, std::generic_category(), "cannot open the store lock " + f.string());
  int rc = 0;
  while ((rc = ::flock(fd_, LOCK_EX | (wait ? 0 : LOCK_NB))) != 0 && errno == EINTR) {
  }
  if (rc != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK) {
      const std::string holder = holder_text(store_dir);
      throw StoreBusy(fmt::format("store {} is in use by another campaign run ({}); wait for it to finish or "
                                  "stop it (its lock file is {})",
                                  store_dir.string(), holder, f.string()),
                      holder);
    }
    throw std::system_error(err, std::generic_category(), "cannot lock the store " + f.string());
  }
  const std::string me = fmt::format("pid {}\nhost {}\nstarted_utc {}\n", static_cast<long>(::getpid()),
                                     host_name(), text::utc_now());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw std::system_error(err, std::generic_category(), "cannot write the store lock " + f.string());
  }
}

StoreLock::~StoreLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock; the file stays (removing it would race a waiter)
}

}  // namespace chanfrac::campaign
