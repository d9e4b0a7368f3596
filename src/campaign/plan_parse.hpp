#pragma once
// Inside plan parsing (plan.cpp, plan_parse.cpp; not a public header): the checked TOML access that
// names file:line, key and value in every error, and the parsers of the plan's sections.
#include <fmt/format.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "campaign/plan.hpp"
#include "model/mesh.hpp"

namespace chanfrac::campaign::plan_parse {

/// Error reporting with file:line and the offending key and value.
class Checker {
 public:
  explicit Checker(std::string source) : source_(std::move(source)) {}
  [[nodiscard]] const std::string& source() const { return source_; }

  [[noreturn]] void fail(const toml::node& at, const std::string& key, const std::string& problem) const {
    throw std::invalid_argument(
        fmt::format("{}:{}: {} = {} {}", source_, at.source().begin.line, key, show(at), problem));
  }
  [[noreturn]] void fail_missing(const toml::node& table, const std::string& key) const {
    throw std::invalid_argument(
        fmt::format("{}:{}: required key {} is missing", source_, table.source().begin.line, key));
  }

  /// Reject keys outside `allowed` (typos would otherwise be silently ignored).
  void only_keys(const toml::table& t, const std::string& prefix,
                 std::initializer_list<std::string_view> allowed) const {
    for (auto&& [k, v] : t) {
      if (std::find(allowed.begin(), allowed.end(), k.str()) == allowed.end()) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(v, prefix + std::string(k.str()), fmt::format("is not a known key (allowed: {})", list));
      }
    }
  }

  const toml::node& need(const toml::table& t, const std::string& prefix, std::string_view key) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) fail_missing(t, prefix + std::string(key));
    return *n;
  }

  const toml::table& table(const toml::node& n, const std::string& key) const {
    if (!n.is_table()) fail(n, key, "must be a table");
    return *n.as_table();
  }

  std::string string(const toml::node& n, const std::string& key, bool allow_empty = false) const {
    if (!n.is_string()) fail(n, key, "must be a string");
    std::string s = *n.value<std::string>();
    if (!allow_empty && s.empty()) fail(n, key, "must not be empty");
    return s;
  }

  double number(const toml::node& n, const std::string& key) const {
    if (!n.is_number()) fail(n, key, "must be a number");
    const double v = *n.value<double>();
    if (!std::isfinite(v)) fail(n, key, "must be finite");
    return v;
  }

  /// A number in (lo, hi] (or (lo, hi) when hi_open).
  double in_range(const toml::node& n, const std::string& key, double lo, double hi, bool hi_open,
                  std::string_view unit) const {
    const double v = number(n, key);
    if (!(v > lo) || (hi_open ? !(v < hi) : !(v <= hi))) {
      std::string range = fmt::format("({:.6g}, {:.6g}{}", lo, hi, hi_open ? ")" : "]");
      if (!unit.empty()) range.append(" ").append(unit);
      fail(n, key, "is outside the allowed range " + range);
    }
    return v;
  }

  /// A non-empty, strictly increasing list of numbers in (lo, hi] / (lo, hi).
  std::vector<double> increasing_list(const toml::node& n, const std::string& key, double lo, double hi,
                                      bool hi_open, std::string_view unit) const {
    if (!n.is_array()) fail(n, key, "must be an array of numbers");
    const toml::array& a = *n.as_array();
    if (a.empty()) fail(n, key, "must not be empty");
    std::vector<double> out;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string ki = fmt::format("{}[{}]", key, i);
      const double v = in_range(a[i], ki, lo, hi, hi_open, unit);
      if (!out.empty() && !(v > out.back())) {
        fail(a[i], ki,
             fmt::format("is not greater than {}[{}] = {} (values must be strictly increasing)", key, i - 1,
                         out.back()));
      }
      out.push_back(v);
    }
    return out;
  }

  static std::string show(const toml::node& n) {
    std::string s;
    if (n.is_number()) {
      s = fmt::format("{}", *n.value<double>());
    } else if (n.is_string()) {
      s = fmt::format("\"{}\"", *n.value<std::string>());
    } else {
      std::ostringstream os;
      n.visit([&os](auto&& v) { os << v; });
      s = os.str();
    }
    if (s.size() > 80) s = s.substr(0, 77) + "...";
    return s;
  }

 private:
  std::string source_;
};

/// The [meshes] table: label -> grain diameters (radius_* or diameter_* keys, mm).
std::vector<MeshClass> parse_catalogue(const Checker& c, const toml::table& cat);

/// Each [meshes] entry must be a catalogue mesh (model/mesh.hpp) whose grains are those of the plan's
/// grain_size reading; without a [meshes] table the catalogue under the reading is the plan's catalogue.
std::vector<MeshClass> check_catalogue(const Checker& c, const toml::table& root,
                                       std::vector<MeshClass> given, model::GrainSize reading);

/// axes.mesh: labels of the catalogue, fine to coarse.
std::vector<MeshClass> parse_mesh_axis(const Checker& c, const toml::node& n,
                                       const std::vector<MeshClass>& catalogue);

/// axes.stress_MPa: an increasing list or a range {start, step, max}.
std::vector<double> parse_stages_MPa(const Checker& c, const toml::node& n);

/// axes.seeds: a count (seeds 1..n) or a list of unique seeds.
std::vector<std::uint64_t> parse_seeds(const Checker& c, const toml::node& n);

/// A plan name fit for file names: letters, digits, '_', '-', '.'.
bool safe_name(const std::string& s);

/// grain_size, the [meshes] catalogue and the [axes] (mesh, concentration, modulus, tau, stages, seeds).
void parse_axes(const Checker& c, const toml::table& root, Plan& p);

/// max_memory_GB, trim_table, output_grid, output_per_mesh (after p.output is read).
void parse_output_options(const Checker& c, const toml::table& root, Plan& p);

/// [[priority]] entries, each value on its axis (after the axes are read).
void parse_priority(const Checker& c, const toml::table& root, Plan& p);

/// [resolution]: channel-cell keys checked with their line (dem_engine/channel_cell_config.hpp).
void parse_resolution(const Checker& c, const toml::table& root, Plan& p);

}  // namespace chanfrac::campaign::plan_parse
