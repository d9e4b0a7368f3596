// The JSON document convention (json/document.hpp): header fields, number form, UTF-8 check and the
// replacement that keeps every output parseable.
#include <doctest/doctest.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>

#include "chanfrac_version.hpp"
#include "json/document.hpp"

using namespace chanfrac;

TEST_CASE("a document starts with its schema version and the tool that wrote it") {
  const nlohmann::json doc = nlohmann::json::parse(json::dump(json::document(7)));
  CHECK(doc.at("schema_version") == 7);
  CHECK(doc.at("chanfrac_version") == chanfrac::version);
  CHECK(doc.at("chanfrac_commit") == chanfrac::git_commit);
  CHECK(json::dump(json::document(1)).back() == '\n');
}

TEST_CASE("numbers: shortest form that reads back to the same double; non-finite is null") {
  nlohmann::json doc = json::document(1);
  doc["a"] = json::number(0.1);
  doc["b"] = json::number(1.0 / 3.0);
  doc["c"] = json::number(std::numeric_limits<double>::quiet_NaN());
  doc["d"] = json::number(-std::numeric_limits<double>::infinity());
  doc["e"] = json::number(2.5e-300);
  const std::string text = json::dump(doc);
  CHECK(text.find("\"a\": 0.1,") != std::string::npos);  // not 0.10000000000000001
  CHECK(text.find("\"e\": 2.5e-300") != std::string::npos);
  const nlohmann::json back = nlohmann::json::parse(text);
  CHECK(back.at("b").get<double>() == 1.0 / 3.0);
  CHECK(back.at("c").is_null());
  CHECK(back.at("d").is_null());
}

TEST_CASE("invalid UTF-8 is found at its first byte") {
  using json::invalid_utf8_at;
  constexpr auto ok = std::string_view::npos;
  CHECK(invalid_utf8_at("plain ascii") == ok);
  CHECK(invalid_utf8_at("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80") == ok);  // é € 😀
  CHECK(invalid_utf8_at("ab\xFF") == 2);                                      // never valid
  CHECK(invalid_utf8_at("ab\xC3") == 2);                                      // truncated
  CHECK(invalid_utf8_at("\xC0\xAF") == 0);                                    // overlong '/'
  CHECK(invalid_utf8_at("\xE0\x80\xAF") == 0);                                // overlong
  CHECK(invalid_utf8_at("x\xED\xA0\x80") == 1);                               // surrogate U+D800
  CHECK(invalid_utf8_at("\xF4\x90\x80\x80") == 0);                            // above U+10FFFF
  CHECK(invalid_utf8_at("\xE2\x82") == 0);                                    // truncated in the middle
  CHECK(invalid_utf8_at("\xE2(\xAC") == 0);                                   // bad continuation
}

TEST_CASE("text that is not UTF-8 still gives a parseable document (U+FFFD)") {
  nlohmann::json doc = json::document(1);
  doc["label"] = std::string("well \xFF\xFE");
  const std::string text = json::dump(doc);
  const nlohmann::json back = nlohmann::json::parse(text);
  CHECK(back.at("label") == "well \xEF\xBF\xBD\xEF\xBF\xBD");
}

namespace {

/// What a StreamWriter wrote to a temporary file.
template <class Write>
std::string streamed(Write write) {
  std::FILE* f = std::tmpfile();
  REQUIRE(f != nullptr);
  write(f);
  std::rewind(f);
  std::string text;
  char buf[4096];
  for (std::size_t got = 0; (got = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, got);
  std::fclose(f);
  return text;
}

nlohmann::ordered_json element(int i) {
  return {{"id", "well " + std::to_string(i) + (i == 2 ? "\xFF" : "")},
          {"numbers", {json::number(0.1 * i), json::number(std::nan(""))}},
          {"nested", {{"empty", nlohmann::ordered_json::array()}, {"obj", nlohmann::ordered_json::object()}}},
          {"text", "line\nbreak \"quoted\""}};
}

}  // namespace

TEST_CASE("a streamed document is byte for byte the dump of the whole document") {
  nlohmann::ordered_json header = json::document(3);
  header["table"] = "t.h5";
  nlohmann::ordered_json whole = header;
  whole["wells"] = nlohmann::ordered_json::array();
  for (int i = 0; i < 4; ++i) whole["wells"].push_back(element(i));
  whole["rejected"] = nlohmann::ordered_json::array();
  const std::string text = streamed([&](std::FILE* f) {
    json::StreamWriter w(f, header);
    w.begin_array("wells");
    for (int i = 0; i < 4; ++i) w.element(element(i));
    w.end_array();
    w.begin_array("rejected");
    w.end_array();
    w.finish();
  });
  CHECK(text == json::dump(whole));
  CHECK(nlohmann::json::parse(text).at("wells").size() == 4);

  // An empty header and a single element.
  const nlohmann::ordered_json one = {{"a", nlohmann::ordered_json::array({element(1)})}};
  CHECK(streamed([&](std::FILE* f) {
          json::StreamWriter w(f, nlohmann::ordered_json::object());
          w.begin_array("a");
          w.element(element(1));
          w.end_array();
          w.finish();
        }) == json::dump(one));
}

TEST_CASE("a streamed document that cannot be written throws, never reports success") {
  std::FILE* full = std::fopen("/dev/full", "w");
  if (full == nullptr) {
    MESSAGE("/dev/full is not writable here: skipped");
    return;
  }
  bool threw = false;
  try {
    json::StreamWriter w(full, json::document(1), "the test stream");
    w.begin_array("wells");
    for (int i = 0; i < 1000; ++i) w.element(element(i));  // more than stdio's buffer
    w.end_array();
    w.finish();
  } catch (const std::system_error& e) {
    threw = true;
    CHECK(std::string(e.what()).find("cannot write the test stream") != std::string::npos);
    CHECK(e.code().value() == ENOSPC);
  }
  CHECK(threw);
  std::fclose(full);
}
