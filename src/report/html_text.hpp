#pragma once
// Internal to the report library: HTML text escaping shared by the page's sections.
#include <string>

namespace chanfrac::report::detail {

/// s with &, <, > and " escaped for HTML text and attribute values.
inline std::string esc(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

}  // namespace chanfrac::report::detail
