#include "openpost/guidance/channel_law.hpp"

namespace openpost::guidance {
namespace {

struct Commanded {
  const VariableValues& values;

  double operator()(const PolynomialLaw& law) const { return law.at(values[law.argument]); }  // Eq. V-62
  double operator()(const TableLaw& law) const { return law.table.evaluate(values); }  // Eq. V-63
  double operator()(const PiecewiseLinearLaw& law) const {  // Eq. V-64
    const double slope = (law.end_angle_rad - law.start_angle_rad) / (law.end_argument - law.start_argument);
    return law.start_angle_rad + slope * (values[law.argument] - law.start_argument);
  }
  double operator()(const FeedbackLaw& law) const {  // Eq. V-65
    const double rate = law.function_rate ? values[*law.function_rate] : 0.0;
    return law.nominal_rad + law.displacement_gain * (values[law.function] - law.desired) +
           law.rate_gain * (rate - law.desired_rate);
  }
};

struct Reads {
  std::vector<VariableId> operator()(const PolynomialLaw& law) const { return {law.argument}; }
  std::vector<VariableId> operator()(const TableLaw& law) const { return law.table.reads(); }
  std::vector<VariableId> operator()(const PiecewiseLinearLaw& law) const { return {law.argument}; }
  std::vector<VariableId> operator()(const FeedbackLaw& law) const {
    std::vector<VariableId> ids{law.function};
    if (law.function_rate) ids.push_back(*law.function_rate);
    return ids;
  }
};

}  // namespace

double commanded_angle(const ChannelLaw& law, const VariableValues& values) {
  return std::visit(Commanded{values}, law);
}

std::vector<VariableId> variables_read(const ChannelLaw& law) { return std::visit(Reads{}, law); }

void add_clamp_counts(const ChannelLaw& law, math::TableClampCounts& counts) {
  if (const auto* table_law = std::get_if<TableLaw>(&law))
    math::add_clamp_count(counts, table_law->table.name(), table_law->table.clamp_count());
}

}  // namespace openpost::guidance
