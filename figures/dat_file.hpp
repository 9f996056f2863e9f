#pragma once

#include <cmath>
#include <fmt/format.h>
#include <string>

// The .dat files every figure reads (gnuplot's whitespace columns): how a number
// is written, the same for every report.
namespace bijam {

// Nine significant digits, and "NaN" for an absent or non-finite value, which the
// scripts declare missing (set datafile missing "NaN").
inline std::string dat(double x) {
  return std::isfinite(x) ? fmt::format("{:.9g}", x) : std::string("NaN");
}

} // namespace bijam
