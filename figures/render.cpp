#include "figures/render.hpp"

#include "backbone/transitions.hpp"
#include "figures/gnuplot.hpp"
#include "io/atomic_file.hpp"
#include "packing/error.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace bijam {

namespace fs = std::filesystem;

namespace {

// Colours of the paper's Fig. 3.
constexpr const char* colour_backbone = "0x00c8e0"; // cyan, Z >= 4
constexpr const char* colour_marginal = "0x2040c0"; // blue, Z = 3
constexpr const char* colour_rattler = "0xd62728";  // red,  Z < 3

std::string base_name(const std::string& path) {
  return fs::path(path).filename().string();
}

// A gnuplot single-quoted string: no escapes inside but '' for one quote.
std::string single_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s)
    out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// A gnuplot double-quoted string, used where enhanced text or \n is wanted.
std::string double_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '"' || c == '\\')
      out += '\\';
    out += c;
  }
  return out + "\"";
}

// A title as a comment line: its line breaks become "; ".
std::string comment(const std::string& s) {
  std::string out;
  for (char c : s)
    out += c == '\n' ? std::string("; ") : std::string(1, c);
  return out;
}

std::string number(double x) {
  return fmt::format("{}", x);
}

// A number as a gnuplot constant: never an integer literal, as gnuplot divides
// integers as integers (L = 8 would make L / 3 equal 2).
std::string real(double x) {
  std::string s = number(x);
  if (s.find_first_of(".eEn") == std::string::npos)
    s += ".0";
  return s;
}

} // namespace

std::string enhanced_literal(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (std::strchr("\\^_@&~{}", c))
      out += '\\';
    out += c;
  }
  return out;
}

std::string script_head(const FigureFiles& files, const std::string& what, int width, int height) {
  return fmt::format("# {}\n"
                     "# Written by bijam with its data in {}; restyle freely, then redraw with\n"
                     "#   gnuplot {}\n"
                     "# run in this folder.\n"
                     "if (!exists(\"outfile\")) outfile = {}\n",
                     comment(what), base_name(files.data), base_name(files.script),
                     single_quoted(base_name(files.picture))) +
         terminal_lines(files.format, std::to_string(width), std::to_string(height)) +
         "set output outfile\n";
}

FigureFiles figure_files(const std::string& picture, FigureFormat format) {
  const fs::path p(picture);
  if (p.extension() != figure_extension(format) || p.stem().empty())
    throw InputError(fmt::format("the picture '{}' must be a {} file name (its data and gnuplot "
                                 "script are written beside it as .dat and .gp)",
                                 picture, figure_extension(format)));
  FigureFiles f;
  f.format = format;
  f.picture = picture;
  f.data = fs::path(p).replace_extension(".dat").string();
  f.script = fs::path(p).replace_extension(".gp").string();
  return f;
}

namespace {

// The script's `set title`: the markup where there is one, else the plain text as it is.
std::string title_line(const FigureTitle& title) {
  return title.markup.empty() ? fmt::format("set title {} noenhanced\n", double_quoted(title.plain))
                              : fmt::format("set title {}\n", double_quoted(title.markup));
}

// The legend's heading: what the colours are, and what the title's n_L and n_S count.
std::string colour_rule_text(const std::string& backbone_rule) {
  if (backbone_rule == backbone_rule_names.name(BackboneRule::Paper))
    return "colour: contacts Z of each disk, the paper's classes (Fig. 3), which its n_L, "
           "n_S count";
  const std::string rule = backbone_rule.empty() ? std::string("unrecorded") : backbone_rule;
  return "colour: contacts Z of each disk, the paper's classes (Fig. 3); n_L, n_S count the " +
         enhanced_literal(rule) + " backbone";
}

} // namespace

