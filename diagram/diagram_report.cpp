#include "diagram/diagram_report.hpp"

#include "diagram/diagram_figures.hpp"
#include "figures/gnuplot.hpp"
#include "figures/number_text.hpp"
#include "figures/render.hpp"
#include "figures/report_folder.hpp"
#include "io/atomic_file.hpp"
#include "packing/composition.hpp"
#include "packing/error.hpp"
#include "packing/version.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace bijam {

namespace fs = std::filesystem;

using namespace diagram;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// The first line of every report, so that a later run knows the folder is one it may replace.
constexpr const char* report_marker = "<!-- bijam diagram report -->";
// A number for people: a dash where absent, never "nan".
std::string cell(double x, int digits = 4) {
  return number_text(x, digits);
}

std::string plus_minus(double x, double err, int digits = 4) {
  return with_error(x, err, digits);
}

// A mean over realisations; one run has no spread, and "± 0.0000" would claim one.
std::string mean_pm(const PointAverage::Stat& st, int digits = 4) {
  if (st.count == 0)
    return "–";
  return st.count > 1 ? plus_minus(st.mean, st.std, digits)
                      : fmt::format("{:.{}f} (1 run)", st.mean, digits);
}

// --- running gnuplot --------------------------------------------------------------------

void render(const std::string& gnuplot, const fs::path& dir, const DiagramFigure& f,
            FigureFormat format) {
  draw_picture(gnuplot,
               {{f.script}, dir, f.script, f.picture, f.picture, format, "no report was written"});
}

// --- report.md ----------------------------------------------------------------------

std::string node_list(const DiagramGrid& g, const std::vector<std::size_t>& nodes,
                      std::size_t limit = 12) {
  std::string s;
  const std::size_t nc = g.composition.size();
  for (std::size_t k = 0; k < nodes.size() && k < limit; ++k) {
    const double d = g.delta[nodes[k] / nc], c = g.composition[nodes[k] % nc];
    s += fmt::format("{}(delta = {:.4g}, X_S = {:.4g})", k ? ", " : "", d, g.xs(d, c));
  }
  if (nodes.size() > limit)
    s += fmt::format(" and {} more", nodes.size() - limit);
  return s;
}

std::string emerging_text(const DiagramAnalysis& a) {
  const EmergingPoint& e = a.emerging;
  if (!e.found)
    return "No emerging point: no grid point found two transitions in a majority of its "
           "realisations, so the diagram has one transition everywhere it was measured.";
  std::string s =
      fmt::format("**Emerging point: (X_S*, delta*) = ({:.4f} ± {:.4f}, {:.4f} ± {:.4f})**, f_n* = "
                  "{:.4f} ± {:.4f}.\n\n",
                  e.xs, e.xs_error, e.delta, e.delta_error, e.fn, e.fn_error);
  s += fmt::format(
      "The second-transition region is the largest connected set of grid points at which "
      "most realisations found two transitions ({} point(s)); X_S* and delta* are its "
      "largest composition and size ratio, and the uncertainty is half the grid spacing to "
      "the next value up, where the boundary lies.",
      e.region.size());
  if (e.xs_at_edge)
    s += " The region reaches the largest composition of the grid, so X_S* is only a lower "
         "bound.";
  if (e.delta_at_edge)
    s += " The region reaches the largest size ratio of the grid, so delta* is only a lower "
         "bound.";
  s += "\n\nLargest X_S in the region at each size ratio: ";
  bool first = true;
  for (std::size_t i = 0; i < a.grid.delta.size(); ++i)
    if (std::isfinite(e.boundary_xs[i])) {
      s += fmt::format("{}delta = {:.4g}: {:.4g}", first ? "" : "; ", a.grid.delta[i],
                       e.boundary_xs[i]);
      first = false;
    }
  s += ".\n";
  if (!e.outliers.empty())
    s += fmt::format("\nOutside the region, isolated grid points where most realisations "
                     "also found two transitions (not counted): {}.\n",
                     node_list(a.grid, e.outliers));
  return s;
}

std::string extremum_row(const DiagramGrid& g, const Extremum& m) {
  return fmt::format("| {:.4f} | {:.4f} | {:.4f} | {:.5f} | {} |\n", m.x, g.xs(m.x, m.y),
                     g.fn(m.x, m.y), m.value, extremum_place_name(m.place));
}

