#include "dem_engine/material_file.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace chanfrac::dem {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// One key of the format: where it goes in Material and which values it accepts.
struct KeySpec {
  const char* key;
  double Material::*field;
  double lo;
  bool lo_open;  ///< lo excluded
  double hi;
  bool hi_open;
  const char* unit;
  bool required = true;  ///< false: optional (the Material default stands)
};

constexpr std::array<KeySpec, 13> kKeys{{
    {"density", &Material::density, 0.0, true, kInf, true, "kg/m^3"},
    {"contact_modulus", &Material::contact_modulus, 0.0, true, kInf, true, "Pa"},
    {"kn_factor", &Material::kn_factor, 0.0, true, kInf, true, "-"},
    {"ks_factor", &Material::ks_factor, 0.0, false, kInf, true, "-"},
    {"friction", &Material::friction, 0.0, false, kInf, true, "-"},
    {"bond_modulus", &Material::bond_modulus, 0.0, false, kInf, true, "Pa"},
    {"bond_kn_factor", &Material::bond_kn_factor, 0.0, false, kInf, true, "-"},
    {"bond_ks_factor", &Material::bond_ks_factor, 0.0, false, kInf, true, "-"},
    {"bond_tensile_strength", &Material::bond_tensile_strength, 0.0, false, kInf, true, "Pa"},
    {"bond_shear_strength", &Material::bond_shear_strength, 0.0, false, kInf, true, "Pa"},
    {"bond_radius_multiplier", &Material::bond_radius_multiplier, 0.0, true, 1.0, false, "-"},
    {"youngs_modulus", &Material::youngs_modulus, 0.0, true, kInf, true, "Pa", false},
    {"poisson_ratio", &Material::poisson_ratio, -1.0, true, 0.5, true, "-", false},
}};

/// The one key with a word value: contact_model = linear | hertz-mindlin (quotes optional).
constexpr const char* kModelKey = "contact_model";

std::string range_text(const KeySpec& k) {
  std::ostringstream s;
  s << (k.lo_open ? "(" : "[") << k.lo << ", "
    << (std::isinf(k.hi) ? std::string("inf") : std::to_string(k.hi)) << (k.hi_open ? ")" : "]") << " "
    << k.unit;
  return s.str();
}

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

[[noreturn]] void fail(const std::string& src, std::size_t line, const std::string& what) {
  throw std::invalid_argument(src + ":" + std::to_string(line) + ": " + what);
}

struct Section {
  Material m;
  std::size_t line = 0;
  std::array<bool, kKeys.size()> seen{};
  bool model_seen = false;
};

void finish(const Section& s, const std::string& src) {
  const bool hertz = s.m.contact_model == ContactModel::kHertzMindlin;
  for (std::size_t k = 0; k < kKeys.size(); ++k) {
    const bool hertz_key =
        kKeys[k].field == &Material::youngs_modulus || kKeys[k].field == &Material::poisson_ratio;
    if (!s.seen[k] && (kKeys[k].required || (hertz && hertz_key))) {
      fail(src, s.line,
           "material '" + s.m.name + "': key '" + kKeys[k].key + "' is missing (allowed range " +
               range_text(kKeys[k]) +
               (kKeys[k].required ? "" : "; required with contact_model = hertz-mindlin") + ")");
    }
  }
  try {
    validate(s.m);
  } catch (const std::invalid_argument& e) {
    fail(src, s.line, e.what());
  }
}

/// contact_model value → model; throws with the allowed words.
void parse_model(std::string_view value, Section& cur, const std::string& src, std::size_t line) {
  if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
    value = value.substr(1, value.size() - 2);
  if (value == "linear") {
    cur.m.contact_model = ContactModel::kLinear;
  } else if (value == "hertz-mindlin") {
    cur.m.contact_model = ContactModel::kHertzMindlin;
  } else {
    fail(src, line,
         "key 'contact_model': value '" + std::string(value) + "' is not one of linear, hertz-mindlin");
  }
  if (cur.model_seen) fail(src, line, "key 'contact_model' given twice in material '" + cur.m.name + "'");
  cur.model_seen = true;
}

/// The file's text, refused above max_material_file_bytes (a device such as /dev/zero never ends).
std::string read_bounded_text(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::invalid_argument("material file '" + path + "' is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("material file '" + path + "' cannot be read");
  std::string text;
  std::array<char, 65536> buf{};
  while (in.read(buf.data(), buf.size()) || in.gcount() > 0) {
    text.append(buf.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_material_file_bytes)
      throw std::invalid_argument("material file '" + path + "' is larger than " +
                                  std::to_string(max_material_file_bytes >> 20) +
                                  " MiB (is it the right file?)");
  }
  return text;
}

}  // namespace

