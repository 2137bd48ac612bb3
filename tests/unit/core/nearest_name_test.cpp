#include "openpost/core/nearest_name.hpp"

#include <gtest/gtest.h>

#include <array>

namespace openpost {
namespace {

constexpr std::array<std::string_view, 6> kNames = {"ALTITO", "GDLAT", "GCLAT", "VELI", "VELR", "DYNP"};

TEST(NearestName, EditDistanceCountsEditsIgnoringCase) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("altito", "ALTITO"), 0u);
  EXPECT_EQ(edit_distance("ALTIT", "ALTITO"), 1u);     // deletion
  EXPECT_EQ(edit_distance("ALTIT@", "ALTITO"), 1u);    // substitution (the OCR slashed O)
  EXPECT_EQ(edit_distance("ATLITO", "ALTITO"), 1u);    // adjacent transposition
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);   // the textbook Levenshtein case
}

TEST(NearestName, SuggestsPlausibleMisspellings) {
  EXPECT_EQ(nearest_name("ALTIT", kNames), "ALTITO");
  EXPECT_EQ(nearest_name("gdlta", kNames), "GDLAT");
  EXPECT_EQ(nearest_name("VELX", kNames), "VELI");  // tie VELI/VELR: the earliest wins
  EXPECT_FALSE(nearest_name("THRUST", kNames).has_value());
  EXPECT_FALSE(nearest_name("", kNames).has_value());  // no one-letter name to reach in one edit
}

}  // namespace
}  // namespace openpost
