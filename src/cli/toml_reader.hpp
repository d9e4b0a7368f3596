#pragma once
// Checked reading of the `chanfrac dem triaxial` and `dem pillar` TOML configs: every error is a
// UserError naming the file, the line, the key and the allowed values or range (closed ranges [lo, hi]).
// The channel-cell config has its own key table (campaign/cell_config.hpp), shared with campaign plans.
#include <fmt/core.h>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "commands.hpp"

namespace chanfrac::cli {

class TomlReader {
 public:
  TomlReader(const toml::table& root, std::string source) : root_(root), source_(std::move(source)) {}

  [[nodiscard]] const std::string& source() const { return source_; }

  [[noreturn]] void fail(const toml::node& at, const std::string& key, const std::string& problem) const {
    throw UserError{fmt::format("{}:{}: {} {}", source_, at.source().begin.line, key, problem)};
  }

  void only_keys(const toml::table& t, const std::string& prefix,
                 std::initializer_list<std::string_view> allowed) const {
    for (auto&& [k, v] : t) {
      bool ok = false;
      for (auto a : allowed) ok = ok || a == k.str();
      if (!ok) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(v, prefix + std::string(k.str()), fmt::format("is not a known key (allowed: {})", list));
      }
    }
  }

  [[nodiscard]] const toml::table* section(std::string_view name) const {
    const toml::node* n = root_.get(name);
    if (n == nullptr) return nullptr;
    if (!n->is_table()) fail(*n, std::string(name), "must be a table");
    return n->as_table();
  }

  /// Number at `key` of `t` if present, checked against [lo, hi].
  [[nodiscard]] std::optional<double> number(const toml::table* t, const std::string& prefix,
                                             std::string_view key, double lo, double hi) const {
    if (t == nullptr) return std::nullopt;
    const toml::node* n = t->get(key);
    if (n == nullptr) return std::nullopt;
    const std::string name = prefix + std::string(key);
    if (!n->is_number()) fail(*n, name, "must be a number");
    const double v = *n->value<double>();
    if (!(v >= lo && v <= hi))
      fail(*n, name, fmt::format("= {} is outside the allowed range [{}, {}]", v, lo, hi));
    return v;
  }

  /// As number(), and the value must be a whole number: a count, a seed or a step limit is never
  /// truncated ("seed = 1.5" is an error, not seed 1).
  [[nodiscard]] std::optional<double> whole_number(const toml::table* t, const std::string& prefix,
                                                   std::string_view key, double lo, double hi) const {
    const std::optional<double> v = number(t, prefix, key, lo, hi);
    if (v && *v != std::floor(*v))
      fail(*t->get(key), prefix + std::string(key), fmt::format("= {} must be a whole number", *v));
    return v;
  }

  [[nodiscard]] std::optional<bool> boolean(const toml::table* t, const std::string& prefix,
                                            std::string_view key) const {
    if (t == nullptr) return std::nullopt;
    const toml::node* n = t->get(key);
    if (n == nullptr) return std::nullopt;
    if (!n->is_boolean()) fail(*n, prefix + std::string(key), "must be true or false");
    return *n->value<bool>();
  }

  [[nodiscard]] std::optional<std::string> string(const toml::table* t, std::string_view key) const {
    if (t == nullptr) return std::nullopt;
    const toml::node* n = t->get(key);
    if (n == nullptr) return std::nullopt;
    if (!n->is_string()) fail(*n, std::string(key), "must be a string");
    return *n->value<std::string>();
  }

  /// The material file named by `materials` at the top level (default ../materials/paper.mat), a
  /// relative path taken relative to the config file's directory.
  [[nodiscard]] std::string material_file() const {
    std::filesystem::path mat = string(&root_, "materials").value_or("../materials/paper.mat");
    if (mat.is_relative()) mat = std::filesystem::path(source_).parent_path() / mat;
    return mat.string();
  }

 private:
  const toml::table& root_;
  std::string source_;
};

}  // namespace chanfrac::cli