std::vector<Material> parse_materials(std::string_view text, const std::string& source_name) {
  std::vector<Material> out;
  Section cur;
  bool open = false;
  std::size_t line_no = 0;
  while (!text.empty()) {
    ++line_no;
    const auto nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    if (line.front() == '[') {
      if (line.back() != ']' || line.size() < 3)
        fail(source_name, line_no, "malformed section header, expected [name]");
      if (open) {
        finish(cur, source_name);
        out.push_back(cur.m);
      }
      cur = Section{};
      cur.m.name = std::string(trim(line.substr(1, line.size() - 2)));
      cur.line = line_no;
      for (const auto& m : out) {
        if (m.name == cur.m.name) fail(source_name, line_no, "material '" + cur.m.name + "' defined twice");
      }
      open = true;
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string_view::npos) fail(source_name, line_no, "expected 'key = value' or '[name]'");
    const std::string key(trim(line.substr(0, eq)));
    const std::string_view value = trim(line.substr(eq + 1));
    if (!open) fail(source_name, line_no, "key '" + key + "' before any [material] section");
    if (key == kModelKey) {
      parse_model(value, cur, source_name, line_no);
      continue;
    }
    std::size_t idx = kKeys.size();
    for (std::size_t k = 0; k < kKeys.size(); ++k) {
      if (key == kKeys[k].key) idx = k;
    }
    if (idx == kKeys.size()) {
      std::string names;
      for (const auto& k : kKeys) names += std::string(names.empty() ? "" : ", ") + k.key;
      names += std::string(", ") + kModelKey;
      fail(source_name, line_no, "unknown key '" + key + "' (known keys: " + names + ")");
    }
    const KeySpec& spec = kKeys[idx];
    if (cur.seen[idx])
      fail(source_name, line_no, "key '" + key + "' given twice in material '" + cur.m.name + "'");
    double v = 0.0;
    const auto res = std::from_chars(value.data(), value.data() + value.size(), v);
    if (res.ec != std::errc{} || res.ptr != value.data() + value.size()) {
      fail(source_name, line_no,
           "key '" + key + "': value '" + std::string(value) + "' is not a number (allowed range " +
               range_text(spec) + ")");
    }
    const bool ok = std::isfinite(v) && (spec.lo_open ? v > spec.lo : v >= spec.lo) &&
                    (spec.hi_open ? v < spec.hi : v <= spec.hi);
    if (!ok) {
      fail(source_name, line_no,
           "key '" + key + "' = " + std::string(value) + " is outside the allowed range " + range_text(spec));
    }
    cur.m.*(spec.field) = v;
    cur.seen[idx] = true;
  }
  if (open) {
    finish(cur, source_name);
    out.push_back(cur.m);
  }
  if (out.empty()) fail(source_name, line_no, "no [material] section found");
  return out;
}

std::vector<Material> load_materials(const std::string& path) {
  return parse_materials(read_bounded_text(path), path);
}

std::string format_materials(const std::vector<Material>& set, const std::string& header) {
  std::string out = header;
  const auto num = [](double v) {
    std::array<char, 32> buf{};
    const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    return std::string(buf.data(), r.ptr);
  };
  for (const Material& m : set) {
    out += "\n[" + m.name + "]\n";
    for (const KeySpec& k : kKeys) {
      if (!k.required && m.contact_model != ContactModel::kHertzMindlin) continue;
      out += std::string(k.key) + " = " + num(m.*(k.field)) + "\n";
    }
    if (m.contact_model != ContactModel::kLinear)
      out += std::string(kModelKey) + " = " + contact_model_name(m.contact_model) + "\n";
  }
  return out;
}

void save_materials(const std::string& path, const std::vector<Material>& set, const std::string& header) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::invalid_argument("material file '" + path + "' cannot be written");
  f << format_materials(set, header);
  f.close();
  if (!f) throw std::invalid_argument("material file '" + path + "' could not be written completely");
}

const Material& find_material(const std::vector<Material>& set, std::string_view name) {
  std::string names;
  for (const auto& m : set) {
    if (m.name == name) return m;
    names += (names.empty() ? "" : ", ") + m.name;
  }
  throw std::invalid_argument("material '" + std::string(name) + "' not found (available: " + names + ")");
}

}  // namespace chanfrac::dem
