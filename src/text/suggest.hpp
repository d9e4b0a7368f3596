#pragma once
// "Did you mean ...?" for names a user typed: subcommands, options, well-file columns. One home for the
// edit distance and the rule of what counts as close, used by the CLI and by the libraries' messages.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace chanfrac::text {

/// Optimal-string-alignment distance: the fewest single-character insertions, deletions, substitutions and
/// swaps of two neighbours that turn `a` into `b` ("desing" -> "design" is 1). Case-sensitive.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word` if it is close enough to be a typo: distance at most
/// max(1, |word| / 3) (a third of the letters wrong), or `word` is a prefix of exactly one candidate of
/// at least 3 letters ("cond" -> "conductivity"). Ties go to the earliest candidate. Nothing for an exact
/// match or an empty word.
std::optional<std::string> closest(std::string_view word, const std::vector<std::string>& candidates);

/// " (did you mean 'X'?)" for the closest candidate, or "" when none is close: ready to append to a message.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace chanfrac::text
