#pragma once

#include <cmath>
#include <fmt/format.h>
#include <string>

// How every report writes a number for people, so that "x ± e" and an absent value read
// the same in each: fixed digits, a dash where there is no value (never "nan").
namespace bijam {

enum class Sign { AsNeeded, Always };

inline std::string number_text(double x, int digits, Sign sign = Sign::AsNeeded) {
  if (!std::isfinite(x))
    return "–";
  return sign == Sign::Always ? fmt::format("{:+.{}f}", x, digits)
                              : fmt::format("{:.{}f}", x, digits);
}

// "x ± e"; x alone where e is not finite (one value has no spread to show).
inline std::string with_error(double x, double e, int digits, Sign sign = Sign::AsNeeded) {
  if (!std::isfinite(x) || !std::isfinite(e))
    return number_text(x, digits, sign);
  return number_text(x, digits, sign) + " ± " + fmt::format("{:.{}f}", e, digits);
}

} // namespace bijam
