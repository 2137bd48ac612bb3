#pragma once
// Which events are monitored, and what an occurrence changes: POST's event logic (manual
// p. VI-1 to VI-3) as a state machine that knows nothing of states or integration. The
// propagation loop asks monitored(), locates crossings (crossing.hpp) and reports each
// occurrence with occur(). docs/events.md gives the rules with their sources.
//
// * The events are ordered by number. The first (lowest number) is the initial event: it occurs
//   when the schedule is built, at t0, and its criterion is not used. It must be primary.
// * The next primary event is always monitored. A roving or repeating event is monitored from the
//   occurrence of the primary event immediately preceding it (by number) until it has occurred
//   (for a repeating event: once per value of its list, in order). A secondary event is monitored
//   from the occurrence of the primary event preceding it until it occurs, until the next primary
//   event occurs, or until a secondary event with a greater number occurs; the last two cancel it.
// * Each event occurs at most once (a repeating event once per value). The problem is finished
//   when the event numbered FESN first occurs; nothing is monitored after that.
// * Any number of events may be monitored at once (POST: at most ten).

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "openpost/events/event_spec.hpp"

namespace openpost::events {

// What the propagation loop watches: reach `target` with `criterion`.
struct Monitored {
  std::size_t index = 0;  // into the schedule's events
  double target = 0.0;    // SI
  double tolerance = 0.0;
  CrossingDirection direction = CrossingDirection::either;
  VariableId criterion{};
  std::size_t repetition = 0;  // which value of a repeating event's list (0 otherwise)
};

enum class EventState {
  waiting,    // not yet monitored
  monitored,  // being watched
  occurred,   // done (a repeating event: all its values have occurred)
  cancelled,  // a secondary event that can no longer occur
};

enum class ScheduleStatus {
  running,
  finished,         // the final event (FESN) occurred
  final_cancelled,  // the final event is a secondary event that was cancelled: it cannot occur
};

// What one occurrence changed, for the propagation loop.
struct OccurrenceEffects {
  // Events that began to be monitored, or whose target changed (a repeating event's next value).
  // Their criterion may already be met at the occurrence time: see met_at_start() (crossing.hpp).
  std::vector<std::size_t> started;
  std::vector<std::size_t> cancelled;  // secondary events cancelled
};

class EventSchedule {
 public:
  // Preconditions, which the deck validator guarantees (std::invalid_argument otherwise): at
  // least one event; numbers finite and strictly increasing; the first event primary; every
  // other event with at least one value, a single one unless repeating, and a tolerance > 0;
  // final_event_number the number of one of the events. At construction, every entry of
  // monitored() has just started (so the caller checks met_at_start() for each at t0).
  EventSchedule(std::vector<EventSpec> events, double final_event_number);

  // The events being watched, in number order (so in index order). Empty once not running.
  [[nodiscard]] std::span<const Monitored> monitored() const { return monitored_; }
  [[nodiscard]] bool is_monitored(std::size_t index) const;

  // Applies an occurrence of the monitored event `index`. A caller's bug (std::logic_error)
  // if the event is not monitored or the schedule is no longer running.
  OccurrenceEffects occur(std::size_t index);

  [[nodiscard]] ScheduleStatus status() const { return status_; }
  [[nodiscard]] bool finished() const { return status_ == ScheduleStatus::finished; }

  [[nodiscard]] std::size_t size() const { return events_->size(); }
  [[nodiscard]] const EventSpec& spec(std::size_t index) const { return events_->at(index); }
  [[nodiscard]] EventState state(std::size_t index) const { return state_.at(index); }
  [[nodiscard]] std::size_t occurrences(std::size_t index) const { return occurrences_.at(index); }
  [[nodiscard]] std::size_t final_index() const { return final_; }
  // The events in the order they occurred, the initial event first; its last entry began the
  // phase that is running.
  [[nodiscard]] std::span<const std::size_t> history() const { return history_; }

  // Takes new criteria for the same events (numbers and kinds unchanged; std::invalid_argument
  // otherwise) keeping what has occurred: a flight resumed with a deck whose VALUE or CRTOL
  // changed watches the new targets from there.
  void retarget(std::vector<EventSpec> events);

  // The events that can never occur: with a primary final event, every event numbered above it
  // (the problem ends first). The deck validator may warn about them.
  [[nodiscard]] std::vector<std::size_t> unreachable() const;

  // Events found to occur at the same time are processed one by one in number order (each
  // begins its phase, possibly of zero length): sorts `indices` so, removing duplicates, and
  // returns the sorted prefix. Before each occur(), check is_monitored(): an earlier one may
  // have cancelled it, or finished the problem.
  [[nodiscard]] std::span<std::size_t> order_simultaneous(std::span<std::size_t> indices) const;

 private:
  void start(std::size_t index, OccurrenceEffects* effects);
  void start_after_primary(std::size_t primary, OccurrenceEffects* effects);
  void cancel(std::size_t index, OccurrenceEffects& effects);
  void rebuild_monitored();

  // Shared, never changed (retarget() replaces them): a copy of a schedule (a flight's checkpoint,
  // each order of events `check` explores) copies what has occurred, not the events' specs.
  std::shared_ptr<const std::vector<EventSpec>> events_;
  std::vector<EventState> state_;
  std::vector<std::size_t> occurrences_;
  std::vector<std::size_t> history_;
  std::vector<Monitored> monitored_;
  std::size_t final_ = 0;
  ScheduleStatus status_ = ScheduleStatus::running;
};

}  // namespace openpost::events
