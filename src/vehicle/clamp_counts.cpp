#include "openpost/vehicle/clamp_counts.hpp"

namespace openpost::vehicle {

void add_clamp_counts(const AerodynamicsModel& model, math::TableClampCounts& counts) {
  model.drag_or_axial.add_clamp_counts(counts);
  model.lift_or_normal.add_clamp_counts(counts);
  model.side.add_clamp_counts(counts);
}

void add_clamp_counts(const PropulsionModel& model, math::TableClampCounts& counts) {
  for (const Engine& engine : model.engines) {
    engine.vacuum_thrust_table.add_clamp_counts(counts);
    engine.flow_rate_table.add_clamp_counts(counts);
  }
  model.throttle_table.add_clamp_counts(counts);
}

void add_clamp_counts(const HeatingModel& model, math::TableClampCounts& counts) {
  model.heat_rate_table.add_clamp_counts(counts);
  model.factor_table.add_clamp_counts(counts);
}

void add_clamp_counts(const TrimModel& model, math::TableClampCounts& counts) {
  for (const CoefficientSum& cg : model.cg_tables) cg.add_clamp_counts(counts);
  model.pitch_moment.add_clamp_counts(counts);
  model.yaw_moment.add_clamp_counts(counts);
}

}  // namespace openpost::vehicle
