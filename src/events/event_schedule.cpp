#include "openpost/events/event_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace openpost::events {

namespace {

void check_events(const std::vector<EventSpec>& events) {
  if (events.empty()) throw std::invalid_argument("event schedule: no events");
  if (events.front().kind != EventKind::primary)
    throw std::invalid_argument(fmt::format("event schedule: the initial event {} is {}, not PRIMARY",
                                            events.front().number, kind_name(events.front().kind)));
  for (std::size_t i = 0; i < events.size(); ++i) {
    const EventSpec& e = events[i];
    if (!std::isfinite(e.number)) throw std::invalid_argument("event schedule: an event number is not finite");
    if (i > 0 && !(e.number > events[i - 1].number))
      throw std::invalid_argument(fmt::format("event schedule: event {} follows event {}: numbers must increase",
                                              e.number, events[i - 1].number));
    if (i == 0) continue;
    if (e.values.empty() || (e.kind != EventKind::repeating && e.values.size() != 1))
      throw std::invalid_argument(fmt::format("event schedule: event {} ({}) has {} values", e.number,
                                              kind_name(e.kind), e.values.size()));
    if (!(e.tolerance > 0.0) || !std::isfinite(e.tolerance))
      throw std::invalid_argument(fmt::format("event schedule: event {} has tolerance {}", e.number, e.tolerance));
  }
}

}  // namespace

EventSchedule::EventSchedule(std::vector<EventSpec> events, double final_event_number)
    : events_(std::make_shared<const std::vector<EventSpec>>(std::move(events))) {
  check_events(*events_);
  const auto final_it = std::find_if(events_->begin(), events_->end(),
                                     [&](const EventSpec& e) { return e.number == final_event_number; });
  if (final_it == events_->end())
    throw std::invalid_argument(fmt::format("event schedule: FESN = {} is not an event number", final_event_number));
  final_ = static_cast<std::size_t>(final_it - events_->begin());

  state_.assign(events_->size(), EventState::waiting);
  occurrences_.assign(events_->size(), 0);

  // The initial event occurs at t0 and begins the first phase; a problem has "a minimum of two
  // events--an initial event and a final event" (manual p. VI-2).
  state_[0] = EventState::occurred;
  occurrences_[0] = 1;
  history_.push_back(0);
  if (final_ == 0) {
    status_ = ScheduleStatus::finished;
    return;
  }
  start_after_primary(0, nullptr);
  rebuild_monitored();
}

bool EventSchedule::is_monitored(std::size_t index) const {
  return status_ == ScheduleStatus::running && state_.at(index) == EventState::monitored;
}

OccurrenceEffects EventSchedule::occur(std::size_t index) {
  if (!is_monitored(index))
    throw std::logic_error(fmt::format("event schedule: event {} occurred but is not monitored", spec(index).number));
  OccurrenceEffects effects;
  history_.push_back(index);
  ++occurrences_[index];
  const EventSpec& e = (*events_)[index];
  switch (e.kind) {
    case EventKind::primary:
      // "The occurrence of a primary event will nullify the secondary events associated with the
      // previous primary event if they have not already occurred" (p. VI-2).
      state_[index] = EventState::occurred;
      for (std::size_t j = 0; j < events_->size(); ++j)
        if ((*events_)[j].kind == EventKind::secondary && state_[j] == EventState::monitored) cancel(j, effects);
      if (index != final_ && status_ == ScheduleStatus::running) start_after_primary(index, &effects);
      break;
    case EventKind::secondary:
      // "The event that occurs will cancel all secondary events with smaller event numbers" (p. VI-3).
      state_[index] = EventState::occurred;
      for (std::size_t j = 0; j < index; ++j)
        if ((*events_)[j].kind == EventKind::secondary && state_[j] == EventState::monitored) cancel(j, effects);
      break;
    case EventKind::roving:
      state_[index] = EventState::occurred;
      break;
    case EventKind::repeating:
      if (occurrences_[index] == e.values.size())
        state_[index] = EventState::occurred;
      else if (index != final_)
        effects.started.push_back(index);  // the next value of its list
      break;
  }
  if (index == final_) status_ = ScheduleStatus::finished;
  rebuild_monitored();
  return effects;
}

void EventSchedule::retarget(std::vector<EventSpec> events) {
  bool same = events.size() == size();
  for (std::size_t j = 0; same && j < events.size(); ++j)
    same = events[j].number == spec(j).number && events[j].kind == spec(j).kind &&
           events[j].values.size() == spec(j).values.size();
  if (!same) throw std::invalid_argument("event schedule: retargeted with other events");
  events_ = std::make_shared<const std::vector<EventSpec>>(std::move(events));
  rebuild_monitored();
}

std::vector<std::size_t> EventSchedule::unreachable() const {
  // The primary event whose occurrence ends the problem (the final event itself), or cancels a
  // secondary final event; nothing that depends on it can occur.
  std::size_t last = events_->size();
  if ((*events_)[final_].kind == EventKind::primary) {
    last = final_;
  } else if ((*events_)[final_].kind == EventKind::secondary) {
    for (std::size_t j = final_ + 1; j < events_->size() && last == events_->size(); ++j)
      if ((*events_)[j].kind == EventKind::primary) last = j;
  }
  std::vector<std::size_t> out;
  for (std::size_t j = last + 1; j < events_->size(); ++j) out.push_back(j);
  return out;
}

std::span<std::size_t> EventSchedule::order_simultaneous(std::span<std::size_t> indices) const {
  // The events are stored in number order, so number order is index order.
  std::sort(indices.begin(), indices.end());
  const auto end = std::unique(indices.begin(), indices.end());
  return indices.first(static_cast<std::size_t>(end - indices.begin()));
}

void EventSchedule::start(std::size_t index, OccurrenceEffects* effects) {
  state_[index] = EventState::monitored;
  if (effects) effects->started.push_back(index);
}

void EventSchedule::start_after_primary(std::size_t primary, OccurrenceEffects* effects) {
  // The events between this primary event and the next one (by number) have it as their
  // preceding primary event: the secondary events of its interval and the roving events that
  // "can occur any time after the occurrence of all primary events with smaller event numbers".
  // Then "the next primary event is monitored" (p. VI-3).
  for (std::size_t j = primary + 1; j < events_->size(); ++j) {
    start(j, effects);
    if ((*events_)[j].kind == EventKind::primary) break;
  }
}

void EventSchedule::cancel(std::size_t index, OccurrenceEffects& effects) {
  state_[index] = EventState::cancelled;
  effects.cancelled.push_back(index);
  if (index == final_) status_ = ScheduleStatus::final_cancelled;
}

void EventSchedule::rebuild_monitored() {
  monitored_.clear();
  if (status_ != ScheduleStatus::running) return;
  for (std::size_t j = 0; j < events_->size(); ++j) {
    if (state_[j] != EventState::monitored) continue;
    const EventSpec& e = (*events_)[j];
    const std::size_t k = e.kind == EventKind::repeating ? occurrences_[j] : 0;
    monitored_.push_back(Monitored{j, e.values[k], e.tolerance, e.direction, e.criterion, k});
  }
}

}  // namespace openpost::events
