// Issue 19 items 3, 7 and 8: one run per store (a second run is refused, naming the holder; nothing is
// computed twice or lost), temporaries removed only when their writer is gone, a store failure (ENOSPC)
// lets the workers in flight store their points, and MPI says why before it aborts every rank.
// Tests wait on events in the store (a marker appearing), never on a wall-clock budget; the deadlines
// below are only a safety net against a hung child.
#include <doctest/doctest.h>
#include <sys/mount.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <set>
#include <string>
#include <system_error>
#include <thread>

#include "campaign/plan.hpp"
#include "campaign/runner.hpp"
#include "campaign/store.hpp"
#include "campaign/store_lock.hpp"
#include "campaign_test_util.hpp"
#include "fake_runner.hpp"

using namespace chanfrac;
using namespace chanfrac::campaign;
namespace fs = std::filesystem;

namespace {

const std::string driver = CAMPAIGN_DRIVER;

/// Wait (safety net: 120 s) until `ready()` holds or the child `pid` exits.
template <class F>
bool wait_for(F&& ready, pid_t pid) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!ready()) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

bool has_marker(const fs::path& store) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(store, ec))
    if (e.path().extension() == ".running") return true;
  return false;
}

/// A pid that is certainly not running: a child that has exited and been reaped.
long dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  testing::wait_child(pid);
  return pid;
}

}  // namespace

TEST_CASE("a second run on a store in use is refused, naming the holder; no point computed twice or lost") {
  const fs::path plan = testing::small_plan_file("lock-two-runs");
  const fs::path dir = plan.parent_path();
  const Plan p = load_plan(plan);
  const pid_t a = testing::spawn(
      {driver, plan.string(), "--jobs", "2", "--sleep-ms", "60", "--log", (dir / "logA").string()},
      dir / "outA.txt");
  REQUIRE_MESSAGE(wait_for([&] { return has_marker(p.store); }, a), testing::read_file(dir / "outA.txt"));
  const int rb = testing::run_child({driver, plan.string(), "--jobs", "2", "--log", (dir / "logB").string()},
                                    dir / "outB.txt");
  const std::string out_b = testing::read_file(dir / "outB.txt");
  INFO(out_b);
  CHECK(rb == 3);  // an environment problem, not bad input (2)
  CHECK(out_b.find("in use by another campaign run") != std::string::npos);
  CHECK(out_b.find("pid " + std::to_string(a)) != std::string::npos);
  CHECK(out_b.find("host " + host_name()) != std::string::npos);
  REQUIRE(testing::wait_child(a) == 0);
  const auto keys_a = testing::logged_keys(dir / "logA");
  CHECK(testing::logged_keys(dir / "logB").empty());
  CHECK(keys_a.size() == 24);
  CHECK(std::set<std::string>(keys_a.begin(), keys_a.end()).size() == 24);
  CHECK(testing::stored_keys(p.store).size() == 24);
  // The lock is the kernel's: once A has exited, a new run takes it at once (nothing left to compute).
  CHECK(testing::run_child({driver, plan.string(), "--log", (dir / "logC").string()}, dir / "outC.txt") == 0);
  CHECK(testing::logged_keys(dir / "logC").empty());
}

TEST_CASE("StoreLock: exclusive, names its holder, released on destruction") {
  const fs::path store = testing::scratch("lock-unit") / "store";
  {
    const StoreLock held(store);
    CHECK(StoreLock::holder_text(store).find("pid " + std::to_string(::getpid())) != std::string::npos);
    // flock is per open file description: a second lock from this process conflicts too.
    CHECK_THROWS_AS(StoreLock(store, false), StoreBusy);
  }
  CHECK_NOTHROW(StoreLock(store, false));
}

TEST_CASE("start-up removes only the temporaries whose writer is gone") {
  const fs::path plan = testing::small_plan_file("lock-temporaries");
  const Plan p = load_plan(plan);
  const Store store(p.store);
  store.create();
  const std::string here = host_name();
  const fs::path live = p.store / (".m20-40_x.point.tmp-" + here + "-" + std::to_string(::getpid()));
  const fs::path dead = p.store / (".m20-40_y.point.tmp-" + here + "-" + std::to_string(dead_pid()));
  const fs::path other = p.store / ".m20-40_z.point.tmp-some-other-host-42";
  for (const auto& f : {live, dead, other}) testing::write_file(f, "partial");
  CHECK(store.remove_temporaries(false) == 1);
  CHECK(fs::exists(live));
  CHECK_FALSE(fs::exists(dead));
  CHECK(fs::exists(other));
  // A whole run (which holds the lock, so other hosts' temporaries are stale) keeps the live writer's.
  REQUIRE(testing::run_child({driver, plan.string()}, plan.parent_path() / "out.txt") == 0);
  CHECK(fs::exists(live));
  CHECK_FALSE(fs::exists(other));
}

