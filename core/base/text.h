#pragma once
// Small text helpers for messages: a printable excerpt of untrusted text, and the "did you
// mean" suggestion for a misspelt name (JSON keys, options, generator parameters).

#include <string>
#include <string_view>
#include <vector>

namespace davit {

/// At most `maxChars` characters of `text` with every byte outside printable ASCII replaced by
/// '?', and "..." when shortened: safe to put into a one-line message.
std::string printable(std::string_view text, std::size_t maxChars = 40);

/// The candidate closest to `word` (Levenshtein distance, case-insensitive), or "" when none is
/// close: the distance must be at most max(2, length / 3) of the longer of the two.
std::string closestName(std::string_view word, const std::vector<std::string>& candidates);

/// ASCII lower case ("GDF" -> "gdf").
std::string toLower(std::string_view text);

/// "a, b, c" (at most `max` names, then ", ...").
std::string joinNames(const std::vector<std::string>& names, std::size_t max = 20);

/// A number for messages: "%.6g" ("1e+999" can not occur: callers pass finite or ±inf/nan,
/// which are printed as inf / nan).
std::string formatNumber(double value);

} // namespace davit
