#pragma once

#include "packing/name_table.hpp"

#include <string>

// What every bijam figure shares, so that the reports and `bijam render` look alike
// and take one --format: the gnuplot terminal of each picture format and the colour
// scales (one sequential, one diverging, one set of distinct hues).
namespace bijam {

enum class FigureFormat { Png, Pdf, Svg };

inline constexpr NameTable<FigureFormat, 3> figure_format_names{
    {{{FigureFormat::Png, "png"}, {FigureFormat::Pdf, "pdf"}, {FigureFormat::Svg, "svg"}}}};

// ".png", ".pdf" or ".svg".
std::string figure_extension(FigureFormat format);

// stem + the format's extension: the name a report gives a figure.
std::string picture_name(const std::string& stem, FigureFormat format);

// "PNG", "PDF" or "SVG", for messages.
std::string figure_format_label(FigureFormat format);

// The lines that open a script: UTF-8 text (the Greek letters of the labels) and
// the terminal of `format` for a picture of width x height pixels (gnuplot
// expressions, such as "1100" or "width"). PNG: pngcairo where this gnuplot has it,
// its plain png terminal otherwise; PDF: pdfcairo at the size the PNG's text and
// lines would have in print; SVG: gnuplot's svg terminal on white. The output is set
// by the script itself.
std::string terminal_lines(FigureFormat format, const std::string& width,
                           const std::string& height);

// `set palette defined (...)` of the sequential scale, for magnitudes: viridis,
// perceptually uniform and readable in grey, from a handful of its stops. A `top`
// below 1 ends the scale there, for lines and points on white, on which viridis'
// last yellow hardly shows.
std::string sequential_palette(double top = 1.0);

// `set palette defined (...)` of the diverging scale, for signed differences: blue
// below, white at the middle of the colour range, red above (ColorBrewer RdBu).
std::string diverging_palette();

// The colours of the two species wherever a figure draws one line per species (n_L, n_S).
inline constexpr const char* large_disk_colour = "#1f4e9c";
inline constexpr const char* small_disk_colour = "#e07020";

// Hues told apart at a glance, for one series per value of an unordered or
// few-valued parameter: a gnuplot word list, "#1f77b4 #d62728 ...".
std::string distinct_colours();

} // namespace bijam
