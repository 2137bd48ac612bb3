#include "openpost/output/statistics_json.hpp"

#include <nlohmann/json.hpp>

#include <fmt/format.h>

namespace openpost::output {

std::string statistics_json(const MonteStatistics& s) {
  using nlohmann::ordered_json;
  ordered_json out;
  out["samples"] = s.samples;
  out["status"] = ordered_json::object();
  for (const auto& [status, count] : s.statuses) out["status"][status] = count;
  out["outputs"] = ordered_json::object();
  for (const OutputStatistics& o : s.outputs) {
    ordered_json entry{{"n", o.n}};
    if (o.n > 0) {
      entry["mean"] = o.mean;
      entry["sigma"] = o.sigma;
      entry["min"] = {{"value", o.min}, {"sample", o.min_sample}};
      entry["max"] = {{"value", o.max}, {"sample", o.max_sample}};
      entry["percentiles"] = ordered_json::object();
      for (std::size_t k = 0; k < kPercentiles.size(); ++k) entry["percentiles"][fmt::format("{}", kPercentiles[k])] = o.percentiles[k];
    }
    out["outputs"][o.name] = std::move(entry);
  }
  out["ellipses_3sigma"] = ordered_json::array();
  for (const DispersionEllipse& e : s.ellipses)
    out["ellipses_3sigma"].push_back({{"latitude", e.latitude},
                                      {"longitude", e.longitude},
                                      {"center[deg]", {e.mean_latitude_deg, e.mean_longitude_deg}},
                                      {fmt::format("semi_major[{}]", e.unit), e.semi_major},
                                      {fmt::format("semi_minor[{}]", e.unit), e.semi_minor},
                                      {"major_axis_azimuth[deg]", e.major_azimuth_deg}});
  return out.dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace openpost::output
