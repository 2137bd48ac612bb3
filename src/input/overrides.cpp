#include "openpost/input/overrides.hpp"

#include <fmt/format.h>

#include <charconv>
#include <optional>
#include <string_view>

#include "openpost/core/nearest_name.hpp"
#include "openpost/core/text.hpp"
#include "openpost/input/deck_messages.hpp"
#include "openpost/input/schema.hpp"

namespace openpost::input {

namespace {

namespace msg = messages;

// The event number a $GENDAT group starts (the first: 1 unless it says otherwise); none when it
// does not say it as a number.
std::optional<double> event_of(const Group& g, bool first) {
  for (const Assignment& a : g.assignments)
    if (a.name == "EVENT" && !a.values.empty() &&
        (a.values.front().kind == Value::Kind::real || a.values.front().kind == Value::Kind::integer))
      return a.values.front().number;
  return first ? std::optional<double>(1.0) : std::nullopt;
}

// The element (1-based, Fortran order) an assignment's subscripts start at.
std::size_t start_element(const Assignment& a, const InputSpec& spec) {
  if (a.indices.empty()) return 1;
  if (a.indices.size() == 2) return a.indices[0] + (a.indices[1] - 1) * spec.rows;
  return a.indices[0];
}

std::vector<std::size_t> subscripts_of(std::size_t element, const InputSpec& spec) {
  if (spec.columns > 1) return {(element - 1) % spec.rows + 1, (element - 1) / spec.rows + 1};
  return {element};
}

// Takes element `element` out of the group's assignments of `name` (splitting the one that holds
// it), so that the override's value is the element's only one.
void remove_element(Group& group, const std::string& name, std::size_t element, const InputSpec& spec) {
  std::vector<Assignment> kept;
  for (Assignment& a : group.assignments) {
    if (a.name != name) {
      kept.push_back(std::move(a));
      continue;
    }
    const std::size_t start = start_element(a, spec);
    std::vector<Value> before, after;
    std::size_t at = start;
    for (const Value& v : a.values)
      for (std::size_t r = 0; r < v.repeat; ++r, ++at) {
        Value one = v;
        one.repeat = 1;
        if (at < element) before.push_back(one);
        if (at > element) after.push_back(one);
      }
    if (at <= element || element < start) {  // it does not hold the element
      kept.push_back(std::move(a));
      continue;
    }
    if (!before.empty()) kept.push_back({a.name, a.indices, std::move(before), a.loc});
    if (!after.empty()) kept.push_back({a.name, spec.is_array() ? subscripts_of(element + 1, spec) : a.indices, std::move(after), a.loc});
  }
  group.assignments = std::move(kept);
}

void refuse(Diagnostics& out, const std::string& source, std::string_view problem, std::string expected) {
  Diagnostic d = make_diagnostic(msg::kOverrideInvalid, problem);
  d.loc = SourceLoc{source, 1, 1};
  d.key_path = "--set";
  d.expected = std::move(expected);
  out.add(std::move(d));
}

void apply(NamelistFile& file, const std::string& text, Diagnostics& out) {
  const std::string source = fmt::format("--set '{}'", text);
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0)
    return refuse(out, source, "it is not NAME=VALUE", "NAME=VALUE, NAME(i)=VALUE or NAME@EVENT=VALUE");
  std::string_view target = std::string_view(text).substr(0, equals);
  std::string written = text;  // the assignment as parsed: "@EVENT" blanked, so columns stay the override's
  std::optional<double> event;
  if (const std::size_t at = target.find('@'); at != std::string_view::npos) {
    double number = 0.0;
    const std::string_view digits = target.substr(at + 1);
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), number);
    if (error != std::errc() || end != digits.data() + digits.size())
      return refuse(out, source, fmt::format("'{}' is not an event number", digits), "NAME@EVENT=VALUE, EVENT a number");
    event = number;
    written.replace(at, equals - at, equals - at, ' ');
  }
  // The assignment, read as a deck's (its columns are those of the override's own text).
  const std::string prefix = "$GENDAT ";
  Diagnostics syntax;
  NamelistFile parsed = parse_namelist(prefix + written + " $END", source, syntax);
  for (Diagnostic d : syntax.items()) {
    d.loc.column = d.loc.column > prefix.size() ? d.loc.column - prefix.size() : 1;
    out.add(std::move(d));
  }
  if (syntax.has_errors() || parsed.groups.size() != 1 || parsed.groups.front().assignments.size() != 1) return;
  Assignment assignment = std::move(parsed.groups.front().assignments.front());
  const auto shift = [&](SourceLoc& loc) { loc.column = loc.column > prefix.size() + 1 ? loc.column - prefix.size() : 1; };
  shift(assignment.loc);
  for (Value& v : assignment.values) shift(v.loc);
  // Its group: the input's ($GENDAT of the event, $SEARCH, $MONTE).
  std::optional<GroupKind> kind;
  for (GroupKind k : {GroupKind::gendat, GroupKind::search, GroupKind::monte})
    if (find_input(k, assignment.name)) kind = k;
  if (!kind) {
    std::vector<std::string_view> names;
    for (const InputSpec& s : all_inputs())
      if (s.group != GroupKind::table) names.push_back(s.name);
    const auto near = nearest_name(assignment.name, names);
    return refuse(out, source, fmt::format("unknown input {}", assignment.name),
                  near ? fmt::format("a $GENDAT, $SEARCH or $MONTE input; did you mean '{}'?", *near)
                       : std::string("a $GENDAT, $SEARCH or $MONTE input"));
  }
  if (*kind != GroupKind::gendat && event)
    return refuse(out, source, fmt::format("{} is an input of {}, which has no event", assignment.name, group_label(*kind)),
                  fmt::format("{}=VALUE", assignment.name));
  Group* group = nullptr;
  bool first = true;
  for (Group& g : file.groups) {
    if (find_group(g.name) != kind) continue;
    if (*kind != GroupKind::gendat || event_of(g, first) == event.value_or(1.0)) {
      group = &g;
      break;
    }
    first = false;
  }
  if (!group)
    return refuse(out, source,
                  *kind == GroupKind::gendat ? fmt::format("the deck has no $GENDAT of event {}", event.value_or(1.0))
                                             : fmt::format("the deck has no {} group", group_label(*kind)),
                  *kind == GroupKind::gendat ? "NAME@EVENT=VALUE with an event of the deck" : "a deck with that group");
  const InputSpec& spec = input_spec(*find_input(*kind, assignment.name));
  std::size_t element = start_element(assignment, spec);
  for (const Value& v : assignment.values)
    for (std::size_t r = 0; r < v.repeat; ++r) remove_element(*group, assignment.name, element++, spec);
  group->assignments.push_back(std::move(assignment));
}

}  // namespace

void apply_overrides(NamelistFile& file, std::span<const std::string> overrides, Diagnostics& out) {
  for (const std::string& text : overrides) apply(file, text, out);
}

}  // namespace openpost::input
