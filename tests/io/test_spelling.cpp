// SPDX-License-Identifier: BSD-3-Clause
// Likely misspellings (io/spelling.h): the edit distance counts single-character edits, and a
// name is suggested only when it is close enough to be the one meant.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "glidetrack/io/spelling.h"

using namespace glidetrack;

TEST(Spelling, EditDistanceCountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("study", "stduy"), 2u);  // a swap is two substitutions
  EXPECT_EQ(edit_distance("control_period", "control_perid"), 1u);
  // Symmetric.
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{{"yoyo", "yo-yo"}, {"helix", "ellipse"}})
    EXPECT_EQ(edit_distance(a, b), edit_distance(b, a)) << a << " " << b;
}

TEST(Spelling, TheClosestNameIsSuggestedOnlyWhenItIsAPlausibleMisspelling) {
  const std::vector<std::string> names = {"benchmark", "simulate", "study", "tune"};
  EXPECT_EQ(closest_match("stduy", names), "study");
  EXPECT_EQ(closest_match("simulat", names), "simulate");
  EXPECT_EQ(closest_match("bench", names), "");  // four edits from "benchmark": more than a third of its length
  EXPECT_EQ(closest_match("xyz", names), "");
  EXPECT_EQ(closest_match("study", {}), "");
  // Ties keep the first candidate.
  EXPECT_EQ(closest_match("ab", {"aa", "bb"}), "aa");
}
