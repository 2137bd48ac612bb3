#pragma once
// The syntax layer of the deck reader (DECK.md section 1, binding): Fortran NAMELIST text to a
// list of groups of assignments, every item with its place in the file. No meaning is given to
// any name here; the schema (schema.hpp) binds and validates. Reading keeps going after an
// error, so that one pass reports every syntax problem.

#include <cstddef>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "openpost/core/diagnostic.hpp"

namespace openpost::input {

// One written value. Numbers keep whether they were written as an integer (`3`) or a real
// (`3.0`, `3E0`, `3D0`), so the binder can reject a real where an integer is wanted.
struct Value {
  enum class Kind { integer, real, string, logical };
  Kind kind = Kind::real;
  double number = 0.0;         // integer and real
  std::string text;            // string (quotes removed, doubled quotes undone)
  bool logical = false;        // logical
  std::size_t repeat = 1;      // `5*0.0` gives repeat = 5
  SourceLoc loc;               // where the value (or its repeat count) starts
};

// `NAME = v1, v2`, `NAME(4) = v4, v5` or `NAME(2,3) = v`. `indices` holds the 1-based
// subscripts as written (empty: none, the values start at element 1).
struct Assignment {
  std::string name;                  // upper-cased
  std::vector<std::size_t> indices;  // 1-based, as written
  std::vector<Value> values;         // at least one (repeat counts not expanded)
  SourceLoc loc;                     // where the name starts
};

struct Group {
  std::string name;  // upper-cased, without the $ or &: "GENDAT", "SEARCH", "TABLE", "MONTE"
  std::vector<Assignment> assignments;
  SourceLoc loc;      // where `$NAME` / `&NAME` starts
  SourceLoc end_loc;  // where the terminator starts (line 0: the group is never closed)
};

// The most groups a deck may have (DECK_TOO_MANY_GROUPS at the next one, which is not read):
// far more events and tables than a deck holds (a repeating event stands for many occurrences),
// and few enough that checking a deck of 10 000 events takes 2 s and 150 MB (300 000 empty groups
// took 4.8 GB; issue 24).
inline constexpr std::size_t kMaxGroups = 10'000;

struct NamelistFile {
  std::string path;
  std::vector<Group> groups;
};

// Reads `text` (the contents of the file at `path`, used in locations). Appends every syntax
// problem to `out`; groups and assignments that could be read are returned even when there are
// errors (recovery: skip to the next value, assignment or group), so that the caller can go on
// to report binding problems in the rest of the deck.
[[nodiscard]] NamelistFile parse_namelist(std::string_view text, const std::string& path, Diagnostics& out);

}  // namespace openpost::input