TEST_CASE("ENOSPC while storing a point: the workers in flight store theirs, no finished point is lost") {
  const fs::path dir = testing::scratch("enospc");
  const Plan plan = parse_plan(testing::small_plan(dir), (dir / "small.toml").string());
  Store store(plan.store);
  store.create();
  std::atomic<int> point_writes{0};
  std::atomic<bool> failed_once{false};
  store.before_write = [&](const fs::path& target) {
    if (target.extension() != ".point") return;
    if (++point_writes == 3 && !failed_once.exchange(true))
      throw std::system_error(ENOSPC, std::generic_category(), "cannot write " + target.string());
  };
  const fs::path log = dir / "log";
  const auto points = expand(plan);
  std::string message;
  try {
    run_pool(points, testing::fake_runner({.sleep_ms = 30, .log_file = log.string(), .fail_key = {}}), store,
             plan.name, 3, 0, 1, nullptr);
    FAIL("run_pool did not report the store failure");
  } catch (const std::system_error& e) {
    CHECK(e.code().value() == ENOSPC);
    message = e.what();
  }
  INFO(message);
  CHECK(message.find("stored on a second attempt") != std::string::npos);
  auto computed = testing::logged_keys(log);
  std::sort(computed.begin(), computed.end());
  CHECK(computed.size() < points.size());  // the run stopped
  CHECK(computed.size() >= 3);             // the failing point and the two in flight
  CHECK(testing::stored_keys(plan.store) == computed);
  for (const PointSpec& s : points) {
    const auto l = store.lookup(s);
    CHECK((l.state == Lookup::State::ok || l.state == Lookup::State::missing));
  }
}

TEST_CASE("a full disk (a small tmpfs) stops the run with an environment error; stored points stay intact") {
  const fs::path dir = testing::scratch("tmpfs");
  const fs::path mnt = dir / "mnt";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=256k") != 0) {
    MESSAGE("cannot mount a tmpfs here (needs root / CAP_SYS_ADMIN): skipped");
    return;
  }
  struct Unmount {
    fs::path at;
    ~Unmount() { ::umount2(at.c_str(), MNT_DETACH); }
  } unmount{mnt};
  std::string text = testing::small_plan(dir);
  const std::string from = "store = \"" + (dir / "store").string() + "\"";
  text.replace(text.find(from), from.size(), "store = \"" + (mnt / "store").string() + "\"");
  const fs::path plan = dir / "small.toml";
  testing::write_file(plan, text);
  fs::create_directories(mnt / "store");
  {
    // Fill the file system, then free room for a few point files.
    std::ofstream ballast(mnt / "ballast", std::ios::binary);
    const std::string block(4096, 'x');
    while (ballast.write(block.data(), block.size())) {
    }
  }
  fs::resize_file(mnt / "ballast", fs::file_size(mnt / "ballast") - 6 * 4096);
  const int rc = testing::run_child({driver, plan.string(), "--jobs", "2"}, dir / "out.txt");
  const std::string out = testing::read_file(dir / "out.txt");
  INFO(out);
  CHECK(rc == 3);
  CHECK(out.find("No space left on device") != std::string::npos);
  const Plan p = load_plan(plan);
  const Store store(p.store);
  std::size_t ok = 0;
  for (const PointSpec& s : expand(p)) {
    const auto l = store.lookup(s);
    CHECK((l.state == Lookup::State::ok || l.state == Lookup::State::missing));
    ok += l.state == Lookup::State::ok ? 1 : 0;
  }
  CHECK(ok > 0);
  CHECK(ok < 24);
  // No partial temporary is left on the full disk.
  for (const auto& e : fs::directory_iterator(p.store))
    CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
}

// Issue 19 item 7: rank 0's set-up failure reached the user only as "MPI_ABORT was invoked ... errorcode 3".
TEST_CASE("an MPI set-up failure says why before every rank is aborted") {
  if (const std::string why = testing::mpi_skip_reason(); !why.empty()) {
    MESSAGE(why << ": skipped");
    return;
  }
  const std::string mpirun = testing::mpirun_path();
  const fs::path plan = testing::small_plan_file("mpi-abort");
  const fs::path dir = plan.parent_path();
  const Plan p = load_plan(plan);
  const StoreLock held(p.store);  // this test process holds the store: rank 0 cannot take it
  const auto& env = testing::mpirun_env();
  const int rc = testing::run_child({mpirun, "-np", "2", "--oversubscribe", driver, plan.string()},
                                    dir / "out.txt", env);
  const std::string out = testing::read_file(dir / "out.txt");
  INFO(out);
  CHECK(rc != 0);
  CHECK(out.find("in use by another campaign run") != std::string::npos);
  CHECK(out.find("pid " + std::to_string(::getpid())) != std::string::npos);
  CHECK(testing::stored_keys(p.store).empty());

  // A store that cannot even be created (its parent is a regular file): the reason comes first.
  const fs::path blocker = dir / "not-a-dir";
  testing::write_file(blocker, "x");
  std::string text = testing::read_file(plan);
  const std::string from = "store = \"" + (dir / "store").string() + "\"";
  text.replace(text.find(from), from.size(), "store = \"" + (blocker / "store").string() + "\"");
  testing::write_file(dir / "blocked.toml", text);
  const int rc2 =
      testing::run_child({mpirun, "-np", "2", "--oversubscribe", driver, (dir / "blocked.toml").string()},
                         dir / "out2.txt", env);
  const std::string out2 = testing::read_file(dir / "out2.txt");
  INFO(out2);
  CHECK(rc2 != 0);
  CHECK(out2.find("aborting:") != std::string::npos);
  CHECK(out2.find("Not a directory") != std::string::npos);
}
