// The methods' coefficients: exact consistency, the reference CSV, order conditions and the
// stability polynomial of numerical_data.md section 1.

#include <gtest/gtest.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "openpost/integrators/rk4.hpp"
#include "openpost/integrators/shanks8.hpp"

namespace openpost::integrators {
namespace {

constexpr auto& kShanks = Shanks8Method::tableau;
constexpr auto& kRk4 = Rk4Method::tableau;

// Exact, at compile time: explicit, rows of A sum to c, weights sum to 1.
static_assert(is_consistent(kShanks));
static_assert(is_consistent(kRk4));

TEST(Tableau, RowsSumToNodesExactly) {
  for (std::size_t i = 0; i < 12; ++i) {
    Fraction row{};
    for (std::size_t j = 0; j < i; ++j) row = row + kShanks.a[i][j];
    EXPECT_EQ(row, kShanks.c[i]) << "row " << i + 1 << ": " << row.num << "/" << row.den;
  }
  Fraction weights{};
  for (const Fraction& b : kShanks.b) weights = weights + b;
  EXPECT_EQ(weights, (Fraction{1, 1}));
}

TEST(Tableau, ConsistencyCheckCatchesAPerturbedCoefficient) {
  auto perturbed = kShanks;
  perturbed.a[8][3] = Fraction{-3455, 324};  // Shanks' -3456/324, one unit off
  EXPECT_FALSE(is_consistent(perturbed));
  auto implicit = kRk4;
  implicit.a[1][1] = Fraction{1, 2};
  implicit.a[1][0] = Fraction{};
  EXPECT_FALSE(is_consistent(implicit));
}

TEST(Tableau, FractionsAreReducedAndCompareByValue) {
  EXPECT_EQ((Fraction{33, 972}), (Fraction{11, 324}));
  const Fraction sum = Fraction{1, 6} + Fraction{1, 3};
  EXPECT_EQ(sum.num, 1);
  EXPECT_EQ(sum.den, 2);
}

// ../shared/reference/shanks_rk8_12_coefficients.csv: kind,i,j,numerator,denominator,value_double.
struct CsvEntry {
  std::string kind;
  std::size_t i = 0;
  std::size_t j = 0;
  Fraction value;
  double value_double = 0.0;
};

template <typename T>
T parse(const std::string& cell) {
  T v{};
  std::from_chars(cell.data(), cell.data() + cell.size(), v);
  return v;
}

std::vector<CsvEntry> read_shanks_csv() {
  const auto path = std::filesystem::path(OPENPOST_REFERENCE_DIR) / "shanks_rk8_12_coefficients.csv";
  std::ifstream file(path);
  if (!file) return {};
  std::vector<CsvEntry> out;
  std::string line;
  std::getline(file, line);  // header
  while (std::getline(file, line)) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream stream(line);
    for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
    if (cells.size() != 6) {
      ADD_FAILURE() << "malformed line: " << line;
      continue;
    }
    out.push_back({cells[0], parse<std::size_t>(cells[1]), cells[2].empty() ? 0 : parse<std::size_t>(cells[2]),
                   Fraction{parse<std::int64_t>(cells[3]), parse<std::int64_t>(cells[4])},
                   parse<double>(cells[5])});
  }
  return out;
}

TEST(Tableau, ShanksMatchesTheReferenceCsv) {
  const std::vector<CsvEntry> csv = read_shanks_csv();
  if (csv.empty()) {
    if (OPENPOST_REQUIRE_REFDATA) FAIL() << "REFERENCE DATA MISSING: shanks_rk8_12_coefficients.csv in " << OPENPOST_REFERENCE_DIR;
    GTEST_SKIP() << "REFERENCE DATA MISSING, TEST SKIPPED: shanks_rk8_12_coefficients.csv in " << OPENPOST_REFERENCE_DIR;
  }
  std::size_t a_nonzero_csv = 0;
  for (const CsvEntry& e : csv) {
    SCOPED_TRACE(e.kind + " " + std::to_string(e.i) + " " + std::to_string(e.j));
    ASSERT_GE(e.i, 1u);
    const Fraction ours = e.kind == "c"   ? kShanks.c.at(e.i - 1)
                          : e.kind == "b" ? kShanks.b.at(e.i - 1)
                                          : kShanks.a.at(e.i - 1).at(e.j - 1);
    EXPECT_EQ(ours, e.value) << ours.num << "/" << ours.den;
    // The double we use is the CSV's nearest double, bit for bit.
    EXPECT_EQ(ours.value(), e.value_double);
    if (e.kind == "a") ++a_nonzero_csv;
  }
  // The CSV lists every nonzero a_ij: we have no nonzero it lacks.
  std::size_t a_nonzero_ours = 0;
  for (const auto& row : kShanks.a)
    for (const Fraction& a : row) a_nonzero_ours += a.num != 0 ? 1u : 0u;
  EXPECT_EQ(a_nonzero_ours, a_nonzero_csv);
  EXPECT_EQ(csv.size(), 12u + 12u + a_nonzero_csv);
}

// b^T A^(k-1) e, the coefficient of z^k in the stability function R(z) of one step of y' = z y,
// in long double (64-bit mantissa) from the exact fractions.
template <std::size_t S>
long double stability_coefficient(const ButcherTableau<S>& t, int k) {
  std::array<long double, S> v{};
  v.fill(1.0L);
  for (int p = 1; p < k; ++p) {
    std::array<long double, S> next{};
    for (std::size_t i = 0; i < S; ++i)
      for (std::size_t j = 0; j < i; ++j)
        next[i] += static_cast<long double>(t.a[i][j].num) / static_cast<long double>(t.a[i][j].den) * v[j];
    v = next;
  }
  long double r = 0.0L;
  for (std::size_t i = 0; i < S; ++i)
    r += static_cast<long double>(t.b[i].num) / static_cast<long double>(t.b[i].den) * v[i];
  return r;
}

TEST(Tableau, ShanksStabilityFunctionMatchesTheReference) {
  // numerical_data.md section 1: r_k = 1/k! for k <= 8 (order 8 on linear problems), then
  // 29/2612736, -181/89579520, 11/69672960, -11/2508226560 (exact). The sums cancel by up to
  // about 1e4 (r_12 ~ 4e-9 from terms of order 1e-5), so in long double (relative precision
  // 5e-20) 1e-14 relative is ample and still tells a wrong digit anywhere in A or b.
  long double factorial = 1.0L;
  for (int k = 1; k <= 8; ++k) {
    factorial *= k;
    EXPECT_NEAR(static_cast<double>(stability_coefficient(kShanks, k) * factorial), 1.0, 1e-14) << "k = " << k;
  }
  const std::array<std::array<long double, 2>, 4> tail{{{29.0L, 2612736.0L},
                                                        {-181.0L, 89579520.0L},
                                                        {11.0L, 69672960.0L},
                                                        {-11.0L, 2508226560.0L}}};
  for (int k = 9; k <= 12; ++k) {
    const long double expected = tail[static_cast<std::size_t>(k - 9)][0] / tail[static_cast<std::size_t>(k - 9)][1];
    EXPECT_NEAR(static_cast<double>(stability_coefficient(kShanks, k) / expected), 1.0, 1e-14) << "k = " << k;
  }
  EXPECT_NEAR(static_cast<double>(stability_coefficient(kRk4, 4) * 24.0L), 1.0, 1e-15);
  EXPECT_EQ(stability_coefficient(kRk4, 5), 0.0L);  // four stages: R is a quartic
}

TEST(Tableau, QuadratureConditionsToOrderEight) {
  // sum_i b_i c_i^(k-1) = 1/k for k = 1..8: the bushy-tree order conditions, which a wrong c or b
  // breaks. Sums of 12 terms of size <= 1 in double: 1e-15 is a few rounding errors.
  for (int k = 1; k <= 8; ++k) {
    double sum = 0.0;
    for (std::size_t i = 0; i < 12; ++i) sum += kShanks.b[i].value() * std::pow(kShanks.c[i].value(), k - 1);
    EXPECT_NEAR(sum * k, 1.0, 1e-15) << "k = " << k;
  }
}

}  // namespace
}  // namespace openpost::integrators
