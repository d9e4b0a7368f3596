// Store: text point files written with write-fsync-rename, running markers, lookups.
#include "campaign/store.hpp"

#include "chanfrac_version.hpp"
#include "text/utc_time.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace chanfrac::campaign {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view magic = "chanfrac-point 2";
constexpr std::string_view columns =
    "stress_Pa porosity channel_aperture_m pillar_aperture_m pillar_height_m pillar_radius_m "
    "tensile_failures shear_failures rock_tensile_failures rock_shear_failures unbalanced_ratio steps "
    "converged";
// Format 1: no rock failure counts.
constexpr std::string_view magic_v1 = "chanfrac-point 1";
constexpr std::string_view columns_v1 =
    "stress_Pa porosity channel_aperture_m pillar_aperture_m pillar_height_m pillar_radius_m "
    "tensile_failures shear_failures unbalanced_ratio steps converged";
constexpr std::string_view point_suffix = ".point";
constexpr std::string_view marker_suffix = ".running";
constexpr std::string_view temp_tag = ".tmp-";

std::string num(double v) {
  std::array<char, 64> buf{};
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  if (ec != std::errc()) throw std::runtime_error("cannot format a number");
  return std::string(buf.data(), end);
}

double parse_num(std::string_view s, std::string_view what) {
  double v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) {
    throw std::runtime_error(fmt::format("{}: '{}' is not a number", what, s));
  }
  return v;
}

std::string escape(std::string_view s) {
  std::string out;
  for (char ch : s) {
    if (ch == '\\')
      out += "\\\\";
    else if (ch == '\n')
      out += "\\n";
    else if (ch == '\r')
      out += "\\r";
    else
      out += ch;
  }
  return out;
}

std::string unescape(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size()) {
      const char n = s[++i];
      out += n == 'n' ? '\n' : n == 'r' ? '\r' : n;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t end = s.find(sep, start);
    if (end == std::string_view::npos) {
      out.push_back(s.substr(start));
      break;
    }
    out.push_back(s.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

/// Sequential reader of "name value" lines.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  std::string_view next() {
    if (pos_ >= text_.size()) throw std::runtime_error(fmt::format("file ends after line {}", line_));
    const std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos)
      throw std::runtime_error(fmt::format("line {} is cut short", line_ + 1));
    std::string_view l = text_.substr(pos_, end - pos_);
    start_of_line_ = pos_;
    pos_ = end + 1;
    ++line_;
    return l;
  }
  /// The value of a line "name value".
  std::string_view field(std::string_view name) {
    const std::string_view l = next();
    if (l.substr(0, name.size()) != name || (l.size() > name.size() && l[name.size()] != ' ')) {
      throw std::runtime_error(
          fmt::format("line {}: expected '{}', found '{}'", line_, name, l.substr(0, 40)));
    }
    return l.size() > name.size() ? l.substr(name.size() + 1) : std::string_view{};
  }
  std::size_t start_of_line() const { return start_of_line_; }
  bool at_end() const { return pos_ == text_.size(); }
  int line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t start_of_line_ = 0;
  int line_ = 0;
};

std::string hex(std::uint64_t v) { return fmt::format("{:016x}", v); }

void throw_errno(const std::string& what, const fs::path& p) {
  throw std::system_error(errno, std::generic_category(), fmt::format("{} {}", what, p.string()));
}

void fsync_dir(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;  // best effort: some file systems do not allow opening directories
  ::fsync(fd);
  ::close(fd);
}

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

