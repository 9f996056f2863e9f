#include "figures/render.hpp"

#include "backbone/contact_network.hpp"
#include "backbone/transitions.hpp"
#include "figures/gnuplot.hpp"
#include "figures/sphere_slice.hpp"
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

// Colours of the paper's Fig. 3, its classes at Z >= d + 2, Z = d + 1 and Z < d + 1 (z_class).
constexpr const char* colour_backbone = "0x00c8e0"; // cyan, Z >= 4 disks, Z >= 5 spheres
constexpr const char* colour_marginal = "0x2040c0"; // blue, Z = 3 disks, Z = 4 spheres
constexpr const char* colour_rattler = "0xd62728";  // red,  Z < 3 disks, Z < 4 spheres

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
std::string colour_rule_text(const std::string& backbone_rule, int dimension) {
  const std::string classes =
      dimension == 3 ? "contacts Z of each sphere, the paper's classes (Fig. 3) at d + 2"
                     : "contacts Z of each disk, the paper's classes (Fig. 3)";
  if (backbone_rule == backbone_rule_names.name(BackboneRule::Paper))
    return "colour: " + classes + ", which its n_L, n_S count";
  const std::string rule = backbone_rule.empty() ? std::string("unrecorded") : backbone_rule;
  return "colour: " + classes + "; n_L, n_S count the " + enhanced_literal(rule) + " backbone";
}

} // namespace

namespace {

// One circle of a state's picture, before its periodic images in x and y.
struct Circle {
  double x, y, r;
  int cls;
  std::size_t particle;
  double depth; // 3D only, the data's seventh column: dz of a slice, z of a projection
};

// The paper's Fig. 3 classes at the same offset from d as the backbone rules take them.
int z_class(int z, int dimension) {
  return z >= paper_min_contacts(dimension) ? 2 : (z == pruned_min_contacts(dimension) ? 1 : 0);
}

// A projection draws every sphere in one pass in z order, so the two outlines cannot be
// two line widths: each sphere is an outline-coloured circle with its fill inside, the
// outline's width in d_L from the plotted width (about 1.5 and 0.8 of the picture's pixels
// where the 2D picture's lines are 1.2 and 0.6), never more than a quarter of the radius.
double outline_width(double plotted, double r, bool large) {
  return std::min((large ? 0.0018 : 0.0009) * plotted, 0.25 * r);
}

std::string d_l(double x) {
  return fmt::format("{:.4g}", x);
}

} // namespace

void check_state_view(const Packing& packing, const StateView& view) {
  if (packing.dimension != 3) {
    if (view.projection || view.slice_z)
      throw InputError(fmt::format("a {} applies to 3D states only: this state is {}D ({}), drawn "
                                   "whole",
                                   view.projection ? "projection" : "slice position",
                                   packing.dimension, particle_noun(packing.dimension)));
    return;
  }
  if (view.projection && view.slice_z)
    throw InputError("a slice position and a projection both asked for: draw one of them");
  if (view.slice_z)
    check_slice_z(*view.slice_z, packing.box);
}

std::string state_view_text(const Packing& packing, const StateView& view) {
  if (packing.dimension != 3)
    return {};
  const std::string of = fmt::format("a 3D packing of {} spheres (cube side L = {} d_L)",
                                     packing.size(), d_l(packing.box));
  if (view.projection)
    return "projection onto xy of " + of;
  return fmt::format("slice z = {} d_L of {}", d_l(view.slice_z.value_or(packing.box / 2)), of);
}

