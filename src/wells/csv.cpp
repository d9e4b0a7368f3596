// The text layer of the well reader (csv.hpp).
#include "wells/csv.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace chanfrac::wells::csv {

std::string trim(std::string_view s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return s;
}

bool split_csv(std::string_view line, std::vector<std::string>& cells) {
  cells.clear();
  std::string cur;
  bool quoted = false;
  bool was_quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          cur += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        cur += ch;
      }
    } else if (ch == '"') {
      quoted = true;
      was_quoted = true;
    } else if (ch == ',') {
      cells.push_back(was_quoted ? cur : trim(cur));
      cur.clear();
      was_quoted = false;
    } else {
      cur += ch;
    }
  }
  cells.push_back(was_quoted ? cur : trim(cur));
  return !quoted;
}

std::optional<double> to_number(const std::string& cell) {
  double v = 0.0;
  const char* first = cell.data();
  const char* last = cell.data() + cell.size();
  if (first != last && *first == '+') {
    ++first;
    if (first != last && (*first == '+' || *first == '-')) return std::nullopt;  // "+-0.2", "++1"
  }
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc{} || ptr != last || !std::isfinite(v)) return std::nullopt;
  return v;
}

void check_text(std::string_view text, const std::string& name) {
  const std::size_t cr = text.find('\r');
  if (cr != std::string_view::npos && text.find('\n') == std::string_view::npos && cr + 1 < text.size()) {
    throw std::runtime_error(name +
                             ": uses CR-only line endings (classic Mac OS); save it with LF or CRLF "
                             "line endings");
  }
  const std::size_t bom = text.find("\xEF\xBB\xBF", 1);
  if (bom != std::string_view::npos) {
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(bom), '\n');
    throw std::runtime_error(name + ":" + std::to_string(line) +
                             ": a byte-order mark (U+FEFF) inside the file, not at its start (were two files "
                             "joined?); remove it");
  }
}

std::string no_header(std::string_view text, const std::string& name) {
  if (text.empty()) return name + ": the file is empty (expected a header line naming the columns)";
  return name + ": no header line (the file holds only comments and blank lines)";
}

}  // namespace chanfrac::wells::csv
