#pragma once
// Helpers for the report tests (with report_setup.hpp, the one home of their setup): the synthetic axes and
// response, output folders, read files, check PNG and SVG structure, parse the figure CSVs and their
// conditions and the gnuplot scripts' bar labels. Free of the libraries' headers beyond the surrogate, so
// the CLI tests (tests/cli) can use it without linking the report library.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "support/synthetic_table.hpp"
#include "surrogate/interpolator.hpp"

namespace report_checks {

/// An empty output directory of a report test under the build tree.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(CHANFRAC_BINARY_DIR) / "tests" / "report_out" / name;
  std::filesystem::remove_all(d);
  return d;
}

/// The report tests' synthetic axes: 3 meshes × 3 concentrations × 3 moduli × 6 τ × 5 stresses.
inline chanfrac::surrogate::Axes report_axes() {
  chanfrac::surrogate::Axes a;
  a.mesh = chanfrac::testing::paper_meshes();
  a.concentration_kg_m2 = {6.0, 8.0, 10.0};
  a.modulus_Pa = {24e9, 32e9, 40e9};
  a.tau = {0.2, 0.5, 0.8, 1.2, 2.0, 3.0};
  a.stress_Pa = {5e6, 15e6, 25e6, 41.4e6, 55e6};
  return a;
}

/// plausible_response with a channel that sags more at small τ (wide cells) so that K(τ) peaks inside the
/// τ range at moderate and high stress: w_f = pillar aperture × (1 − 0.2 s / ((E/32 GPa)(0.1 + τ))),
/// s = σ / 50 MPa. Invented numbers, for exercising the optimum search only.
inline double peaked_response(chanfrac::surrogate::Field f, const chanfrac::surrogate::Mesh& m, double c,
                              double E, double tau, double sigma) {
  using chanfrac::surrogate::Field;
  if (f != Field::channel_aperture) return chanfrac::testing::plausible_response(f, m, c, E, tau, sigma);
  const double pillar = chanfrac::testing::plausible_response(Field::pillar_aperture, m, c, E, tau, sigma);
  const double sag = 0.2 * (sigma / 50e6) / ((E / 32e9) * (0.1 + tau));
  return pillar * (1.0 - std::min(sag, 0.9));
}

/// The labels of the first `set ytics (...)` of a gnuplot script (a bar chart's first panel), in order.
inline std::vector<std::string> first_ytics(const std::string& gp) {
  std::vector<std::string> out;
  const auto at = gp.find("set ytics (");
  if (at == std::string::npos) return out;
  const auto end = gp.find('\n', at);
  for (auto q = gp.find('\'', at); q != std::string::npos && q < end;) {
    const auto close = gp.find('\'', q + 1);
    std::string label = gp.substr(q + 1, close - q - 1);
    for (std::size_t p; (p = label.find("%%")) != std::string::npos;) label.erase(p, 1);
    out.push_back(label);
    q = gp.find('\'', close + 1);
  }
  return out;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(p, ec);
  if (ec) return {};
  std::string out(static_cast<std::size_t>(size), '\0');
  std::ifstream f(p, std::ios::binary);
  f.read(out.data(), static_cast<std::streamsize>(size));
  return out;
}

struct PngInfo {
  bool signature = false;
  bool ihdr = false;
  std::uint32_t width = 0, height = 0;
};

/// PNG: 8-byte signature, then the IHDR chunk (length 13) with big-endian width and height.
inline PngInfo png_info(const std::string& bytes) {
  PngInfo info;
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  if (bytes.size() < 24) return info;
  info.signature = true;
  for (int i = 0; i < 8; ++i)
    info.signature = info.signature && static_cast<unsigned char>(bytes[i]) == sig[i];
  const auto u32 = [&bytes](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  info.ihdr = u32(8) == 13 && bytes.compare(12, 4, "IHDR") == 0;
  info.width = u32(16);
  info.height = u32(20);
  return info;
}

/// A light well-formedness check of an SVG document: tags balance (ignoring <?…?>, <!…> and
/// self-closing tags) and the root element is <svg>.
inline bool svg_well_formed(const std::string& s, std::string& why) {
  std::vector<std::string> stack;
  std::string root;
  std::size_t i = 0;
  while ((i = s.find('<', i)) != std::string::npos) {
    if (s.compare(i, 4, "<!--") == 0) {
      const auto e = s.find("-->", i);
      if (e == std::string::npos) return why = "unterminated comment", false;
      i = e + 3;
      continue;
    }
    if (s.compare(i, 9, "<![CDATA[") == 0) {
      const auto e = s.find("]]>", i);
      if (e == std::string::npos) return why = "unterminated CDATA", false;
      i = e + 3;
      continue;
    }
    const auto e = s.find('>', i);
    if (e == std::string::npos) return why = "unterminated tag", false;
    const std::string tag = s.substr(i + 1, e - i - 1);
    i = e + 1;
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      const std::string name = tag.substr(1, tag.find_first_of(" \t\n>") - 1);
      if (stack.empty() || stack.back() != name) return why = "mismatched </" + name + ">", false;
      stack.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (root.empty()) root = name;
    if (tag.back() != '/') stack.push_back(name);
  }
  if (!stack.empty()) return why = "unclosed <" + stack.back() + ">", false;
  if (root != "svg") return why = "root element is <" + root + ">", false;
  return true;
}

/// The query of a figure CSV row's condition columns, mesh by label, coordinates as written.
inline chanfrac::surrogate::Query exact_query(const std::map<std::string, std::string>& r) {
  return {r.at("mesh"),
          std::stod(r.at("concentration_kg_m2")),
          std::stod(r.at("modulus_GPa")) * 1e9,
          std::nullopt,
          std::stod(r.at("tau")),
          std::stod(r.at("closure_stress_MPa")) * 1e6};
}

/// CSV with a header row; fields may be double-quoted. Each row maps column name → text.
inline std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& p) {
  const std::string text = slurp(p);
  std::vector<std::vector<std::string>> lines;
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"')
        field += '"', ++i;
      else if (ch == '"')
        quoted = false;
      else
        field += ch;
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      fields.push_back(field), field.clear();
    } else if (ch == '\n') {
      fields.push_back(field), field.clear();
      lines.push_back(fields), fields.clear();
    } else {
      field += ch;
    }
  }
  std::vector<std::map<std::string, std::string>> rows;
  if (lines.empty()) return rows;
  for (std::size_t r = 1; r < lines.size(); ++r) {
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < lines[0].size() && c < lines[r].size(); ++c) row[lines[0][c]] = lines[r][c];
    row["#columns"] = std::to_string(lines[r].size());
    rows.push_back(row);
  }
  return rows;
}

}  // namespace report_checks
