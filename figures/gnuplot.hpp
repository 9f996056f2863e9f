#pragma once

#include "figures/figure_style.hpp"

#include <filesystem>
#include <string>
#include <vector>

// The one figure runner: how every report and `bijam render` find gnuplot, run it on a
// script bijam wrote, and decide that it drew a whole picture.
namespace bijam {

// The gnuplot executable on PATH, or empty.
std::string find_gnuplot();

// The first line of `gnuplot --version` run in folder. Throws InputError (one line, what to
// install) when gnuplot cannot be run or fails there.
std::string gnuplot_version(const std::string& gnuplot, const std::filesystem::path& folder);

// Whether path is a whole picture of `format`: a PNG's signature and closing IEND
// chunk, a PDF's header and %%EOF, an SVG's XML opening and closing </svg>.
bool is_complete_picture(const std::string& path, FigureFormat format);

// Whether path is a whole picture of `format` that a bijam script beside it
// (NAME.gp) draws: a picture bijam may replace.
bool is_bijam_picture(const std::string& path, FigureFormat format);

struct Drawing {
  std::vector<std::string> arguments; // gnuplot's, after the executable
  std::filesystem::path folder;       // where gnuplot runs
  std::string script;                 // the script, as messages name it
  std::filesystem::path picture;      // what it draws (relative to folder, or absolute)
  std::string picture_name;           // the picture as messages name it
  FigureFormat format = FigureFormat::Png;
  std::string kept; // ends the full-disk message: what stays as it was
};

// Runs gnuplot and requires exit status 0 and a whole picture. Throws std::runtime_error
// with gnuplot's own last message when it fails or draws nothing, and WriteError when the
// picture was cut short (a full disk).
void draw_picture(const std::string& gnuplot, const Drawing& d);

} // namespace bijam