// The claims under each definition of the sensitivity table other than the runs' own,
// keeping the checks whose verdict differs from `claims`.
void claims_under_other_definitions(const DiagramInput& in, const DiagramOptions& opt,
                                    DiagramSummary& summary) {
  for (const DefinitionOutcome& o : in.sensitivity) {
    if (o.is_default || !o.error.empty() || o.averages.empty())
      continue;
    DiagramInput other = in;
    other.points = o.averages;
    other.sensitivity.clear();
    std::vector<ClaimCheck> there;
    try {
      there = check_paper_claims(analyse(other, opt));
    } catch (const InputError&) {
      continue; // a definition under which no run has a phi_J: nothing to check
    }
    summary.other_definitions.push_back(definition_name(o));
    for (std::size_t k = 0; k < there.size() && k < summary.claims.size(); ++k)
      if (there[k].verdict != summary.claims[k].verdict)
        summary.claim_changes.push_back({definition_name(o), there[k], summary.claims[k].verdict});
  }
}

std::string report_md(const DiagramInput& in, const DiagramOptions& opt, const DiagramAnalysis& a,
                      const DiagramSummary& summary, const std::string& gnuplot_version) {
  const DiagramGrid& g = a.grid;
  const bool spheres = in.dimension == 3;
  const PointAverage* any = nullptr;
  std::size_t runs = 0, failed = 0;
  for (const PointAverage& p : g.points) {
    if (!any || (any->runs == 0 && p.runs > 0))
      any = &p;
    runs += p.runs;
    failed += p.failed;
  }
  std::size_t present = 0;
  for (long k : g.node)
    present += k >= 0;

  std::string s = std::string(report_marker) + "\n";
  std::string title = fs::path(in.source).filename().string();
  for (const auto& [path, header] : in.more_sources)
    title += " + " + fs::path(path).filename().string();
  s += fmt::format("# Jamming diagram of {}\n\n", title);
  s += fmt::format("Written by bijam {} (`bijam diagram`) from `{}`: {} backend, {} contact, "
                   "N = {}{}, {} size ratios x {} compositions ({} grid points, {} runs "
                   "finished, {} failed).\n\n",
                   version, in.source, any->backend, any->contact.empty() ? "?" : any->contact,
                   any->n, spheres ? " spheres (3D)" : "", g.delta.size(), g.composition.size(),
                   present, runs, failed);

  s += "## Findings\n\n";
  s += "### Emerging point of the second transition\n\n" + emerging_text(a) + "\n";
  if (!in.sensitivity.empty())
    s += definition_sensitivity_markdown(in.sensitivity);
  s += paper_claims_markdown(summary.claims);
  if (!summary.other_definitions.empty())
    s += claim_changes_markdown(summary.claim_changes, summary.other_definitions);

  s += "### Minima and maximum of phi_J1\n\n";
  s += fmt::format("On the {} interpolant of the grid averages, sampled on a {} x {} lattice "
                   "over the measured rectangle.",
                   interpolation_name(a.interpolation), a.phi.x.size(), a.phi.y.size());
  if (!a.fallback.empty())
    s += " Note: " + a.fallback + ".";
  if (!a.filled_phi.empty())
    s += fmt::format(" {} grid point(s) had no phi_J1 and were filled harmonically from their "
                     "neighbours before interpolating: {}.",
                     a.filled_phi.size(), node_list(g, a.filled_phi));
  s += "\n\n";
  s += fmt::format("Local minima outside the two-transition region ({} found; minima on the "
                   "grid's or the region's edge are constrained ones: the surface still falls "
                   "towards that edge):\n\n",
                   a.minima.size());
  s += "| delta | X_S | f_n | phi_J1 | where |\n| --- | --- | --- | --- | --- |\n";
  for (std::size_t k = 0; k < a.minima.size() && k < 12; ++k)
    s += extremum_row(g, a.minima[k]);
  if (a.minima.size() > 12)
    s += fmt::format("\n({} shallower minima not listed; all are in features.dat.)\n",
                     a.minima.size() - 12);
  s += "\nGlobal maximum of the interpolated surface:\n\n";
  s += "| delta | X_S | f_n | phi_J1 | where |\n| --- | --- | --- | --- | --- |\n";
  s += extremum_row(g, a.maximum);
  s += "\nMinima of the interpolated phi_J1 along X_S at each measured size ratio (Fig. 1b; "
       "an end of the range is marked):\n\n";
  s += "| delta | minima at X_S (phi_J1) |\n| --- | --- |\n";
  for (std::size_t i = 0; i < g.delta.size(); ++i) {
    std::string list;
    for (const Extremum& m : a.minima_per_delta[i])
      list += fmt::format("{}{:.4f} ({:.5f}){}", list.empty() ? "" : ", ", g.xs(m.x, m.y), m.value,
                          m.place == ExtremumPlace::GridEdge ? " [end]" : "");
    s += fmt::format("| {:.4g} | {} |\n", g.delta[i], list);
  }
  s += "\n";

  // The model's limits are those of either dimension, phi_mono the data's (diagram_features.hpp).
  s += spheres ? "### Furnas' 3D limits (spheres)\n\n" : "### Furnas' 2D limits\n\n";
  if (a.phi_mono_given)
    s += fmt::format("phi_mono = {:.5f}, given with --phi-mono (the data's monodisperse "
                     "value, from {}, is {:.5f}).",
                     a.phi_mono, a.mono.source, a.mono.phi);
  else if (a.mono.points > 1)
    s += fmt::format("phi_mono = {:.5f} ± {:.5f}, the mean phi_J1 over {} points: {}.", a.phi_mono,
                     a.mono.std, a.mono.points, a.mono.source);
  else
    s += fmt::format("phi_mono = {:.5f}, phi_J1 at 1 point: {}.", a.phi_mono, a.mono.source);
  s += fmt::format(" The limits phi_mono/(1 - X_S) and phi_mono/(phi_mono + (1 - phi_mono) "
                   "X_S) cross at **X_S* = (1 - phi_mono)/(2 - phi_mono) = {:.4f}**, where "
                   "the model peaks at phi_J = {:.4f}.",
                   a.furnas_xs, furnas_large_limit(a.furnas_xs, a.phi_mono));
  if (a.emerging.found)
    s += fmt::format(" The emerging point of the data is at X_S* = {:.4f} ± {:.4f}, {:+.4f} "
                     "from the Furnas crossing.",
                     a.emerging.xs, a.emerging.xs_error, a.emerging.xs - a.furnas_xs);
  s += "\n\n";

  s += spheres ? "The paper's numbers (Petit & Sperl, emerging point near (X_S*, delta*) = "
                 "(0.21, 0.25), phi_mono ~ 0.81, a Furnas crossing at 0.16) are those of 2D "
                 "disks, not of this sweep's spheres.\n\n"
               : "For comparison, the paper (Petit & Sperl, DEM with Hertz contacts, N = 5000, "
                 "three realisations) finds the emerging point near (X_S*, delta*) = (0.21, "
                 "0.25), minima of phi_J near (delta, X_S) = (0.8, 0.4) and (0.35, 0.05), and "
                 "phi_mono ~ 0.81, hence a Furnas crossing at 0.16.\n\n";
  s += "## Figures\n\n";
  for (const DiagramFigure& f : figures(in.backbone, opt.format, in.dimension))
    s += fmt::format("### {}\n\n![{}]({})\n\n{} Script: `{}`.\n\n", f.title, f.title, f.picture,
                     f.caption, f.script);

  s += "## phi_J against the number fraction f_n\n\n";
  s += fmt::format("f_n = N_S / N, the composition of Koeze et al. 2016 and O'Hern et al. "
                   "2003, from X_S = f_n delta^{0} / (1 - f_n + f_n delta^{0}). Means ± standard "
                   "deviations over the finished realisations; phi_J2 over those that found a "
                   "second transition.\n\n",
                   g.dimension);
  s += "| delta | X_S | f_n | N_S/N_L | runs | two | phi_J1 | phi_J2 |\n"
       "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (std::size_t i = 0; i < g.delta.size(); ++i)
    for (std::size_t j = 0; j < g.composition.size(); ++j) {
      const PointAverage* p = g.at(i, j);
      if (!p)
        continue;
      const double d = g.delta[i], c = g.composition[j];
      s += fmt::format("| {:.4g} | {:.4f} | {:.4f} | {} | {} | {} | {} | {} |\n", d, g.xs(d, c),
                       g.fn(d, c), cell(ns_over_nl(g.xs(d, c), d, g.dimension), 3), p->runs, p->two,
                       mean_pm(p->phi_j1), mean_pm(p->phi_j2));
    }
  s += "\n";

  s += "## Provenance\n\n";
  s += fmt::format("- sweep file: `{}` (written by bijam {}; shard: {}; {} rows for {} grid "
                   "tasks)\n",
                   in.source, in.sweep_version.empty() ? "?" : in.sweep_version, in.header.shard,
                   in.rows, in.header.grid_tasks);
  s += fmt::format("- grid file: `{}`, FNV-1a hash {}\n", in.header.grid_path, in.header.grid_hash);
  for (const auto& [path, header] : in.more_sources)
    s += fmt::format("- pooled with `{}`: grid file `{}`, hash {}, shard {}, {} grid tasks\n", path,
                     header.grid_path, header.grid_hash, header.shard, header.grid_tasks);
  s += fmt::format("- backend: {}; contact: {}; N = {}\n", in.header.backend,
                   any->contact.empty() ? "?" : any->contact, any->n);
  s += fmt::format("- composition axis of the grid: {}\n",
                   g.axis == CompositionAxis::Xs ? "X_S" : "f_n");
  s += fmt::format("- this report: bijam {}, {} interpolation, {} x {} lattice, rendered with "
                   "{}\n\n",
                   version, interpolation_name(a.interpolation), opt.resolution, opt.resolution,
                   gnuplot_version);
  s += "The grid file as stored in the sweep:\n\n```toml\n" + in.header.grid_text;
  if (!in.header.grid_text.empty() && in.header.grid_text.back() != '\n')
    s += '\n';
  s += "```\n\n";

  s += "## Files\n\n"
       "- `points.dat`: grid averages, one block per size ratio; `surface.dat`: the "
       "interpolated surfaces on the lattice; `slices.dat`: phi_J1 along X_S per size ratio; "
       "`iso.dat`, `iso_labels.dat`: N_S/N_L lines; `furnas.dat`: the Furnas limits; "
       "`features.dat`: minima and maximum; `emerging.dat`: the dashed path to the emerging "
       "point; `values.gp`: the numbers the scripts use.\n"
       "- Each `*.gp` renders the picture of the same name: `cd` here and run `gnuplot "
       "fig1c_map.gp` after editing it (`common.gp` holds the terminal, the format and the "
       "palette).\n";
  return s;
}

