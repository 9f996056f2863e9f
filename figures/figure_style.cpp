#include "figures/figure_style.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <utility>

namespace bijam {

namespace {

// matplotlib's viridis at eleven evenly spaced points; gnuplot interpolates between them
// in RGB, which stays within a shade of the full table.
constexpr std::pair<double, const char*> viridis[] = {
    {0.0, "#440154"}, {0.1, "#482475"}, {0.2, "#414487"}, {0.3, "#355f8d"},
    {0.4, "#2a788e"}, {0.5, "#21918c"}, {0.6, "#22a884"}, {0.7, "#44bf70"},
    {0.8, "#7ad151"}, {0.9, "#bddf26"}, {1.0, "#fde725"}};

constexpr std::pair<double, const char*> red_blue[] = {
    {0.0, "#2166ac"}, {0.25, "#92c5de"}, {0.5, "#f7f7f7"}, {0.75, "#f4a582"}, {1.0, "#b2182b"}};

} // namespace

std::string figure_extension(FigureFormat format) {
  return std::string(".") + figure_format_names.name(format);
}

std::string picture_name(const std::string& stem, FigureFormat format) {
  return stem + figure_extension(format);
}

std::string figure_format_label(FigureFormat format) {
  std::string s = figure_format_names.name(format);
  for (char& c : s)
    c = static_cast<char>(c - 'a' + 'A');
  return s;
}

std::string terminal_lines(FigureFormat format, const std::string& width,
                           const std::string& height) {
  std::string s = "set encoding utf8\n";
  switch (format) {
  case FigureFormat::Png:
    // GPVAL_TERMINALS padded with spaces, so that a name at either end matches too.
    s += fmt::format("if (strstrt(' ' . GPVAL_TERMINALS . ' ', ' pngcairo ') > 0) {{\n"
                     "  set terminal pngcairo size {0},{1} enhanced font 'sans,12'\n"
                     "}} else {{\n"
                     "  set terminal png size {0},{1} enhanced\n"
                     "}}\n",
                     width, height);
    break;
  case FigureFormat::Pdf:
    // At 144 pixels to the inch, with lines and points at half their nominal width, the
    // PDF has the PNG's proportions of text, lines and markers to the plot (compared
    // against pngcairo, rasterised): a restyled script looks alike in both.
    s += fmt::format("set terminal pdfcairo size ({0})/144.0 in,({1})/144.0 in enhanced "
                     "font 'sans,12' linewidth 0.5 pointscale 0.5\n",
                     width, height);
    break;
  case FigureFormat::Svg:
    s += fmt::format("set terminal svg size {},{} enhanced font 'sans,12' background "
                     "rgb 'white'\n",
                     width, height);
    break;
  }
  return s;
}

std::string sequential_palette(double top) {
  top = std::clamp(top, 0.1, 1.0);
  std::string stops;
  for (const auto& [x, colour] : viridis)
    if (x <= top + 1e-12)
      stops += fmt::format("{}{:g} '{}'", stops.empty() ? "" : ", ", x, colour);
  return "set palette defined (" + stops + ")\n";
}

std::string diverging_palette() {
  std::string stops;
  for (const auto& [x, colour] : red_blue)
    stops += fmt::format("{}{:g} '{}'", stops.empty() ? "" : ", ", x, colour);
  return "set palette defined (" + stops + ")\n";
}

std::string distinct_colours() {
  // Tableau's ten, then darker and brighter ones for longer lists (the paper's grid has
  // sixteen size ratios).
  return "#1f77b4 #d62728 #2ca02c #ff7f0e #9467bd #17becf #8c564b #e377c2 #7f7f7f #bcbd22 "
         "#000080 #00a86b #ff1493 #a0522d #4b0082 #2f4f4f";
}

} // namespace bijam
