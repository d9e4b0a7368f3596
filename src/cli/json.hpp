#pragma once
// Minimal JSON writing helpers for `--format json` (no JSON library among the chosen dependencies).
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <string_view>

namespace chanfrac::cli {

/// JSON string literal with escapes.
inline std::string json_str(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20) {
          out += fmt::format("\\u{:04x}", static_cast<int>(ch));
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

/// JSON number (shortest round-trip form); non-finite values become null.
inline std::string json_num(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "null"; }

}  // namespace chanfrac::cli
