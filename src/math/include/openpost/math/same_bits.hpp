#pragma once
// Bit-for-bit equality of numbers: a value computed from the very same input can be reused (a
// stepper's end-point derivative, a multistep history, the cosine and sine of a held steering
// angle). Unlike ==, it tells -0 from +0 and finds a NaN equal to itself.

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>

namespace openpost::math {

[[nodiscard]] inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// Every element, by one memcmp (vectorized, unlike an element loop with early exit).
[[nodiscard]] inline bool same_bits(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

}  // namespace openpost::math
