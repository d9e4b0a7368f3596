// JSON document header, text and UTF-8 check (document.hpp).
#include "json/document.hpp"

#include <cerrno>
#include <cmath>
#include <nlohmann/json.hpp>
#include <system_error>
#include <utility>

#include "chanfrac_version.hpp"

namespace chanfrac::json {

nlohmann::ordered_json document(int schema_version) {
  nlohmann::ordered_json doc = nlohmann::ordered_json::object();
  doc["schema_version"] = schema_version;
  doc["chanfrac_version"] = chanfrac::version;
  doc["chanfrac_commit"] = chanfrac::git_commit;
  return doc;
}

std::string dump(const nlohmann::ordered_json& doc) {
  return doc.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

namespace {

std::string text_of(const nlohmann::ordered_json& v) {
  return v.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

/// `text` (a dump) nested `depth` levels deep: every line after the first indented by 2 × depth spaces
/// (JSON text has no raw newline inside a string, so every newline is layout).
std::string nested(const std::string& text, std::size_t depth) {
  const std::string pad(2 * depth, ' ');
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (const char c : text) {
    out += c;
    if (c == '\n') out += pad;
  }
  return out;
}

}  // namespace

StreamWriter::StreamWriter(std::FILE* out, const nlohmann::ordered_json& header, std::string what)
    : out_(out), what_(std::move(what)) {
  std::string head = text_of(header);  // "{}" or "{\n  ...\n}"
  has_members_ = head.size() > 2;
  head.resize(has_members_ ? head.size() - 2 : 1);  // drop the closing "\n}" (or "}")
  write(head);
}

void StreamWriter::begin_array(std::string_view key) {
  write(std::string(has_members_ ? "," : "") + "\n  " + text_of(nlohmann::ordered_json(std::string(key))) +
        ": [");
  has_members_ = true;
  has_elements_ = false;
}

void StreamWriter::element(const nlohmann::ordered_json& value) {
  write(std::string(has_elements_ ? "," : "") + "\n    " + nested(text_of(value), 2));
  has_elements_ = true;
}

void StreamWriter::end_array() { write(has_elements_ ? "\n  ]" : "]"); }

void StreamWriter::finish() {
  write(has_members_ ? "\n}\n" : "}\n");
  errno = 0;
  if (std::fflush(out_) != 0 || std::ferror(out_) != 0)
    throw std::system_error(errno != 0 ? errno : EIO, std::generic_category(), "cannot write " + what_);
}

void StreamWriter::write(std::string_view text) {
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), out_) != text.size() || std::ferror(out_) != 0)
    throw std::system_error(errno != 0 ? errno : EIO, std::generic_category(), "cannot write " + what_);
}

nlohmann::ordered_json number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

std::size_t invalid_utf8_at(std::string_view s) {
  std::size_t i = 0;
  const auto byte = [&s](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  while (i < s.size()) {
    const unsigned char b = byte(i);
    std::size_t n = 0;                   // continuation bytes
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the first continuation byte
    if (b < 0x80) {
      ++i;
      continue;
    } else if (b >= 0xC2 && b <= 0xDF) {
      n = 1;
    } else if (b >= 0xE0 && b <= 0xEF) {
      n = 2;
      if (b == 0xE0) lo = 0xA0;  // overlong
      if (b == 0xED) hi = 0x9F;  // surrogates
    } else if (b >= 0xF0 && b <= 0xF4) {
      n = 3;
      if (b == 0xF0) lo = 0x90;  // overlong
      if (b == 0xF4) hi = 0x8F;  // above U+10FFFF
    } else {
      return i;
    }
    if (i + n >= s.size()) return i;  // truncated sequence
    for (std::size_t k = 1; k <= n; ++k) {
      const unsigned char c = byte(i + k);
      const unsigned char l = k == 1 ? lo : 0x80, h = k == 1 ? hi : 0xBF;
      if (c < l || c > h) return i;
    }
    i += n + 1;
  }
  return std::string_view::npos;
}

}  // namespace chanfrac::json
