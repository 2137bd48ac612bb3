#pragma once
// An explicit Runge-Kutta method as its Butcher array, held as exact fractions. The manual's form
// (Section VI, "Integration Methods", p. VI-12):
//   y_{n+1} = y_n + sum_i b_i k_i,   k_i = h f(x_n + c_i h, y_n + sum_{j<i} a_ij k_j).
// Each coefficient is stored as the published numerator and denominator and turned into the
// nearest double at compile time (both are exact integers in a double and IEEE division rounds
// correctly); consistency is checked in exact rational arithmetic, also at compile time.

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <numeric>

namespace openpost::integrators {

struct Fraction {
  std::int64_t num = 0;
  std::int64_t den = 1;

  [[nodiscard]] constexpr double value() const {
    return static_cast<double>(num) / static_cast<double>(den);
  }
};

// Exact sum, in lowest terms (the tableaux' denominators keep every product far inside 64 bits).
[[nodiscard]] constexpr Fraction operator+(Fraction a, Fraction b) {
  const std::int64_t num = a.num * b.den + b.num * a.den;
  const std::int64_t den = a.den * b.den;
  const std::int64_t g = std::gcd(num, den);  // >= 1: den >= 1
  return Fraction{num / g, den / g};
}

// Equality of the rational numbers, whatever the representation (33/972 == 11/324).
[[nodiscard]] constexpr bool operator==(Fraction a, Fraction b) { return a.num * b.den == b.num * a.den; }

template <std::size_t S>
struct ButcherTableau {
  std::array<Fraction, S> c{};
  std::array<std::array<Fraction, S>, S> a{};  // a[i][j], zero for j >= i (explicit)
  std::array<Fraction, S> b{};
};

// A row of coefficients written, as Shanks writes them, over one common denominator:
// row_over<S>(36, {-21, 0, 0, 76}) is [-21/36, 0, 0, 76/36, 0, ...].
template <std::size_t S>
[[nodiscard]] constexpr std::array<Fraction, S> row_over(std::int64_t den,
                                                         std::initializer_list<std::int64_t> nums) {
  std::array<Fraction, S> out{};
  std::size_t j = 0;
  for (const std::int64_t n : nums) out[j++] = Fraction{n, den};
  return out;
}

// True when the array is explicit (a_ij = 0 for j >= i), every row of A sums to its c_i and the
// weights sum to 1, all exactly.
template <std::size_t S>
[[nodiscard]] constexpr bool is_consistent(const ButcherTableau<S>& t) {
  Fraction weights{};
  for (std::size_t i = 0; i < S; ++i) {
    Fraction row{};
    for (std::size_t j = 0; j < S; ++j) {
      if (j >= i && t.a[i][j] != Fraction{}) return false;
      row = row + t.a[i][j];
    }
    if (row != t.c[i]) return false;
    weights = weights + t.b[i];
  }
  return weights == Fraction{1, 1};
}

// The coefficients as doubles, each the nearest double to its fraction.
template <std::size_t S>
struct TableauValues {
  std::array<double, S> c{};
  std::array<std::array<double, S>, S> a{};
  std::array<double, S> b{};

  constexpr explicit TableauValues(const ButcherTableau<S>& t) {
    for (std::size_t i = 0; i < S; ++i) {
      c[i] = t.c[i].value();
      b[i] = t.b[i].value();
      for (std::size_t j = 0; j < S; ++j) a[i][j] = t.a[i][j].value();
    }
  }
};

}  // namespace openpost::integrators
