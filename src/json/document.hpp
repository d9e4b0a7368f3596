#pragma once
// The JSON document convention of every chanfrac output (`--format json`, cell.json, pillar.json,
// triaxial.json, ...; docs/formats.md): nlohmann::ordered_json objects that start with
//   "schema_version": the document's own format version (its owner's constant, raised when a field
//                     changes meaning or goes away),
//   "chanfrac_version", "chanfrac_commit": the tool that wrote it,
// numbers in shortest round-trip form (non-finite → null), and only valid UTF-8 text: readers reject
// invalid UTF-8 where it comes in (invalid_utf8_at), and dump() replaces any that slips through with
// U+FFFD, so the output always parses.
#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace chanfrac::json {

/// A new document {"schema_version": v, "chanfrac_version": ..., "chanfrac_commit": ...}.
nlohmann::ordered_json document(int schema_version);

/// The document's text: two-space indent, ends with a newline.
std::string dump(const nlohmann::ordered_json& doc);

/// A document written piece by piece, for outputs too large to hold (design on 100k wells): the header
/// members first, then arrays whose elements are written as they come, laid out byte for byte as
/// dump() lays out the whole document. Every write is checked: a failed write (disk full, closed pipe)
/// throws std::system_error "cannot write standard output" (or `what`), so a truncated document is never
/// reported as written. An unfinished writer writes nothing more; the caller's failure must then make
/// the exit code non-zero.
class StreamWriter {
 public:
  /// Writes "{" and the members of `header` (an object: usually document(v) plus run-level fields).
  StreamWriter(std::FILE* out, const nlohmann::ordered_json& header, std::string what = "standard output");
  /// Starts the array member `key`.
  void begin_array(std::string_view key);
  /// One element of the open array.
  void element(const nlohmann::ordered_json& value);
  void end_array();
  /// Closes the document ("}" and a newline) and flushes; throws if anything was not written.
  void finish();

 private:
  void write(std::string_view text);
  std::FILE* out_;
  std::string what_;
  bool has_members_ = false;
  bool has_elements_ = false;
};

/// A number as JSON: the value, or null when it is not finite.
nlohmann::ordered_json number(double v);

/// Offset of the first byte of `s` that is not part of well-formed UTF-8 (RFC 3629: no overlong forms,
/// no surrogates, nothing above U+10FFFF), or std::string_view::npos when all of `s` is valid.
std::size_t invalid_utf8_at(std::string_view s);

}  // namespace chanfrac::json