// --- the folder ------------------------------------------------------------------------

} // namespace

DiagramSummary write_diagram_report(const DiagramInput& input, const DiagramOptions& options) {
  if (options.output.empty())
    throw InputError("diagram: give the report's folder with -o");
  // The one folder rule of every report (figures/report_folder.hpp).
  const fs::path target = check_report_folder(options.output, report_marker, options.force);

  const DiagramAnalysis a = analyse(input, options);
  DiagramSummary summary;
  summary.claims = check_paper_claims(a);
  if (input.dimension == 3) {
    // The paper's numbers are those of disks: against spheres they would be verdicts on
    // nothing the paper said (the 3D work's own claims: docs/three-dimensions.md).
    for (ClaimCheck& c : summary.claims) {
      c.verdict = ClaimVerdict::NotTestable;
      c.measured = "not checked: the paper's claims are about 2D disks and this sweep holds "
                   "spheres (--dimension 3)";
    }
  } else {
    claims_under_other_definitions(input, options, summary);
  }

  // Built in a hidden sibling folder and renamed into place, so a failed report leaves
  // any earlier one intact.
  publish_report_folder(target, [&](const fs::path& temp) {
    const std::string gnuplot_version = bijam::gnuplot_version(options.gnuplot, temp);

    for (const auto& [name, text] : figure_files(input, a, options.format))
      write_report_file(temp / name, text);
    for (const DiagramFigure& f : figures(input.backbone, options.format, input.dimension)) {
      render(options.gnuplot, temp, f, options.format);
      summary.figures.push_back(f.picture);
    }
    write_report_file(temp / "report.md", report_md(input, options, a, summary, gnuplot_version));
  });

  summary.folder = target.string();
  summary.interpolation = interpolation_name(a.interpolation);
  summary.emerging = a.emerging;
  const EmergingPoint& e = a.emerging;
  summary.lines.push_back(
      e.found
          ? fmt::format("emerging point: X_S* = {:.4f} +- {:.4f}, delta* = {:.4f} +- {:.4f}{}",
                        e.xs, e.xs_error, e.delta, e.delta_error,
                        e.xs_at_edge || e.delta_at_edge ? " (region reaches the grid's edge)" : "")
          : std::string("emerging point: none (no grid point has two transitions in most "
                        "realisations)"));
  if (!a.minima.empty())
    summary.lines.push_back(fmt::format(
        "lowest minimum of phi_J1 (one-transition region): {:.5f} at delta = {:.4f}, X_S = "
        "{:.4f}",
        a.minima.front().value, a.minima.front().x,
        a.grid.xs(a.minima.front().x, a.minima.front().y)));
  summary.lines.push_back(fmt::format("maximum of phi_J1: {:.5f} at delta = {:.4f}, X_S = {:.4f}",
                                      a.maximum.value, a.maximum.x,
                                      a.grid.xs(a.maximum.x, a.maximum.y)));
  summary.lines.push_back(
      fmt::format("Furnas crossing: X_S* = {:.4f} (phi_mono = {:.4f})", a.furnas_xs, a.phi_mono));
  if (!a.fallback.empty())
    summary.lines.push_back("note: " + a.fallback);
  return summary;
}

} // namespace bijam
