#include "openpost/math/variable_table.hpp"

#include <variant>

namespace openpost::math {
namespace {

template <std::size_t N>
double evaluate_at(const Table<N>& table, const std::vector<VariableId>& arguments, const VariableValues& values,
                   double multiplier_variable_value) {
  typename Table<N>::Arguments args;
  for (std::size_t i = 0; i < N; ++i) args[i] = values[arguments[i]];
  return table.evaluate(args, multiplier_variable_value);
}

}  // namespace

double VariableTable::evaluate(const VariableValues& values) const {
  const double multiplier = multiplier_variable ? values[*multiplier_variable] : 1.0;
  return std::visit([&](const auto& t) { return evaluate_at(t, arguments, values, multiplier); }, table);
}

std::vector<VariableId> VariableTable::reads() const {
  std::vector<VariableId> ids = arguments;
  if (multiplier_variable) ids.push_back(*multiplier_variable);
  return ids;
}

}  // namespace openpost::math