Figure state_figure(const FullState& state, const FigureFiles& files, const FigureTitle& title,
                    const std::string& backbone_rule) {
  const Packing& p = state.packing;
  const std::size_t n = p.size();
  if (state.z.size() != n)
    throw InputError("the state holds no Z for every disk");
  const double box = p.box;

  Figure fig;
  std::string& d = fig.data;
  d += fmt::format("# {}\n", comment(title.plain));
  d += fmt::format("# box side L = {} (d_L = 1); a disk crossing an edge is repeated on the other "
                   "side\n",
                   number(box));
  d += "# x y r class Z disk; class by the disk's contacts Z, as in the paper's Fig. 3, whatever\n"
       "# rule chose the run's backbone: 0 Z < 3, 1 Z = 3, 2 Z >= 4\n";
  std::size_t counts[3] = {0, 0, 0}, n_small = 0;
  for (int block = 0; block < 2; ++block) {
    const Species want = block == 0 ? Species::Large : Species::Small;
    d += fmt::format("# block {}: {} disks\n", block, block == 0 ? "large" : "small");
    for (std::size_t i = 0; i < n; ++i) {
      if (p.species[i] != want)
        continue;
      // Coloured by Z as in the paper's Fig. 3, whatever rule chose the backbone.
      const int cls = state.z[i] >= 4 ? 2 : (state.z[i] == 3 ? 1 : 0);
      ++counts[std::clamp(cls, 0, 2)];
      n_small += block;
      const double r = p.radius[i];
      const double x0 = p.pos[2 * i] - box * std::floor(p.pos[2 * i] / box);
      const double y0 = p.pos[2 * i + 1] - box * std::floor(p.pos[2 * i + 1] / box);
      for (int sx = -1; sx <= 1; ++sx)
        for (int sy = -1; sy <= 1; ++sy) {
          const double x = x0 + sx * box, y = y0 + sy * box;
          if (x + r > 0.0 && x - r < box && y + r > 0.0 && y - r < box)
            d += fmt::format("{} {} {} {} {} {}\n", number(x), number(y), number(r), cls,
                             state.z[i], i + 1);
        }
    }
    d += "\n\n";
  }

  std::string& s = fig.script;
  s = script_head(files, title.plain, 1000, 1100);
  const std::string data = single_quoted(base_name(files.data));
  s += fmt::format("L = {}\n", real(box));
  // Gnuplot drops a circle whose centre lies outside the plotted range, so the
  // range reaches a diameter beyond the box (every image drawn lies within it) and
  // white masks over the margins, drawn after the disks, cut them at the box.
  s += fmt::format("m = {}\n", real(2.0 * *std::max_element(p.radius.begin(), p.radius.end())));
  s += fmt::format("backbone = {}; marginal = {}; rattler = {}\n", colour_backbone, colour_marginal,
                   colour_rattler);
  s += "colour(c) = c == 2 ? backbone : (c == 1 ? marginal : rattler)\n";
  s += "outline = 0x202020\n";
  s += "mx(i) = i == 0 ? -m / 2 : (i == 1 ? L + m / 2 : L / 2)\n"
       "my(i) = i < 2 ? L / 2 : (i == 2 ? -m / 2 : L + m / 2)\n"
       "mw(i) = i < 2 ? m / 2 : L / 2 + m\n"
       "mh(i) = i < 2 ? L / 2 + m : m / 2\n";
  s += title_line(title);
  s += "set size ratio -1\n"
       "set xrange [-m:L + m]\nset yrange [-m:L + m]\n"
       "unset border\n"
       "set object 1 rect from 0, 0 to L, L front fs empty border lc rgb 'black' lw 1.5\n"
       "set tics out front\n"
       "set xtics axis nomirror 0, 1, L\nset ytics axis nomirror 0, 1, L\n"
       // In the margin, in front of the masks that would hide an axis label.
       "set label \"x / d_L\" at L / 2, -0.7 * m center front\n"
       "set label \"y / d_L\" at -0.7 * m, L / 2 center rotate by 90 front\n";
  s += fmt::format("set key outside below center horizontal maxrows 2 spacing 1.5 title {}\n",
                   double_quoted(colour_rule_text(backbone_rule)));
  // Small disks have an outline too: at delta near 0.4 a small disk of a large one's
  // colour touching it would otherwise merge into it.
  s += fmt::format("plot {} index 0 using 1:2:3:(colour($4)) with circles lc rgb variable "
                   "lw 1.2 fs solid 1.0 border lc rgb outline notitle, \\\n",
                   data);
  if (n_small > 0)
    s += fmt::format("     {} index 1 using 1:2:3:(colour($4)) with circles lc rgb variable "
                     "lw 0.6 fs solid 1.0 border lc rgb outline notitle, \\\n",
                     data);
  s += "     [i=0:3:1] '+' using (mx(i)):(my(i)):(mw(i)):(mh(i)) with boxxyerror fs solid 1.0 "
       "noborder lc rgb 'white' notitle, \\\n";
  // Colours are by Z (the paper's Fig. 3); the backbone the run used may be the
  // pruned rigid cluster, so the legend names Z, not "backbone".
  s += fmt::format("     NaN with points pt 7 ps 3 lc rgb backbone title \"Z ≥ 4 ({})\", "
                   "\\\n",
                   counts[2]);
  s += fmt::format("     NaN with points pt 7 ps 3 lc rgb marginal title \"Z = 3 ({})\", "
                   "\\\n",
                   counts[1]);
  s += fmt::format("     NaN with points pt 7 ps 3 lc rgb rattler title \"Z < 3 ({})\", "
                   "\\\n",
                   counts[0]);
  s += fmt::format("     NaN with points pt 6 ps 3.5 lw 2 lc rgb outline title \"large ({}): "
                   "thick outline\"",
                   n - n_small);
  if (n_small > 0)
    s += fmt::format(", \\\n     NaN with points pt 6 ps 2 lw 0.8 lc rgb outline title \"small "
                     "({}): thin outline\"",
                     n_small);
  s += "\n";
  return fig;
}

