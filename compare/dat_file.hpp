#pragma once

#include <cmath>
#include <concepts>
#include <fmt/format.h>
#include <string>

// The .dat files every figure reads (gnuplot's whitespace columns): how a number
// is written and how a row is put together, the same for every report.
namespace bijam {

// Nine significant digits, and "NaN" for an absent or non-finite value, which the
// scripts declare missing (set datafile missing "NaN").
inline std::string dat(double x) {
  return std::isfinite(x) ? fmt::format("{:.9g}", x) : std::string("NaN");
}

// One line of columns separated by single spaces: floating-point values through
// dat(), counts and flags as integers.
template <class... Columns> std::string dat_row(const Columns&... columns) {
  std::string out;
  auto put = [&](const auto& c) {
    if (!out.empty())
      out += ' ';
    if constexpr (std::floating_point<std::decay_t<decltype(c)>>)
      out += dat(c);
    else
      out += fmt::format("{}", c);
  };
  (put(columns), ...);
  return out + '\n';
}

} // namespace bijam
