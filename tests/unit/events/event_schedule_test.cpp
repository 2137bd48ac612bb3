// POST's event logic (manual p. VI-1 to VI-3): which events are monitored, and what each
// occurrence changes. Expected states follow the manual's sentences, cited beside each test.

#include "openpost/events/event_schedule.hpp"

#include <stdexcept>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace openpost::events {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

constexpr VariableId kTime = variable_id("TIME");
constexpr VariableId kAltitude = variable_id("ALTITO");

EventSpec event(double number, EventKind kind = EventKind::primary, std::vector<double> values = {0.0}) {
  return EventSpec{number, kind, kTime, std::move(values), 1e-9, CrossingDirection::either, SourceLoc{}};
}

EventSpec initial() { return EventSpec{1.0, EventKind::primary, kTime, {}, 0.0, CrossingDirection::either, {}}; }

// The spec indices of monitored().
std::vector<std::size_t> watched(const EventSchedule& s) {
  std::vector<std::size_t> out;
  for (const Monitored& m : s.monitored()) out.push_back(m.index);
  return out;
}

TEST(EventSchedule, PrimaryEventsOccurInNumberOrder) {
  // "Primary events ... must occur in ascending order according to the event number"; "the next
  // primary event is monitored". Numbers need not be consecutive.
  EventSchedule s({initial(), event(10.0, EventKind::primary, {20.0}), event(30.5, EventKind::primary, {60.0})},
                  30.5);
  EXPECT_EQ(s.status(), ScheduleStatus::running);
  EXPECT_EQ(s.state(0), EventState::occurred);  // the initial event occurs at t0
  EXPECT_THAT(s.history(), ElementsAre(0u));
  ASSERT_THAT(watched(s), ElementsAre(1u));
  EXPECT_EQ(s.monitored()[0].target, 20.0);
  EXPECT_EQ(s.monitored()[0].criterion, kTime);
  EXPECT_THROW(s.occur(2), std::logic_error);  // not monitored yet

  const OccurrenceEffects e = s.occur(1);
  EXPECT_THAT(e.started, ElementsAre(2u));
  EXPECT_THAT(e.cancelled, IsEmpty());
  EXPECT_THAT(watched(s), ElementsAre(2u));
  EXPECT_THROW(s.occur(1), std::logic_error);  // a primary event occurs once

  s.occur(2);
  EXPECT_TRUE(s.finished());
  EXPECT_THAT(watched(s), IsEmpty());
  EXPECT_THAT(s.history(), ElementsAre(0u, 1u, 2u));
  EXPECT_THROW(s.occur(2), std::logic_error);
}

TEST(EventSchedule, SecondaryEventsAreCancelledByTheNextPrimaryEvent) {
  // "Secondary events ... may or may not occur ... The occurrence of a primary event will nullify
  // the secondary events associated with the previous primary event if they have not already
  // occurred."
  EventSchedule s({initial(), event(2, EventKind::secondary), event(3, EventKind::secondary), event(4),
                   event(5, EventKind::secondary), event(6)},
                  6);
  EXPECT_THAT(watched(s), ElementsAre(1u, 2u, 3u));  // event 4 and the secondaries before it
  EXPECT_FALSE(s.is_monitored(4));                   // event 5 follows event 4

  const OccurrenceEffects e = s.occur(3);
  EXPECT_THAT(e.cancelled, ElementsAre(1u, 2u));
  EXPECT_THAT(e.started, ElementsAre(4u, 5u));
  EXPECT_EQ(s.state(1), EventState::cancelled);
  EXPECT_EQ(s.state(2), EventState::cancelled);
  EXPECT_THAT(watched(s), ElementsAre(4u, 5u));
  EXPECT_THROW(s.occur(1), std::logic_error);

  s.occur(4);  // a secondary event that occurs is not cancelled by the next primary event
  EXPECT_THAT(s.occur(5).cancelled, IsEmpty());
  EXPECT_EQ(s.state(4), EventState::occurred);
  EXPECT_TRUE(s.finished());
}

TEST(EventSchedule, SecondaryOccurrenceCancelsSmallerNumberedSecondaries) {
  // "Any one of those nine will occur as soon as its criterion has been met. Because they are
  // secondary events, the event that occurs will cancel all secondary events with smaller event
  // numbers."
  EventSchedule s({initial(), event(2, EventKind::secondary), event(3, EventKind::secondary),
                   event(4, EventKind::secondary), event(5)},
                  5);
  const OccurrenceEffects e = s.occur(2);  // event 3
  EXPECT_THAT(e.cancelled, ElementsAre(1u));
  EXPECT_THAT(e.started, IsEmpty());
  EXPECT_THAT(watched(s), ElementsAre(3u, 4u));  // event 4 is still monitored, and event 5
  EXPECT_THROW(s.occur(2), std::logic_error);    // it occurs at most once
  EXPECT_THAT(s.occur(3).cancelled, IsEmpty());  // event 3 already occurred
  EXPECT_THAT(watched(s), ElementsAre(4u));
}