std::uint64_t fnv1a(std::string_view data, std::uint64_t h) {
  for (unsigned char ch : data) {
    h ^= ch;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::uint64_t spec_hash(const PointSpec& s) {
  // Hex-float text is exact and independent of locale and endianness.
  std::string canon = fmt::format("mesh={}\nd={:a},{:a}\nc={:a}\nE={:a}\ntau={:a}\nseed={}\nstages=", s.mesh,
                                  s.d_min_m, s.d_max_m, s.concentration_kg_m2, s.modulus_Pa, s.tau, s.seed);
  for (double st : s.stages_Pa) canon += fmt::format("{:a},", st);
  canon += fmt::format("\nmodel_revision={}", point_model_revision);
  canon += "\nresolution=" + resolution_hash_text(s.resolution);
  return fnv1a(canon);
}

std::string format_point(const StoredPoint& p) {
  std::string out;
  out += fmt::format("{}\nkey {}\nspec_hash {}\nplan {}\nstatus {}\n", magic, p.key, hex(p.spec_hash),
                     p.plan_name, p.status == PointStatus::ok ? "ok" : "failed");
  if (p.status == PointStatus::failed) out += fmt::format("message {}\n", escape(p.message));
  out += fmt::format("host {}\nfinished_utc {}\nbuild {}\nwall_seconds {}\n", p.host, p.finished_utc,
                     p.build.empty() ? "unknown" : p.build, num(p.result.wall_seconds));
  if (p.status == PointStatus::ok) {
    out += fmt::format("tau_actual {}\ninitial_bonds {}\nstages {}\ncolumns {}\n", num(p.result.tau_actual),
                       num(p.result.initial_bonds), p.result.stages.size(), columns);
    for (const StageRecord& r : p.result.stages) {
      out += fmt::format("{} {} {} {} {} {} {} {} {} {} {} {} {}\n", num(r.stress_Pa), num(r.porosity),
                         num(r.channel_aperture_m), num(r.pillar_aperture_m), num(r.pillar_height_m),
                         num(r.pillar_radius_m), num(r.tensile_failures), num(r.shear_failures),
                         num(r.rock_tensile_failures), num(r.rock_shear_failures), num(r.unbalanced_ratio),
                         num(r.steps), r.converged ? 1 : 0);
    }
  }
  out += fmt::format("end {}\n", hex(fnv1a(out)));
  return out;
}

StoredPoint parse_point(std::string_view text) {
  Lines in(text);
  const std::string_view first = in.next();
  const bool v1 = first == magic_v1;
  if (first != magic && !v1) {
    throw std::runtime_error(fmt::format("first line is not '{}' (or '{}')", magic, magic_v1));
  }
  StoredPoint p;
  p.key = std::string(in.field("key"));
  {
    const std::string_view h = in.field("spec_hash");
    auto [end, ec] = std::from_chars(h.data(), h.data() + h.size(), p.spec_hash, 16);
    if (ec != std::errc() || end != h.data() + h.size())
      throw std::runtime_error("spec_hash is not hexadecimal");
  }
  p.plan_name = std::string(in.field("plan"));
  const std::string_view status = in.field("status");
  if (status == "ok") {
    p.status = PointStatus::ok;
  } else if (status == "failed") {
    p.status = PointStatus::failed;
    p.message = unescape(in.field("message"));
  } else {
    throw std::runtime_error(fmt::format("unknown status '{}'", status));
  }
  p.host = std::string(in.field("host"));
  p.finished_utc = std::string(in.field("finished_utc"));
  p.build = v1 ? std::string("unknown") : std::string(in.field("build"));
  p.result.wall_seconds = parse_num(in.field("wall_seconds"), "wall_seconds");
  if (p.status == PointStatus::ok) {
    p.result.tau_actual = parse_num(in.field("tau_actual"), "tau_actual");
    p.result.initial_bonds = parse_num(in.field("initial_bonds"), "initial_bonds");
    const double n = parse_num(in.field("stages"), "stages");
    if (!(n >= 0 && n <= 1e6) || n != static_cast<double>(static_cast<std::size_t>(n))) {
      throw std::runtime_error("stage count is not a non-negative integer");
    }
    if (in.field("columns") != (v1 ? columns_v1 : columns))
      throw std::runtime_error("unexpected column list");
    const std::size_t ncol = v1 ? 11 : 13;
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
      const auto v = split(in.next(), ' ');
      if (v.size() != ncol)
        throw std::runtime_error(fmt::format("line {}: expected {} values", in.line(), ncol));
      StageRecord r;
      std::vector<double*> fields = {&r.stress_Pa,         &r.porosity,        &r.channel_aperture_m,
                                     &r.pillar_aperture_m, &r.pillar_height_m, &r.pillar_radius_m,
                                     &r.tensile_failures,  &r.shear_failures};
      if (v1) {
        r.rock_tensile_failures = r.rock_shear_failures = std::numeric_limits<double>::quiet_NaN();
      } else {
        fields.push_back(&r.rock_tensile_failures);
        fields.push_back(&r.rock_shear_failures);
      }
      fields.push_back(&r.unbalanced_ratio);
      fields.push_back(&r.steps);
      for (std::size_t j = 0; j < fields.size(); ++j)
        *fields[j] = parse_num(v[j], fmt::format("line {}", in.line()));
      const std::string_view conv = v[ncol - 1];
      if (conv != "0" && conv != "1")
        throw std::runtime_error(fmt::format("line {}: converged is not 0/1", in.line()));
      r.converged = conv == "1";
      p.result.stages.push_back(r);
    }
  }
  const std::string_view end = in.field("end");
  const std::size_t body = in.start_of_line();
  if (end != hex(fnv1a(text.substr(0, body)))) throw std::runtime_error("checksum mismatch");
  if (!in.at_end()) throw std::runtime_error("data after the end line");
  return p;
}

std::string host_name() {
  std::array<char, 256> buf{};
  if (::gethostname(buf.data(), buf.size() - 1) != 0) return "unknown";
  std::string h = buf.data();
  for (char& ch : h) {
    if (ch == ' ' || ch == '/' || ch == '\n') ch = '_';
  }
  return h;
}

fs::path Store::point_file(const std::string& key) const { return dir_ / (key + std::string(point_suffix)); }
fs::path Store::marker_file(const std::string& key) const {
  return dir_ / (key + std::string(marker_suffix));
}

void Store::write_atomic(const fs::path& target, const std::string& text, bool durable) const {
  if (before_write) before_write(target);
  const fs::path tmp = dir_ / fmt::format(".{}{}{}-{}", target.filename().string(), temp_tag, host_name(),
                                          static_cast<long>(::getpid()));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw_errno("cannot create", tmp);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;  // e.g. ENOSPC: leave no partial temporary behind
      ::close(fd);
      ::unlink(tmp.c_str());
      errno = err;
      throw_errno("cannot write", tmp);
    }
    done += static_cast<std::size_t>(n);
  }
  if (durable && ::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    errno = err;
    throw_errno("cannot fsync", tmp);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    errno = err;
    throw_errno("cannot close", tmp);
  }
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    errno = err;
    throw_errno("cannot rename onto", target);
  }
  if (durable) fsync_dir(dir_);
}

