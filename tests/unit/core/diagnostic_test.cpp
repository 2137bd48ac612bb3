#include "openpost/core/diagnostic.hpp"

#include <gtest/gtest.h>

namespace openpost {
namespace {

constexpr MessageSpec kUnknownName{"UNKNOWN_NAME", Severity::error, "unknown variable '{}'"};
constexpr MessageSpec kUnusedName{"UNUSED_NAME", Severity::warning, "'{}' is set but never used"};

TEST(Diagnostic, BuiltOnceFromTheCatalog) {
  Diagnostic d = make_diagnostic(kUnknownName, "ALTIT");
  d.loc = {"case6.deck", 4, 17};
  d.key_path = "$GENDAT (event 1)";
  d.expected = "a variable of the dictionary (openpost vars)";
  d.suggestion = "did you mean 'ALTITO'?";
  EXPECT_EQ(d.id, "UNKNOWN_NAME");
  EXPECT_EQ(d.message, "unknown variable 'ALTIT'");
  EXPECT_EQ(format_diagnostic(d),
            "case6.deck:4:17: error: $GENDAT (event 1): unknown variable 'ALTIT' [UNKNOWN_NAME]\n"
            "    expected: a variable of the dictionary (openpost vars)\n"
            "    hint: did you mean 'ALTITO'?");
}

TEST(Diagnostic, WithoutLocationOrHints) {
  const Diagnostic d = make_diagnostic(kUnusedName, "PRNC");
  EXPECT_EQ(format_diagnostic(d), "warning: 'PRNC' is set but never used [UNUSED_NAME]");
}

TEST(Diagnostic, CollectionCountsOnlyErrors) {
  Diagnostics all;
  EXPECT_TRUE(all.empty());
  all.add(make_diagnostic(kUnusedName, "PRNC"));
  EXPECT_FALSE(all.has_errors());
  all.add(make_diagnostic(kUnknownName, "X"));
  all.add(make_diagnostic(kUnknownName, "Y"));
  EXPECT_TRUE(all.has_errors());
  EXPECT_EQ(all.error_count(), 2u);
  EXPECT_EQ(all.items().size(), 3u);
  EXPECT_EQ(all.items()[1].message, "unknown variable 'X'");
}

TEST(Diagnostic, ErrorCarriesTheFormattedText) {
  const DiagnosticError e(make_diagnostic(kUnknownName, "Z"));
  EXPECT_STREQ(e.what(), "error: unknown variable 'Z' [UNKNOWN_NAME]");
  EXPECT_EQ(e.diagnostic().id, "UNKNOWN_NAME");
}

}  // namespace
}  // namespace openpost