TEST(EventSchedule, RovingEventIsMonitoredOnceItsPrecedingPrimaryHasOccurred) {
  // "A roving primary event is added to the list of those being monitored as soon as the primary
  // event immediately preceding that roving event has occurred"; it "can occur any time after".
  EventSchedule s({initial(), event(1.5, EventKind::roving), event(2), event(2.5, EventKind::roving), event(3),
                   event(4)},
                  4);
  EXPECT_THAT(watched(s), ElementsAre(1u, 2u));  // 1.5 follows the initial event; not 2.5
  EXPECT_THAT(s.occur(2).started, ElementsAre(3u, 4u));
  s.occur(4);                                    // event 3: the roving events stay monitored
  EXPECT_THAT(watched(s), ElementsAre(1u, 3u, 5u));
  const OccurrenceEffects e = s.occur(3);        // a roving event does not cancel or start anything
  EXPECT_THAT(e.started, IsEmpty());
  EXPECT_THAT(e.cancelled, IsEmpty());
  EXPECT_EQ(s.state(3), EventState::occurred);
  EXPECT_THAT(watched(s), ElementsAre(1u, 5u));
  EXPECT_THROW(s.occur(3), std::logic_error);
}

TEST(EventSchedule, RepeatingEventOccursOncePerValueInOrder) {
  // "Repeating roving events ... Option 1: Input the initial value, the increment, and the number
  // of times the event is to be repeated. Option 2: Input an array of event criteria values."
  const std::vector<double> option1 = repeating_values(100.0, 50.0, 3);
  EXPECT_THAT(option1, ElementsAre(100.0, 150.0, 200.0));
  EXPECT_THAT(repeating_values(0.1, 0.1, 4), ElementsAre(0.1, 0.1 + 0.1, 0.1 + 2.0 * 0.1, 0.1 + 3.0 * 0.1));
  EXPECT_THAT(repeating_values(5.0, 1.0, 0), IsEmpty());

  EventSchedule s({initial(), event(2, EventKind::repeating, option1), event(3, EventKind::repeating, {10.0, 25.0}),
                   event(9)},
                  9);
  EXPECT_THAT(watched(s), ElementsAre(1u, 2u, 3u));
  EXPECT_EQ(s.monitored()[0].target, 100.0);
  EXPECT_EQ(s.monitored()[1].target, 10.0);
  for (const double next : {150.0, 200.0}) {
    EXPECT_THAT(s.occur(1).started, ElementsAre(1u));  // the same event, its next value
    EXPECT_EQ(s.monitored()[0].index, 1u);
    EXPECT_EQ(s.monitored()[0].target, next);
  }
  EXPECT_EQ(s.monitored()[0].repetition, 2u);
  EXPECT_EQ(s.state(1), EventState::monitored);
  EXPECT_THAT(s.occur(1).started, IsEmpty());  // its list is done
  EXPECT_EQ(s.state(1), EventState::occurred);
  EXPECT_EQ(s.occurrences(1), 3u);
  EXPECT_THAT(watched(s), ElementsAre(2u, 3u));

  s.occur(3);  // event 9, the final event, while event 3 still has a value left
  EXPECT_TRUE(s.finished());
  EXPECT_EQ(s.occurrences(2), 0u);
}

TEST(EventSchedule, FinalEventEndsTheProblem) {
  // "A problem is terminated by specifying the last event that is to occur."
  {  // A primary final event: events numbered above it can never occur.
    EventSchedule s({initial(), event(2), event(3), event(3.5, EventKind::roving), event(4)}, 3);
    EXPECT_THAT(s.unreachable(), ElementsAre(3u, 4u));
    s.occur(1);
    EXPECT_THAT(s.occur(2).started, IsEmpty());
    EXPECT_TRUE(s.finished());
    EXPECT_EQ(s.state(3), EventState::waiting);
  }
  {  // A roving final event (e.g. impact) may come before or after later primary events.
    EventSchedule s({initial(), event(2), event(3, EventKind::roving, {0.0}), event(4), event(5)}, 3);
    EXPECT_THAT(s.unreachable(), IsEmpty());
    EXPECT_EQ(s.final_index(), 2u);
    s.occur(1);
    s.occur(3);
    s.occur(4);
    EXPECT_EQ(s.status(), ScheduleStatus::running);
    EXPECT_THAT(watched(s), ElementsAre(2u));  // every primary event has occurred
    s.occur(2);
    EXPECT_TRUE(s.finished());
  }
  {  // A secondary final event cancelled by the next primary event: the problem cannot end.
    EventSchedule s({initial(), event(2, EventKind::secondary), event(3), event(4)}, 2);
    EXPECT_THAT(s.unreachable(), ElementsAre(3u));
    EXPECT_THAT(s.occur(2).cancelled, ElementsAre(1u));
    EXPECT_EQ(s.status(), ScheduleStatus::final_cancelled);
    EXPECT_THAT(watched(s), IsEmpty());
    EXPECT_THROW(s.occur(3), std::logic_error);
  }
  {  // The initial event as the final one: finished at once.
    const EventSchedule s({initial(), event(2)}, 1);
    EXPECT_TRUE(s.finished());
    EXPECT_THAT(watched(s), IsEmpty());
  }
}