Figure state_figure(const FullState& state, const FigureFiles& files, const FigureTitle& title,
                    const std::string& backbone_rule, const StateView& view) {
  const Packing& p = state.packing;
  const std::size_t n = p.size();
  const int dim = p.dimension;
  const bool spheres = dim == 3;
  if (state.z.size() != n)
    throw InputError(fmt::format("the state holds no Z for every {}", spheres ? "sphere" : "disk"));
  check_state_view(p, view);
  const bool projection = spheres && view.projection;
  const double box = p.box;
  const double m_value = 2.0 * *std::max_element(p.radius.begin(), p.radius.end());

  // Block 0 the large particles and block 1 the small ones, each drawn with its outline; a
  // projection has one block in z order, which alone puts nearer spheres over farther ones.
  std::vector<Circle> blocks[2];
  std::size_t counts[3] = {0, 0, 0}, drawn[2] = {0, 0};
  auto add = [&](std::size_t i, double x, double y, double r, double depth, int block) {
    const int cls = z_class(state.z[i], dim);
    ++counts[std::clamp(cls, 0, 2)];
    ++drawn[p.species[i] == Species::Large ? 0 : 1];
    if (projection) {
      const double w = outline_width(box + 2.0 * m_value, r, p.species[i] == Species::Large);
      blocks[0].push_back({x, y, r, 3, i, depth});
      blocks[0].push_back({x, y, r - w, cls, i, depth});
      return;
    }
    blocks[block].push_back({x, y, r, cls, i, depth});
  };
  if (!spheres) {
    for (int block = 0; block < 2; ++block)
      for (std::size_t i = 0; i < n; ++i)
        if (p.species[i] == (block == 0 ? Species::Large : Species::Small))
          add(i, p.pos[2 * i] - box * std::floor(p.pos[2 * i] / box),
              p.pos[2 * i + 1] - box * std::floor(p.pos[2 * i + 1] / box), p.radius[i], 0.0, block);
  } else {
    const std::vector<FlatCircle> circles =
        projection ? projected_circles(p) : slice_circles(p, view.slice_z.value_or(box / 2));
    for (int block = 0; block < 2; ++block)
      for (const FlatCircle& c : circles)
        if (projection ? block == 0
                       : p.species[c.particle] == (block == 0 ? Species::Large : Species::Small))
          add(c.particle, c.x, c.y, c.r, c.z, block);
  }
  const std::size_t n_large = drawn[0], n_small = drawn[1];

  Figure fig;
  std::string& d = fig.data;
  d += fmt::format("# {}\n", comment(title.plain));
  if (!spheres) {
    d += fmt::format("# box side L = {} (d_L = 1); a disk crossing an edge is repeated on the "
                     "other side\n",
                     number(box));
    d += "# x y r class Z disk; class by the disk's contacts Z, as in the paper's Fig. 3, "
         "whatever\n# rule chose the run's backbone: 0 Z < 3, 1 Z = 3, 2 Z >= 4\n";
  } else {
    const std::string what = state_view_text(p, view);
    if (projection)
      d += fmt::format("# {}: every sphere at its full radius, lowest z first so that nearer "
                       "spheres (seen from +z)\n# cover farther ones; two rows per sphere, its "
                       "outline (class 3, radius r) then its fill (r less\n# the outline's "
                       "width)",
                       what);
    else
      d += fmt::format("# {}: each sphere the plane cuts is the circle of radius\n"
                       "# sqrt(r^2 - dz^2), dz = z - z_c the minimum-image distance of its "
                       "centre from the plane\n# ({} of {} spheres cut)",
                       what, n_large + n_small, n);
    d += "; a circle crossing an x or y edge is repeated on the other side\n";
    d += fmt::format("# x y r class Z sphere {}; class by the sphere's contacts Z, as in the "
                     "paper's Fig. 3 at d + 2,\n# whatever rule chose the run's backbone: 0 Z "
                     "< {}, 1 Z = {}, 2 Z >= {}\n",
                     projection ? "z" : "dz", pruned_min_contacts(dim), pruned_min_contacts(dim),
                     paper_min_contacts(dim));
  }
  const char* noun = particle_noun(dim);
  for (int block = 0; block < 2; ++block) {
    if (projection)
      d += block == 0 ? "# block 0: every sphere, lowest z first\n"
                      : "# block 1: none (a projection is one block)\n";
    else
      d += fmt::format("# block {}: {} {}{}\n", block, block == 0 ? "large" : "small", noun,
                       spheres ? " the plane cuts" : "");
    for (const Circle& c : blocks[block]) {
      for (int sx = -1; sx <= 1; ++sx)
        for (int sy = -1; sy <= 1; ++sy) {
          const double x = c.x + sx * box, y = c.y + sy * box, r = c.r;
          if (!(x + r > 0.0 && x - r < box && y + r > 0.0 && y - r < box))
            continue;
          d += fmt::format("{} {} {} {} {} {}", number(x), number(y), number(r), c.cls,
                           state.z[c.particle], c.particle + 1);
          d += spheres ? fmt::format(" {}\n", number(c.depth)) : std::string("\n");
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
  s += fmt::format("m = {}\n", real(m_value));
  s += fmt::format("backbone = {}; marginal = {}; rattler = {}\n", colour_backbone, colour_marginal,
                   colour_rattler);
  s += projection ? "colour(c) = c == 3 ? outline : (c == 2 ? backbone : (c == 1 ? marginal : "
                    "rattler))\n"
                  : "colour(c) = c == 2 ? backbone : (c == 1 ? marginal : rattler)\n";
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
  // A 3D picture says what it is wherever its title was chosen, and what its counts count.
  const std::string key_title =
      spheres
          ? fmt::format("{}{}: {} {}\n{}", projection ? "" : "circles: ", state_view_text(p, view),
                        n_large + n_small,
                        projection ? "spheres, nearer over farther" : "spheres cut",
                        colour_rule_text(backbone_rule, dim))
          : colour_rule_text(backbone_rule, dim);
  s += fmt::format("set key outside below center horizontal maxrows 2 spacing 1.5 title {}\n",
                   double_quoted(key_title));
  std::vector<std::string> clauses;
  if (projection) {
    clauses.push_back(fmt::format("{} index 0 using 1:2:3:(colour($4)) with circles lc rgb "
                                  "variable fs solid 1.0 noborder notitle",
                                  data));
  } else {
    // Small disks have an outline too: at delta near 0.4 a small disk of a large one's
    // colour touching it would otherwise merge into it.
    // A 2D picture keeps its large disks' clause, so its script is as it always was.
    if (n_large > 0 || !spheres)
      clauses.push_back(fmt::format("{} index 0 using 1:2:3:(colour($4)) with circles lc rgb "
                                    "variable lw 1.2 fs solid 1.0 border lc rgb outline notitle",
                                    data));
    if (n_small > 0)
      clauses.push_back(fmt::format("{} index 1 using 1:2:3:(colour($4)) with circles lc rgb "
                                    "variable lw 0.6 fs solid 1.0 border lc rgb outline notitle",
                                    data));
  }
  // A slice that cuts nothing still plots something first: after `plot` a bracket would be
  // read as the x range, not as the masks' sampling range.
  if (clauses.empty())
    clauses.push_back("NaN with points notitle");
  clauses.push_back("[i=0:3:1] '+' using (mx(i)):(my(i)):(mw(i)):(mh(i)) with boxxyerror fs "
                    "solid 1.0 noborder lc rgb 'white' notitle");
  // Colours are by Z (the paper's Fig. 3); the backbone the run used may be the
  // pruned rigid cluster, so the legend names Z, not "backbone".
  clauses.push_back(fmt::format("NaN with points pt 7 ps 3 lc rgb backbone title \"Z ≥ {} ({})\"",
                                paper_min_contacts(dim), counts[2]));
  clauses.push_back(fmt::format("NaN with points pt 7 ps 3 lc rgb marginal title \"Z = {} ({})\"",
                                pruned_min_contacts(dim), counts[1]));
  clauses.push_back(fmt::format("NaN with points pt 7 ps 3 lc rgb rattler title \"Z < {} ({})\"",
                                pruned_min_contacts(dim), counts[0]));
  clauses.push_back(fmt::format("NaN with points pt 6 ps 3.5 lw 2 lc rgb outline title \"large "
                                "({}): thick outline\"",
                                n_large));
  if (n_small > 0)
    clauses.push_back(fmt::format("NaN with points pt 6 ps 2 lw 0.8 lc rgb outline title \"small "
                                  "({}): thin outline\"",
                                  n_small));
  s += "plot ";
  for (std::size_t k = 0; k < clauses.size(); ++k)
    s += (k ? ", \\\n     " : "") + clauses[k];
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
  // The rules' thresholds are those of the run's dimension (d + 2 and d + 1).
  const int dim = run.composition.dimension;
  const std::string backbone =
      paper ? fmt::format("backbone (Z ≥ {})", paper_min_contacts(dim))
            : fmt::format("rigid cluster (pruned: Z < {} removed)", pruned_min_contacts(dim));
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
    s += fmt::format("set xlabel \"φ   (below φ = {:.4f} no {} is in the {}: n_L = n_S = "
                     "0)\"\n",
                     phi_rigid, dim == 3 ? "sphere" : "disk", paper ? "backbone" : "rigid cluster");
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
                                  clauses.empty() ? data : "''", b.index, style, large_disk_colour,
                                  b.branch));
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
           base_name(tmp),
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
