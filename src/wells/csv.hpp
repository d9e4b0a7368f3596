#pragma once
// The text layer of the well reader (wells.cpp): whole-file text checks, lines, CSV cells and strict
// numbers. No column knowledge.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace chanfrac::wells::csv {

/// `s` without leading and trailing white space.
std::string trim(std::string_view s);

/// `s` in ASCII lower case.
std::string lower(std::string s);

/// Split one CSV line into trimmed cells; double quotes group commas, "" inside quotes is a quote (a
/// quoted cell is kept as written). Returns false on an unterminated quote.
bool split_csv(std::string_view line, std::vector<std::string>& cells);

/// Strict number: the whole cell must be a finite decimal number (one leading '+' allowed, "+-0.2" not).
std::optional<double> to_number(const std::string& cell);

/// Problems of the file as a whole, before any line is parsed: CR-only line endings (the file would be
/// one line) and a byte-order mark after the start (concatenated files; it would join an id).
void check_text(std::string_view text, const std::string& name);

/// Why a file has no header line: empty, or only comments and blank lines.
std::string no_header(std::string_view text, const std::string& name);

/// The lines of a well file, one at a time: without the line end (LF or CRLF) and, on line 1, without a
/// UTF-8 byte-order mark. `number` is the 1-based number of the line last returned.
struct Lines {
  std::string_view text;
  std::size_t pos = 0;
  int number = 0;

  bool next(std::string_view& line) {
    if (pos > text.size()) return false;
    const std::size_t nl = text.find('\n', pos);
    line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = (nl == std::string_view::npos) ? text.size() + 1 : nl + 1;
    ++number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (number == 1 && line.size() >= 3 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
    return true;
  }
};

}  // namespace chanfrac::wells::csv