TEST(EventSchedule, SimultaneousEventsAreProcessedInNumberOrder) {
  // Events 2 (secondary) and 3 (primary) reached at the same time: in number order the secondary
  // occurs first; primary first would have cancelled it.
  EventSchedule s({initial(), event(2, EventKind::secondary), event(3), event(4)}, 4);
  std::vector<std::size_t> found = {2, 1, 2};
  const auto ordered = s.order_simultaneous(found);
  ASSERT_THAT(ordered, ElementsAre(1u, 2u));
  for (const std::size_t i : ordered)
    if (s.is_monitored(i)) s.occur(i);
  EXPECT_EQ(s.state(1), EventState::occurred);
  EXPECT_THAT(s.history(), ElementsAre(0u, 1u, 2u));

  // A roving final event at the same time as a secondary event numbered above it: the problem
  // ends first, and the secondary event is no longer monitored.
  EventSchedule t({initial(), event(1.5, EventKind::roving), event(2, EventKind::secondary), event(3)}, 1.5);
  std::vector<std::size_t> both = {2, 1};
  for (const std::size_t i : t.order_simultaneous(both))
    if (t.is_monitored(i)) t.occur(i);
  EXPECT_TRUE(t.finished());
  EXPECT_THAT(t.history(), ElementsAre(0u, 1u));
}

TEST(EventSchedule, MonitorsAnyNumberOfEventsAtOnce) {
  // POST monitors at most ten events at once (p. VI-2); OpenPOST has no limit.
  std::vector<EventSpec> events = {initial()};
  for (int k = 0; k < 30; ++k)
    events.push_back(event(2.0 + 0.01 * k, k % 2 ? EventKind::secondary : EventKind::roving));
  events.push_back(event(3.0));
  const EventSchedule s(std::move(events), 3.0);
  EXPECT_EQ(s.monitored().size(), 31u);
}

TEST(EventSchedule, MonitoredEntryCarriesTheSpec) {
  EventSpec e{2.0, EventKind::primary, kAltitude, {1000.0}, 1e-6, CrossingDirection::decreasing, {"a.deck", 7, 1}};
  const EventSchedule s({initial(), e}, 2.0);
  ASSERT_EQ(s.monitored().size(), 1u);
  const Monitored& m = s.monitored()[0];
  EXPECT_EQ(m.criterion, kAltitude);
  EXPECT_EQ(m.target, 1000.0);
  EXPECT_EQ(m.tolerance, 1e-6);
  EXPECT_EQ(m.direction, CrossingDirection::decreasing);
  EXPECT_EQ(s.spec(1).loc.line, 7u);
}

TEST(EventSchedule, RejectsWhatTheDeckValidatorExcludes) {
  auto make = [](std::vector<EventSpec> events, double fesn) { EventSchedule s(std::move(events), fesn); };
  EXPECT_THROW(make({}, 1), std::invalid_argument);
  EXPECT_THROW(make({initial(), event(1)}, 1), std::invalid_argument);           // not increasing
  EXPECT_THROW(make({initial(), event(3), event(2)}, 3), std::invalid_argument);  // not increasing
  EXPECT_THROW(make({initial(), event(2)}, 7), std::invalid_argument);           // FESN not an event
  EXPECT_THROW(make({event(1, EventKind::roving), event(2)}, 2), std::invalid_argument);
  EXPECT_THROW(make({initial(), event(2, EventKind::primary, {1.0, 2.0})}, 2), std::invalid_argument);
  EXPECT_THROW(make({initial(), event(2, EventKind::repeating, {})}, 2), std::invalid_argument);
  EventSpec no_tolerance = event(2);
  no_tolerance.tolerance = 0.0;
  EXPECT_THROW(make({initial(), no_tolerance}, 2), std::invalid_argument);
  EXPECT_NO_THROW(make({initial(), event(2, EventKind::repeating, {1.0, 2.0})}, 2));
}

TEST(EventKind, DeckNames) {
  EXPECT_EQ(kind_name(EventKind::primary), "PRIMARY");
  EXPECT_EQ(kind_name(EventKind::secondary), "SECONDARY");
  EXPECT_EQ(kind_name(EventKind::roving), "ROVING");
  EXPECT_EQ(kind_name(EventKind::repeating), "REPEATING");
}

}  // namespace
}  // namespace openpost::events
