#pragma once
// Joins constexpr arrays into one, in order: the dictionaries are declared by topic (one file
// each) and searched as one array.

#include <array>
#include <cstddef>

namespace openpost {

template <typename T, std::size_t... N>
[[nodiscard]] constexpr std::array<T, (N + ... + 0)> concat_arrays(const std::array<T, N>&... parts) {
  std::array<T, (N + ... + 0)> out{};
  std::size_t next = 0;
  ((void)[&] {
    for (const T& item : parts) out[next++] = item;
  }(), ...);
  return out;
}

}  // namespace openpost