void Store::write_ok(const PointResult& result, const std::string& plan_name) const {
  StoredPoint p{.status = PointStatus::ok,
                .key = result.spec.key(),
                .spec_hash = spec_hash(result.spec),
                .plan_name = plan_name,
                .message = {},
                .host = host_name(),
                .finished_utc = text::utc_now(),
                .build = chanfrac::git_commit,
                .result = result};
  write_atomic(point_file(p.key), format_point(p), true);
}

void Store::write_failed(const PointSpec& spec, const std::string& plan_name,
                         const std::string& message) const {
  StoredPoint p{.status = PointStatus::failed,
                .key = spec.key(),
                .spec_hash = spec_hash(spec),
                .plan_name = plan_name,
                .message = message.empty() ? std::string("unknown error") : message,
                .host = host_name(),
                .finished_utc = text::utc_now(),
                .build = chanfrac::git_commit,
                .result = {}};
  write_atomic(point_file(p.key), format_point(p), true);
}

Lookup Store::lookup(const PointSpec& spec) const {
  Lookup out;
  const fs::path file = point_file(spec.key());
  std::ifstream in(file, std::ios::binary);
  if (!in) return out;  // missing
  std::ostringstream text;
  text << in.rdbuf();
  try {
    out.point = parse_point(text.str());
  } catch (const std::exception& e) {
    out.state = Lookup::State::torn;
    out.problem = fmt::format("{}: {}", file.string(), e.what());
    return out;
  }
  if (out.point.key != spec.key() || out.point.spec_hash != spec_hash(spec)) {
    out.state = Lookup::State::foreign;
    out.problem = fmt::format("{}: written for {} (spec hash {}), not this plan's point (spec hash {})",
                              file.string(), out.point.key, hex(out.point.spec_hash), hex(spec_hash(spec)));
    return out;
  }
  out.point.result.spec = spec;
  out.state = out.point.status == PointStatus::ok ? Lookup::State::ok : Lookup::State::failed;
  return out;
}

void Store::mark_running(const std::string& key) const {
  write_atomic(marker_file(key),
               fmt::format("pid {}\nhost {}\nstarted_utc {}\n", static_cast<long>(::getpid()), host_name(),
                           text::utc_now()),
               false);
}

void Store::clear_running(const std::string& key) const {
  std::error_code ec;
  fs::remove(marker_file(key), ec);
}

std::vector<RunningMarker> Store::running() const {
  std::vector<RunningMarker> out;
  const std::string here = host_name();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.' || !ends_with(name, marker_suffix)) continue;
    RunningMarker m;
    m.key = name.substr(0, name.size() - marker_suffix.size());
    std::ifstream in(entry.path());
    std::string field;
    while (in >> field) {
      if (field == "pid")
        in >> m.pid;
      else if (field == "host")
        in >> m.host;
      else if (field == "started_utc")
        in >> m.started_utc;
    }
    m.stale = m.host == here && m.pid > 0 && ::kill(static_cast<pid_t>(m.pid), 0) != 0 && errno == ESRCH;
    out.push_back(m);
  }
  return out;
}

std::size_t Store::remove_temporaries(bool other_hosts) const {
  const std::string here = host_name();
  std::size_t n = 0;
  std::error_code ec;
  std::vector<fs::path> doomed;
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    const std::string name = entry.path().filename().string();
    const std::size_t tag = name.rfind(temp_tag);
    if (name.empty() || name[0] != '.' || tag == std::string::npos) continue;
    // .<file>.tmp-<host>-<pid>: the host may itself hold '-', the pid follows the last one.
    const std::string owner = name.substr(tag + temp_tag.size());
    const std::size_t dash = owner.rfind('-');
    long pid = 0;
    if (dash != std::string::npos) {
      const char* b = owner.data() + dash + 1;
      const auto [end, err] = std::from_chars(b, owner.data() + owner.size(), pid);
      if (err != std::errc() || end != owner.data() + owner.size()) pid = 0;
    }
    const std::string host = dash == std::string::npos ? owner : owner.substr(0, dash);
    const bool gone =
        host == here ? (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) : other_hosts;
    if (gone) doomed.push_back(entry.path());
  }
  for (const auto& p : doomed) n += fs::remove(p, ec) ? 1 : 0;
  return n;
}

}  // namespace chanfrac::campaign
