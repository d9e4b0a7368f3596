// "Did you mean": the edit distance against hand-counted cases and the typo rule's edges.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "text/suggest.hpp"

using chanfrac::text::closest;
using chanfrac::text::did_you_mean;
using chanfrac::text::edit_distance;

TEST_CASE("edit distance: insertions, deletions, substitutions and swapped neighbours count one each") {
  CHECK(edit_distance("", "") == 0);
  CHECK(edit_distance("design", "design") == 0);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("abc", "") == 3);
  CHECK(edit_distance("desing", "design") == 1);   // swap
  CHECK(edit_distance("desgn", "design") == 1);    // deletion
  CHECK(edit_distance("deesign", "design") == 1);  // insertion
  CHECK(edit_distance("dexign", "design") == 1);   // substitution
  CHECK(edit_distance("kitten", "sitting") == 3);  // the textbook case
  CHECK(edit_distance("ca", "abc") == 3);          // optimal string alignment (not full Damerau: 2)
  CHECK(edit_distance("table", "tabel") == edit_distance("tabel", "table"));
}

TEST_CASE("closest: a typo within a third of the letters, else a unique prefix, else nothing") {
  const std::vector<std::string> commands{"design", "conductivity", "table", "report", "campaign", "dem"};
  CHECK(closest("desing", commands) == "design");
  CHECK(closest("tabel", commands) == "table");
  CHECK(closest("cond", commands) == "conductivity");  // prefix of one command
  CHECK(closest("de", commands) == "dem");             // one letter missing
  CHECK_FALSE(closest("xy", commands));
  CHECK_FALSE(closest("design", commands));  // exact: nothing to suggest
  CHECK_FALSE(closest("", commands));
  CHECK_FALSE(closest("xyzzy", commands));
  // Limit max(1, |word| / 3): "dsgn" (4 letters, limit 1) is 2 edits from "design": no suggestion.
  CHECK_FALSE(closest("dsgn", commands));
  CHECK(closest("--tabel", {"--table", "--format"}) == "--table");
  CHECK_FALSE(closest("camp", {"campaign", "campfire"}));  // ambiguous prefix
  CHECK(closest("tpye", {"id", "type", "mesh"}) == "type");
}

TEST_CASE("did_you_mean is ready to append to a message") {
  CHECK(did_you_mean("desing", {"design"}) == " (did you mean 'design'?)");
  CHECK(did_you_mean("zzz", {"design"}).empty());
}
