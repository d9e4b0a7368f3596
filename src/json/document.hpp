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
#include <string>
#include <string_view>

namespace chanfrac::json {

/// A new document {"schema_version": v, "chanfrac_version": ..., "chanfrac_commit": ...}.
nlohmann::ordered_json document(int schema_version);

/// The document's text: two-space indent, ends with a newline.
std::string dump(const nlohmann::ordered_json& doc);

/// A number as JSON: the value, or null when it is not finite.
nlohmann::ordered_json number(double v);

/// Offset of the first byte of `s` that is not part of well-formed UTF-8 (RFC 3629: no overlong forms,
/// no surrogates, nothing above U+10FFFF), or std::string_view::npos when all of `s` is valid.
std::size_t invalid_utf8_at(std::string_view s);

}  // namespace chanfrac::json
