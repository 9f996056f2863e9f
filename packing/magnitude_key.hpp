#pragma once

#include <bit>
#include <cstdint>
#include <limits>

namespace bijam {

// The largest |x| over an array, found inside a loop that must stay SIMD: a max
// of doubles is not vectorised by GCC without -ffast-math (NaN and signed-zero
// rules), and one of 64-bit integers needs SSE4.2, but one of 32-bit integers
// vectorises on plain SSE2 as a compare and select. The high 32 bits of |x|
// (sign, exponent and 20 bits of mantissa) are ordered as |x| is, so their max
// bounds the largest |x| to a millionth.
inline std::int32_t magnitude_key(double x) {
  return static_cast<std::int32_t>((std::bit_cast<std::uint64_t>(x) >> 32) & 0x7fffffffu);
}

// Above every |x| whose magnitude_key(x) <= key: infinite once key is that of an
// infinity or a NaN, so a bound built from it never passes for a finite one.
inline double above_magnitude_key(std::int32_t key) {
  constexpr std::int32_t infinite = 0x7ff00000;
  if (key >= infinite - 1)
    return std::numeric_limits<double>::infinity();
  return std::bit_cast<double>(static_cast<std::uint64_t>(key + 1) << 32);
}

} // namespace bijam
