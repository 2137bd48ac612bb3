// A search whose stop is requested (SearchSettings::stop: SIGINT or SIGTERM in `openpost run`)
// ends before its next evaluation is used, whatever the method, and returns its last iterate.
#include <gtest/gtest.h>

#include <stop_token>
#include <vector>

#include "openpost/optimize/search.hpp"
#include "test_problems.hpp"

namespace openpost::optimize {
namespace {

class Interruption : public ::testing::TestWithParam<SearchMethod> {};

TEST_P(Interruption, EndsTheSearchWithItsLastIterate) {
  const test::Hs71 model;
  std::stop_source stop;
  std::vector<IterationReport> reports;
  SearchSettings settings;
  settings.max_iterations = 100;
  settings.stop = stop.get_token();
  settings.threads = 1;
  settings.on_iteration = [&](const IterationReport& r) {
    reports.push_back(r);
    if (r.iteration == 2) stop.request_stop();
  };
  const SearchResult result = solve(GetParam(), model, test::Hs71::spec(1e-6), settings);
  EXPECT_TRUE(result.interrupted);
  EXPECT_FALSE(result.converged);
  EXPECT_EQ(result.reason, "interrupted after iteration 2");
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.back().iteration, 2u);  // none after the request
  EXPECT_EQ(result.iterations, 2u);
  EXPECT_EQ(result.u, reports.back().u);
  EXPECT_EQ(result.evaluations, reports.back().evaluations);
  EXPECT_TRUE(result.final_values.failure.has_value());
}

TEST_P(Interruption, BeforeTheFirstIterationGivesTheStart) {
  const test::Hs71 model;
  std::stop_source stop;
  stop.request_stop();
  SearchSettings settings;
  settings.stop = stop.get_token();
  const SearchResult result = solve(GetParam(), model, test::Hs71::spec(1e-6), settings);
  EXPECT_TRUE(result.interrupted);
  EXPECT_EQ(result.reason, "interrupted before the first iteration");
  EXPECT_EQ(result.u, (std::vector<double>{1.0, 5.0, 5.0, 1.0}));
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, Interruption,
                         ::testing::Values(SearchMethod::pga, SearchMethod::target, SearchMethod::steepest_descent,
                                           SearchMethod::conjugate_gradient, SearchMethod::davidon,
                                           SearchMethod::slsqp));

}  // namespace
}  // namespace openpost::optimize
