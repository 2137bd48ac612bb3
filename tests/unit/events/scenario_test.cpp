// The schedule, detection and location together, as a propagation loop uses them (docs/events.md,
// section 2), on a closed form: a body falling from rest in vacuum, h(t) = 1000 m - g0 t^2 / 2,
// sampled in 0.5 s steps. Each altitude h is reached at t = sqrt(2 (1000 m - h) / g0).

#include <algorithm>
#include <cmath>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "openpost/events/criterion_tolerance.hpp"
#include "openpost/events/crossing.hpp"
#include "openpost/events/event_schedule.hpp"

namespace openpost::events {
namespace {

constexpr double kG0 = 9.80665;
constexpr double kH0 = 1000.0;
constexpr VariableId kTime = variable_id("TIME");
constexpr VariableId kAltitude = variable_id("ALTITO");

double altitude(double t) { return kH0 - 0.5 * kG0 * t * t; }
double value(VariableId v, double t) { return v == kTime ? t : altitude(t); }
double time_at(double h) { return std::sqrt(2.0 * (kH0 - h) / kG0); }

struct Occurred {
  double number;
  double t;
};

EventSpec spec(double number, EventKind kind, VariableId criterion, std::vector<double> values) {
  return EventSpec{number, kind, criterion, std::move(values), default_criterion_tolerance(criterion),
                   CrossingDirection::either, SourceLoc{}};
}

// Occurs, in number order, the events of `started` whose criterion is already met at t, and
// whatever those start in turn.
void settle(EventSchedule& s, std::vector<std::size_t> started, double t, std::vector<Occurred>& log) {
  while (!started.empty() && s.status() == ScheduleStatus::running) {
    std::vector<std::size_t> met;
    for (const Monitored& m : s.monitored())
      if (std::find(started.begin(), started.end(), m.index) != started.end() &&
          met_at_start(value(m.criterion, t) - m.target, m.tolerance))
        met.push_back(m.index);
    started.clear();
    for (const std::size_t i : s.order_simultaneous(met)) {
      if (!s.is_monitored(i)) continue;
      const OccurrenceEffects fx = s.occur(i);
      log.push_back({s.spec(i).number, t});
      started.insert(started.end(), fx.started.begin(), fx.started.end());
    }
  }
}

std::vector<Occurred> run(EventSchedule& s) {
  std::vector<Occurred> log = {{s.spec(0).number, 0.0}};
  std::vector<std::size_t> all;
  for (const Monitored& m : s.monitored()) all.push_back(m.index);
  settle(s, all, 0.0, log);
  double t = 0.0;
  while (s.status() == ScheduleStatus::running && t < 30.0) {
    const double t1 = t + 0.5;
    double t_first = t1;
    bool found = false;
    for (const Monitored& m : s.monitored()) {
      const double g0 = value(m.criterion, t) - m.target, g1 = value(m.criterion, t1) - m.target;
      if (!crosses(g0, g1, m.tolerance, m.direction)) continue;
      LocateSettings settings;
      settings.criterion_tolerance = m.tolerance;
      const LocateResult r = locate_crossing([&](double tt) { return value(m.criterion, tt) - m.target; }, t, g0,
                                             t1, g1, settings);
      EXPECT_TRUE(r.ok());
      t_first = std::min(t_first, r.t);
      found = true;
    }
    if (!found) {
      t = t1;
      continue;
    }
    std::vector<std::size_t> at_first;
    for (const Monitored& m : s.monitored())
      if (crosses(value(m.criterion, t) - m.target, value(m.criterion, t_first) - m.target, m.tolerance,
                  m.direction))
        at_first.push_back(m.index);
    std::vector<std::size_t> started;
    for (const std::size_t i : s.order_simultaneous(at_first)) {
      if (!s.is_monitored(i)) continue;
      const OccurrenceEffects fx = s.occur(i);
      log.push_back({s.spec(i).number, t_first});
      started.insert(started.end(), fx.started.begin(), fx.started.end());
    }
    t = t_first;
    settle(s, started, t, log);
  }
  return log;
}

TEST(Scenario, FallingBodyEventSequence) {
  EventSchedule s({EventSpec{1.0, EventKind::primary, kTime, {}, 0.0, CrossingDirection::either, {}},
                   spec(2.0, EventKind::primary, kAltitude, {750.0}),
                   spec(3.0, EventKind::primary, kAltitude, {750.0}),  // met when it starts: zero-length phase 2
                   spec(3.5, EventKind::secondary, kTime, {100.0}),    // cancelled by event 4.5
                   spec(4.0, EventKind::repeating, kAltitude, {600.0, 400.0, 200.0}),
                   spec(4.5, EventKind::secondary, kAltitude, {400.0}),  // with event 4's second value
                   spec(5.0, EventKind::primary, kAltitude, {0.0})},
                  5.0);
  const std::vector<Occurred> log = run(s);
  const std::vector<std::pair<double, double>> expected = {
      {1.0, 0.0},           {2.0, time_at(750.0)}, {3.0, time_at(750.0)}, {4.0, time_at(600.0)},
      {4.0, time_at(400.0)}, {4.5, time_at(400.0)}, {4.0, time_at(200.0)}, {5.0, time_at(0.0)}};
  ASSERT_EQ(log.size(), expected.size());
  for (std::size_t k = 0; k < log.size(); ++k) {
    EXPECT_EQ(log[k].number, expected[k].first) << k;
    // |h - target| <= 1e-6 m (the default length tolerance) bounds the time error by 1e-6 m over
    // the speed there, g0 t (at least 70 m/s here, so 1.4e-8 s).
    const double speed = kG0 * std::max(expected[k].second, 1.0);
    EXPECT_NEAR(log[k].t, expected[k].second, 1e-6 / speed) << k;
  }
  EXPECT_TRUE(s.finished());
  EXPECT_EQ(s.state(3), EventState::cancelled);
  EXPECT_EQ(s.state(4), EventState::occurred);
}

}  // namespace
}  // namespace openpost::events
