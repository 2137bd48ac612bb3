#include "openpost/core/text.hpp"

#include <algorithm>

namespace openpost {

char to_upper_ascii(char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }

std::string to_upper(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), to_upper_ascii);
  return out;
}

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) { return to_upper_ascii(x) == to_upper_ascii(y); });
}

std::size_t utf8_sequence_length(std::string_view text) {
  if (text.empty()) return 0;
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(0);
  if (lead < 0x80U) return 1;
  // The allowed range of the second byte (RFC 3629, section 4) excludes overlong forms,
  // surrogates and code points above U+10FFFF; later bytes are any continuation byte.
  std::size_t n = 0;
  unsigned char low = 0x80U;
  unsigned char high = 0xBFU;
  if (lead >= 0xC2U && lead <= 0xDFU) n = 2;
  if (lead >= 0xE0U && lead <= 0xEFU) n = 3;
  if (lead >= 0xF0U && lead <= 0xF4U) n = 4;
  if (lead == 0xE0U) low = 0xA0U;
  if (lead == 0xEDU) high = 0x9FU;
  if (lead == 0xF0U) low = 0x90U;
  if (lead == 0xF4U) high = 0x8FU;
  if (n == 0 || text.size() < n || byte(1) < low || byte(1) > high) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if ((byte(k) & 0xC0U) != 0x80U) return 0;
  return n;
}

std::size_t first_invalid_utf8(std::string_view text) {
  for (std::size_t k = 0; k < text.size();) {
    const std::size_t n = utf8_sequence_length(text.substr(k));
    if (n == 0) return k;
    k += n;
  }
  return std::string_view::npos;
}

}  // namespace openpost
