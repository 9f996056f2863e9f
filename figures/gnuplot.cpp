#include "figures/gnuplot.hpp"

#include "figures/process.hpp"
#include "io/atomic_file.hpp"
#include "io/file_ends.hpp"
#include "packing/error.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fmt/format.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace bijam {

namespace fs = std::filesystem;

bool is_complete_picture(const std::string& path, FigureFormat format) {
  // Each format's closing mark is what a picture cut short by a full disk lacks.
  switch (format) {
  case FigureFormat::Png: {
    static const char iend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', '\xae', '\x42', '\x60', '\x82'};
    const std::string tail = tail_of(path, 12);
    return head_of(path, 8) == std::string("\x89PNG\r\n\x1a\n", 8) && tail.size() == 12 &&
           std::memcmp(tail.data(), iend, 12) == 0;
  }
  case FigureFormat::Pdf:
    return head_of(path, 5) == "%PDF-" && tail_of(path, 1024).find("%%EOF") != std::string::npos;
  case FigureFormat::Svg: {
    const std::string head = head_of(path, 5);
    return (head == "<?xml" || head.rfind("<svg", 0) == 0) &&
           tail_of(path, 256).find("</svg>") != std::string::npos;
  }
  }
  return false;
}

bool is_bijam_picture(const std::string& path, FigureFormat format) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec) || !is_complete_picture(path, format))
    return false;
  const std::string script = fs::path(path).replace_extension(".gp").string();
  return head_of(script, 512).find("\n# Written by bijam") != std::string::npos;
}

std::string find_gnuplot() {
  const char* path = std::getenv("PATH");
  if (!path)
    return {};
  const std::string dirs(path);
  std::size_t start = 0;
  while (start <= dirs.size()) {
    std::size_t colon = dirs.find(':', start);
    if (colon == std::string::npos)
      colon = dirs.size();
    const std::string dir = dirs.substr(start, colon - start);
    const std::string exe = (dir.empty() ? std::string(".") : dir) + "/gnuplot";
    struct stat st {};
    if (::stat(exe.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(exe.c_str(), X_OK) == 0)
      return exe;
    start = colon + 1;
  }
  return {};
}

std::string gnuplot_version(const std::string& gnuplot, const fs::path& folder) {
  const ProcessRun r = run_process({gnuplot, "--version"}, folder.string());
  if (!r.started)
    throw InputError(fmt::format("gnuplot ('{}') is not installed or cannot be run; the "
                                 "figures need it (Debian: apt-get install gnuplot-nox), or "
                                 "give its path with --gnuplot",
                                 gnuplot));
  if (r.status != 0)
    throw InputError(fmt::format("'{} --version' failed (exit status {}): {}", gnuplot, r.status,
                                 first_lines(r.output, 2)));
  return first_lines(r.output, 1);
}

void draw_picture(const std::string& gnuplot, const Drawing& d) {
  std::vector<std::string> argv{gnuplot};
  argv.insert(argv.end(), d.arguments.begin(), d.arguments.end());
  const ProcessRun r = run_process(argv, d.folder.string());
  if (!r.started || r.status != 0) {
    const std::string why = last_line(r.output);
    throw std::runtime_error(fmt::format("gnuplot failed on {} (exit status {}){}{}", d.script,
                                         r.status, why.empty() ? "" : ": ", why));
  }
  const fs::path where = d.picture.is_absolute() ? d.picture : d.folder / d.picture;
  std::error_code ec;
  if (!fs::is_regular_file(where, ec) || fs::file_size(where, ec) == 0)
    throw std::runtime_error(fmt::format("gnuplot ran {} but left no {} for {}", d.script,
                                         figure_format_label(d.format), d.picture_name));
  if (!is_complete_picture(where.string(), d.format))
    throw WriteError(fmt::format("cannot write '{}': gnuplot's picture was cut short (no space "
                                 "left?); {}",
                                 d.picture_name, d.kept));
}

} // namespace bijam
