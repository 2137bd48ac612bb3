#pragma once
// The catalog of syntax messages of the deck reader (STYLE.md P10, DECK.md section 1).
// Identifiers are stable: tests, the tests/decks/bad corpus and users rely on them. Each entry's
// format arguments are listed above it, and its `...Expected` text (the diagnostic's "expected:"
// line) follows it. `kSyntaxMessages` feeds docs/messages.md.

#include <array>
#include <string_view>

#include "openpost/core/diagnostic.hpp"

namespace openpost::input {

// {0} the text (its first line, shortened)
inline constexpr MessageSpec kSyntaxTextOutsideGroup{
    "SYNTAX_TEXT_OUTSIDE_GROUP", Severity::error, "text outside a group: {0}"};
inline constexpr std::string_view kSyntaxTextOutsideGroupExpected =
    "only blanks, comments (! ...) and groups ($NAME ... $END) outside a group";

// {0} the terminator as written
inline constexpr MessageSpec kSyntaxEndOutsideGroup{
    "SYNTAX_END_OUTSIDE_GROUP", Severity::error, "{0} closes a group, but no group is open"};
inline constexpr std::string_view kSyntaxEndOutsideGroupExpected =
    "a group opener ($NAME or &NAME) before its end";

// {0} group name
inline constexpr MessageSpec kSyntaxUnterminatedGroup{
    "SYNTAX_UNTERMINATED_GROUP", Severity::error, "group ${0} is not closed before the end of the file"};
inline constexpr std::string_view kSyntaxUnterminatedGroupExpected = "the group's end: $END, &END, $ or /";

// {0} the new group's name, {1} the open group's name, {2} the line where it opens
inline constexpr MessageSpec kSyntaxGroupInsideGroup{
    "SYNTAX_GROUP_INSIDE_GROUP", Severity::error,
    "group ${0} opens before group ${1} (line {2}) is closed"};
inline constexpr std::string_view kSyntaxGroupInsideGroupExpected =
    "the open group's end ($END, &END, $ or /) before the next group";

// {0} what was found
inline constexpr MessageSpec kSyntaxExpectedName{
    "SYNTAX_EXPECTED_NAME", Severity::error, "expected a variable name, found {0}"};
inline constexpr std::string_view kSyntaxExpectedNameExpected =
    "an assignment (NAME = value) or the group's end ($END, &END, $ or /)";

// {0} the word
inline constexpr MessageSpec kSyntaxBadName{
    "SYNTAX_BAD_NAME", Severity::error, "'{0}' is not a valid name"};
inline constexpr std::string_view kSyntaxBadNameExpected =
    "a name: a letter, then letters, digits or underscores";

// {0} the variable, {1} what was found
inline constexpr MessageSpec kSyntaxExpectedEquals{
    "SYNTAX_EXPECTED_EQUALS", Severity::error, "expected '=' after {0}, found {1}"};
inline constexpr std::string_view kSyntaxExpectedEqualsExpected =
    "NAME = value, NAME(4) = value or NAME(2,3) = value";

// {0} the variable, {1} what was found
inline constexpr MessageSpec kSyntaxBadSubscript{
    "SYNTAX_BAD_SUBSCRIPT", Severity::error, "bad subscript of {0}: found {1}"};
inline constexpr std::string_view kSyntaxBadSubscriptExpected =
    "positive integers in parentheses, separated by commas: NAME(4) or NAME(2,3)";

// {0} the variable, {1} what was found
inline constexpr MessageSpec kSyntaxExpectedValue{
    "SYNTAX_EXPECTED_VALUE", Severity::error, "expected a value for {0}, found {1}"};
inline constexpr std::string_view kSyntaxExpectedValueExpected =
    "a value: a number, 'string', .TRUE. or .FALSE.";

// {0} the variable
inline constexpr MessageSpec kSyntaxEmptyValue{
    "SYNTAX_EMPTY_VALUE", Severity::error,
    "empty value for {0}: a comma follows '=' or another comma"};
inline constexpr std::string_view kSyntaxEmptyValueExpected =
    "a value before each comma (Fortran null values are not supported)";

// {0} the word, {1} why: "is malformed", "is outside the range of a double", ...
inline constexpr MessageSpec kSyntaxBadNumber{
    "SYNTAX_BAD_NUMBER", Severity::error, "'{0}' {1}"};
inline constexpr std::string_view kSyntaxBadNumberExpected =
    "an integer (12, -3) or a real (1.5, .5, 5., -2.5E+2, 1.5D3) of magnitude below 1.8E308";

// {0} the count and '*' as written, {1} why
inline constexpr MessageSpec kSyntaxBadRepeat{
    "SYNTAX_BAD_REPEAT", Severity::error, "bad repeat count '{0}': {1}"};
inline constexpr std::string_view kSyntaxBadRepeatExpected =
    "a positive integer, '*' and a value, without blanks: 3*0.0, 2*'A', 2*T";

// {0} the word
inline constexpr MessageSpec kSyntaxBadLogical{
    "SYNTAX_BAD_LOGICAL", Severity::error, "'{0}' is not a logical value"};
inline constexpr std::string_view kSyntaxBadLogicalExpected = ".TRUE., .FALSE., .T., .F., T or F";

// {0} the string as written (shortened)
inline constexpr MessageSpec kSyntaxUnterminatedString{
    "SYNTAX_UNTERMINATED_STRING", Severity::error, "string {0} is not closed before the end of the line"};
inline constexpr std::string_view kSyntaxUnterminatedStringExpected =
    "the closing quote on the same line; a quote inside is written twice: 'IT''S'";

// {0} the character: '#', U+0007, 'Ä' (U+00C4), or 0xC3 for a byte that is not UTF-8
inline constexpr MessageSpec kSyntaxBadCharacter{
    "SYNTAX_BAD_CHARACTER", Severity::error, "character {0} cannot appear here"};
inline constexpr std::string_view kSyntaxBadCharacterExpected =
    "names, values, = , ( ) * and blanks; other characters only inside strings or comments";

// {0} the string as written (shortened, bytes that are not printable ASCII as \xHH), {1} the
// first byte that is not UTF-8 (its column is the diagnostic's)
inline constexpr MessageSpec kSyntaxStringNotUtf8{
    "SYNTAX_STRING_NOT_UTF8", Severity::error, "string {0} is not UTF-8 text (byte 0x{1:02X})"};
inline constexpr std::string_view kSyntaxStringNotUtf8Expected =
    "UTF-8 text: save the deck as UTF-8 (a Latin-1 editor writes 'é' as the byte 0xE9)";

inline constexpr std::array kSyntaxMessages{
    kSyntaxTextOutsideGroup, kSyntaxEndOutsideGroup, kSyntaxUnterminatedGroup,
    kSyntaxGroupInsideGroup, kSyntaxExpectedName,    kSyntaxBadName,
    kSyntaxExpectedEquals,   kSyntaxBadSubscript,    kSyntaxExpectedValue,
    kSyntaxEmptyValue,       kSyntaxBadNumber,       kSyntaxBadRepeat,
    kSyntaxBadLogical,       kSyntaxUnterminatedString, kSyntaxBadCharacter,
    kSyntaxStringNotUtf8,
};

}  // namespace openpost::input
