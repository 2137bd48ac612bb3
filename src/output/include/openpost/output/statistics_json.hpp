#pragma once
// statistics.json of a Monte Carlo run (docs/montecarlo.md): the samples by status; per output,
// over the samples that reached it and ended done: n, mean, standard deviation, min and max with
// their samples, the percentiles 0.135, 2.275, 50, 97.725 and 99.865 (the -3, -2, 0, +2, +3 sigma
// points of a normal distribution); and for each latitude-longitude pair of outputs at one event,
// the 3-sigma dispersion ellipse of the impact or target point, in the deck's length unit.

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace openpost::output {

inline constexpr std::array<double, 5> kPercentiles = {0.135, 2.275, 50.0, 97.725, 99.865};

struct OutputStatistics {
  std::string name;  // the samples.csv header: 'ALTITO@3[ft]'
  std::size_t n = 0;
  double mean = 0.0;
  double sigma = 0.0;  // the sample standard deviation (n - 1)
  double min = 0.0, max = 0.0;
  std::size_t min_sample = 0, max_sample = 0;
  std::array<double, kPercentiles.size()> percentiles{};
};

struct DispersionEllipse {
  std::string latitude, longitude;  // the outputs' headers
  double mean_latitude_deg = 0.0, mean_longitude_deg = 0.0;
  double semi_major = 0.0, semi_minor = 0.0;  // 3 sigma, in `unit`
  double major_azimuth_deg = 0.0;             // of the major axis, from north, 0 to 180
  std::string unit;                           // the deck's length unit
};

struct MonteStatistics {
  std::size_t samples = 0;                                    // recorded
  std::vector<std::pair<std::string, std::size_t>> statuses;  // how many of each status
  std::vector<OutputStatistics> outputs;
  std::vector<DispersionEllipse> ellipses;
};

[[nodiscard]] std::string statistics_json(const MonteStatistics& statistics);

}  // namespace openpost::output