Figure fractions_figure(const RunResult& run, const FigureFiles& files, bool of_all,
                        const FigureTitle& title) {
  Figure fig;
  std::string& d = fig.data;
  d += fmt::format("# {}\n", comment(title.plain));
  d += "# one block per branch, in phi order; n_L = N_L^c / N_L, n_S = N_S^c / N_S,\n"
       "# n_L_of_all = N_L^c / N, n_S_of_all = N_S^c / N\n";
  struct Block {
    std::string branch;
    int index;
    std::size_t states;
  };
  std::vector<Block> blocks;
  // The phi range of the states with a rigid cluster: below it every fraction is 0.
  double phi_rigid = std::numeric_limits<double>::infinity();
  double phi_max = -std::numeric_limits<double>::infinity();
  for (const Trace& t : run.traces) {
    if (t.states.empty())
      continue;
    std::vector<const StateObservables*> states;
    for (const StateObservables& st : t.states)
      states.push_back(&st);
    // Bisections append their states after the branch's regular steps.
    std::stable_sort(states.begin(), states.end(),
                     [](const auto* a, const auto* b) { return a->phi < b->phi; });
    d += fmt::format("# block {}: {}\n# phi n_L n_S n_L_of_all n_S_of_all P "
                     "E Z\n",
                     blocks.size(), t.branch);
    for (const StateObservables* st : states) {
      phi_max = std::max(phi_max, st->phi);
      if (st->n_large > 0.0 || st->n_small > 0.0)
        phi_rigid = std::min(phi_rigid, st->phi);
    }
    for (const StateObservables* st : states)
      d += fmt::format("{} {} {} {} {} {} {} {}\n", number(st->phi), number(st->n_large),
                       number(st->n_small), number(st->n_large_of_all), number(st->n_small_of_all),
                       number(st->pressure), number(st->energy_per_particle), number(st->z_mean));
    d += "\n\n";
    blocks.push_back({t.branch, static_cast<int>(blocks.size()), states.size()});
  }
  if (blocks.empty())
    throw InputError("the run holds no trace states to draw");

  std::string& s = fig.script;
  s = script_head(files, title.plain, 1000, 700);
  s += title_line(title);
  s += fmt::format("# columns: 2, 3 per species; 4, 5 over all N\n"
                   "cL = {}; cS = {}\n",
                   of_all ? 4 : 2, of_all ? 5 : 3);
  const ParameterValue* rule = run.parameters.find("backbone_rule");
  const bool paper =
      rule && std::holds_alternative<std::string>(*rule) && std::get<std::string>(*rule) == "paper";
  const char* backbone = paper ? "backbone (Z ≥ 4)" : "rigid cluster (pruned: Z < 3 removed)";
  const Transitions& tr = run.transitions;
  if (tr.count > 0)
    phi_rigid = std::min(phi_rigid, tr.phi_j1);
  if (std::isfinite(phi_rigid) && phi_max > phi_rigid) {
    // Most of a compression branch has no rigid cluster: a flat zero that would take
    // most of the width. The axis starts a little below the first rigid state.
    const double margin = std::max(0.1 * (phi_max - phi_rigid), 0.002);
    s += fmt::format("# The phi axis starts just below the first state with a rigid cluster; "
                     "`set autoscale xfix`\n# shows every state.\n"
                     "set xrange [{}:{}]\n",
                     real(phi_rigid - margin), real(phi_max + 0.02 * (phi_max - phi_rigid)));
    s += fmt::format("set xlabel \"φ   (below φ = {:.4f} no disk is in the {}: n_L = n_S = "
                     "0)\"\n",
                     phi_rigid, paper ? "backbone" : "rigid cluster");
  } else {
    s += "set autoscale xfix\nset xlabel \"φ\"\n";
  }
  s += of_all ? fmt::format("set ylabel \"fraction in the {}, over N\"\n", backbone)
              : fmt::format("set ylabel \"fraction of each species in the {}\"\n", backbone);
  // The key below the axes: inside, wherever it went, it would cover a rise at some
  // transition.
  s += "set yrange [-0.02:1.02]\nset key outside below center horizontal maxcols 2 box\nset "
       "grid\n";
  // phi_J1 labelled on the left of its line and phi_J2 on the right of its own: close
  // transitions never put one label over the other.
  if (tr.count > 0) {
    s += fmt::format("phiJ1 = {}\n", real(tr.phi_j1));
    s += "set arrow from phiJ1, graph 0 to phiJ1, graph 1 nohead dt 2 lw 1.5 lc rgb 'black'\n"
         "set label \"φ_{J1}\" at phiJ1, graph 1.03 right offset -0.3, 0\n";
  }
  if (tr.phi_j2) {
    s += fmt::format("phiJ2 = {}\n", real(*tr.phi_j2));
    s += "set arrow from phiJ2, graph 0 to phiJ2, graph 1 nohead dt 2 lw 1.5 lc rgb 'gray30'\n"
         "set label \"φ_{J2}\" at phiJ2, graph 1.03 left offset 0.3, 0\n";
  }
  // The threshold is a line on this plot only for the normalisation it applies to.
  const ParameterValue* ns = run.parameters.find("ns_threshold");
  const ParameterValue* norm = run.parameters.find("ns_normalisation");
  if (ns && norm && std::holds_alternative<double>(*ns) &&
      std::holds_alternative<std::string>(*norm) &&
      (std::get<std::string>(*norm) == ns_normalisation_names.name(true)) == of_all) {
    s += fmt::format("nSstar = {}\n", real(std::get<double>(*ns)));
    s += "set arrow from graph 0, first nSstar to graph 1, first nSstar nohead dt 3 lc rgb "
         "'gray50'\n"
         // At the right end, where the fractions have long passed it: at the left the
         // label would sit on the rise through the transitions.
         "set label \"n_S^* = \" . sprintf(\"%g\", nSstar) at graph 0.99, first nSstar right "
         "offset 0, 0.7\n";
  }
  const std::string data = single_quoted(base_name(files.data));
  std::vector<std::string> clauses;
  for (const Block& b : blocks) {
    const bool main = b.branch == "decompression";
    // A dynamic trace samples hundreds of states: points would bury its line.
    const bool points = b.states <= 150;
    const std::string style = std::string(points ? "linespoints " : "lines ") +
                              (main ? "lw 2.5" : "lw 1 dt 4") +
                              (points ? (main ? " pt 7 ps 0.9" : " pt 6 ps 0.7") : "");
    clauses.push_back(fmt::format("{} index {} using 1:cL with {} lc rgb '{}' "
                                  "title \"n_L, {}\"",
                                  clauses.empty() ? data : "''", b.index, style,
                                  large_disk_colour, b.branch));
    clauses.push_back(fmt::format("'' index {} using 1:cS with {} lc rgb '{}' "
                                  "title \"n_S, {}\"",
                                  b.index, style, small_disk_colour, b.branch));
  }
  s += "plot ";
  for (std::size_t k = 0; k < clauses.size(); ++k)
    s += (k ? ", \\\n     " : "") + clauses[k];
  s += "\n";
  return fig;
}

void render_figure(const Figure& figure, const FigureFiles& files) {
  std::string gnuplot = find_gnuplot();
  if (gnuplot.empty())
    throw InputError("gnuplot is not installed (not found on PATH); install it (Debian: apt-get "
                     "install gnuplot-nox) to render pictures");
  gnuplot = fs::absolute(gnuplot).string();
  fs::path folder = fs::path(files.picture).parent_path();
  if (folder.empty())
    folder = ".";
  auto remove_inputs = [&] {
    std::error_code ec;
    for (const fs::path& f : {fs::path(files.data), fs::path(files.script)})
      fs::remove(f, ec);
  };

  write_text_atomically(files.data, figure.data);
  try {
    write_text_atomically(files.script, figure.script);
    // gnuplot draws into the temporary, so a failed drawing never reaches the picture.
    write_atomically(files.picture, [&](const std::string& tmp) {
      draw_picture(
          gnuplot,
          {{"-e", "outfile = " + single_quoted(base_name(tmp)), base_name(files.script)},
           folder,
           files.script,
           tmp,
           files.picture,
           files.format,
           fmt::format("nothing was written and any earlier '{}' is unchanged", files.picture)});
    });
  } catch (...) {
    remove_inputs();
    throw;
  }
}

} // namespace bijam
