// SPDX-License-Identifier: BSD-3-Clause
// Likely misspellings: the edit distance between two words, and the closest of a set of names,
// so that a message about a key, a command or a config name can suggest the intended one.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace glidetrack {

/// Levenshtein distance: the fewest insertions, deletions and substitutions of one character
/// that turn a into b.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// Of `candidates`, the one closest to `word` by edit distance if it is a plausible
/// misspelling (distance at most a third of the longer length, at least 2); else empty.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace glidetrack
