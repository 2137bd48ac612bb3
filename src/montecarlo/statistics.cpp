#include "openpost/montecarlo/statistics.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "openpost/montecarlo/sample_flight.hpp"

namespace openpost::montecarlo {

namespace {

// Linear interpolation between the order statistics at (n - 1) p (Hyndman and Fan's type 7, the
// default of R and NumPy).
double percentile(const std::vector<double>& sorted, double percent) {
  const double at = (static_cast<double>(sorted.size()) - 1.0) * percent / 100.0;
  const auto below = static_cast<std::size_t>(std::floor(at));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (at - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

bool counts(const output::SampleRow& row, std::size_t j) {
  return row.status == status_name(SampleStatus::done) && !std::isnan(row.outputs[j]);
}

output::OutputStatistics of_output(std::span<const output::SampleRow> rows, std::size_t j, const std::string& name) {
  output::OutputStatistics s;
  s.name = name;
  std::vector<double> values;
  double sum = 0.0;
  for (const output::SampleRow& row : rows) {
    if (!counts(row, j)) continue;
    const double v = row.outputs[j];
    if (values.empty() || v < s.min) s.min = v, s.min_sample = row.sample;
    if (values.empty() || v > s.max) s.max = v, s.max_sample = row.sample;
    values.push_back(v);
    sum += v;
  }
  s.n = values.size();
  if (values.empty()) return s;
  s.mean = sum / static_cast<double>(s.n);
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.sigma = s.n > 1 ? std::sqrt(squares / static_cast<double>(s.n - 1)) : 0.0;
  std::ranges::sort(values);
  for (std::size_t k = 0; k < output::kPercentiles.size(); ++k) s.percentiles[k] = percentile(values, output::kPercentiles[k]);
  return s;
}

// The 3-sigma ellipse of the north and east distances of (latitude, longitude) about their mean
// on a sphere of the planet's equatorial radius: the eigenvectors of their covariance.
std::optional<output::DispersionEllipse> ellipse(std::span<const output::SampleRow> rows, std::size_t lat, std::size_t lon,
                                                 const std::vector<std::string>& headers, UnitSystem units, double radius_m) {
  std::vector<std::pair<double, double>> points;  // deg
  for (const output::SampleRow& row : rows)
    if (counts(row, lat) && counts(row, lon)) points.emplace_back(row.outputs[lat], row.outputs[lon]);
  if (points.size() < 3) return std::nullopt;
  double mean_lat = 0.0, mean_lon = 0.0;
  for (const auto& [a, b] : points) mean_lat += a, mean_lon += b;
  mean_lat /= static_cast<double>(points.size());
  mean_lon /= static_cast<double>(points.size());
  constexpr double kDeg = std::numbers::pi / 180.0;
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const auto& [a, b] : points) {
    const Eigen::Vector2d d((a - mean_lat) * kDeg * radius_m, (b - mean_lon) * kDeg * radius_m * std::cos(mean_lat * kDeg));
    covariance += d * d.transpose();
  }
  covariance /= static_cast<double>(points.size() - 1);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(covariance);
  const Dimension length = Dimension::length;
  output::DispersionEllipse e;
  e.latitude = headers[lat];
  e.longitude = headers[lon];
  e.mean_latitude_deg = mean_lat;
  e.mean_longitude_deg = mean_lon;
  e.semi_major = from_si(3.0 * std::sqrt(std::max(eigen.eigenvalues()(1), 0.0)), length, units);
  e.semi_minor = from_si(3.0 * std::sqrt(std::max(eigen.eigenvalues()(0), 0.0)), length, units);
  const Eigen::Vector2d major = eigen.eigenvectors().col(1);  // (north, east)
  double azimuth = std::atan2(major(1), major(0)) / kDeg;
  if (azimuth < 0.0) azimuth += 180.0;
  e.major_azimuth_deg = azimuth >= 180.0 ? azimuth - 180.0 : azimuth;
  e.unit = std::string(deck_unit(length, units).symbol);
  return e;
}

bool is_latitude(VariableId v) {
  const std::string_view name = variable_info(v).name;
  return name == "GDLAT" || name == "GCLAT";
}

}  // namespace

output::MonteStatistics statistics(const input::MonteDefinition& definition, std::span<const output::SampleRow> rows,
                                   std::span<const std::string> output_headers, UnitSystem units, double planet_radius_m) {
  output::MonteStatistics s;
  s.samples = rows.size();
  for (const SampleStatus status : {SampleStatus::done, SampleStatus::not_converged, SampleStatus::aborted, SampleStatus::failed}) {
    const auto n = static_cast<std::size_t>(std::ranges::count(rows, status_name(status), &output::SampleRow::status));
    s.statuses.emplace_back(std::string(status_name(status)), n);
  }
  const std::vector<std::string> headers(output_headers.begin(), output_headers.end());
  for (std::size_t j = 0; j < definition.outputs.size(); ++j) s.outputs.push_back(of_output(rows, j, headers[j]));
  for (std::size_t a = 0; a < definition.outputs.size(); ++a) {
    if (!is_latitude(definition.outputs[a].variable)) continue;
    for (std::size_t b = 0; b < definition.outputs.size(); ++b)
      if (variable_info(definition.outputs[b].variable).name == "LONG" && definition.outputs[b].event == definition.outputs[a].event)
        if (auto e = ellipse(rows, a, b, headers, units, planet_radius_m)) s.ellipses.push_back(std::move(*e));
  }
  return s;
}

}  // namespace openpost::montecarlo
