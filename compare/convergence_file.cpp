#include "compare/convergence_file.hpp"

#include "io/hdf5_file.hpp"
#include "io/run_record.hpp"
#include "io/study_table_docs.hpp"
#include "packing/dimension.hpp"
#include "packing/error.hpp"
#include "packing/version.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>

namespace bijam {

namespace {

std::string joined(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& x : v)
    s += (s.empty() ? "" : sep) + x;
  return s;
}

std::string run_group(std::size_t k) {
  return fmt::format("run-{:04d}", k);
}

// The run summary's keys stored as table columns, with how they are stored.
enum class Kind { Int, Double, Text };
struct SummaryColumn {
  const char* name;
  Kind kind;
};
constexpr SummaryColumn summary_columns[] = {
    {"converged", Kind::Int},      {"transitions", Kind::Int},
    {"phi_J1", Kind::Double},      {"phi_J2", Kind::Double},
    {"n_L1", Kind::Double},        {"n_S1", Kind::Double},
    {"n_L2", Kind::Double},        {"n_S2", Kind::Double},
    {"n_L1_of_all", Kind::Double}, {"n_S1_of_all", Kind::Double},
    {"n_L2_of_all", Kind::Double}, {"n_S2_of_all", Kind::Double},
    {"alpha1", Kind::Double},      {"alpha2", Kind::Double},
    {"Z1", Kind::Double},          {"Z2", Kind::Double},
    {"P1", Kind::Double},          {"P2", Kind::Double},
    {"rattlers1", Kind::Double},   {"rattlers2", Kind::Double},
    {"wall_s", Kind::Double},      {"force_evaluations", Kind::Int},
    {"minimisations", Kind::Int},  {"steps", Kind::Int},
    {"warnings", Kind::Text},
};

std::string summary_text(const ConvergenceRun& r, const std::string& key) {
  for (const auto& [k, v] : r.summary)
    if (k == key && v)
      if (const auto* s = std::get_if<std::string>(&*v))
        return *s;
  return {};
}

void write_table(hdf5::Group& g, const std::vector<ConvergenceRun>& runs) {
  std::vector<std::int64_t> index;
  std::vector<std::uint64_t> seed;
  std::vector<std::string> group, backend, damping, status, error, part;
  std::vector<double> rate;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const ConvergenceRun& r = runs[k];
    index.push_back(static_cast<std::int64_t>(k));
    group.push_back(r.result ? run_group(k) : std::string());
    seed.push_back(r.seed);
    backend.push_back(r.backend);
    damping.push_back(r.damping);
    rate.push_back(r.rate);
    status.push_back(r.status);
    error.push_back(r.error);
    part.push_back(std::filesystem::path(r.part).filename().string());
  }
  g.write_int64s("run", index, study_table::run);
  g.write_strings("group", group, study_table::group);
  g.write_uint64s("seed", seed, {"index", "seed of the initial configuration (unsigned 64-bit)"});
  g.write_strings("backend", backend, {"text", "fire or dem"});
  g.write_strings("damping", damping,
                  {"text", "DEM damping regime: paper or overdamped (empty for fire)"});
  g.write_doubles("rate", rate,
                  {"1", "peak strain rate eps_dot t_c of the DEM run (NaN for fire)"});
  g.write_strings("status", status, study_table::status);
  g.write_strings("error", error, study_table::error);
  g.write_strings("part", part, study_table::part);
  std::string order = "run,group,seed,backend,damping,rate,status,error,part";
  for (const SummaryColumn& c : summary_columns) {
    order += std::string(",") + c.name;
    const SummaryKeyDoc described = summary_key_doc(c.name);
    if (c.kind == Kind::Text) {
      std::vector<std::string> v;
      for (const auto& r : runs)
        v.push_back(summary_text(r, c.name));
      g.write_strings(c.name, v, described.doc());
    } else if (c.kind == Kind::Int) {
      std::vector<std::int64_t> v;
      for (const auto& r : runs) {
        const double x = r.number(c.name);
        v.push_back(std::isfinite(x) ? std::llround(x) : -1);
      }
      g.write_int64s(c.name, v, described.doc());
    } else {
      std::vector<double> v;
      for (const auto& r : runs)
        v.push_back(r.number(c.name));
      g.write_doubles(c.name, v, described.doc());
    }
  }
  g.set_string("columns", order);
  g.set_string("missing", "NaN in number columns, -1 in integer columns, \"\" in text");
}

void write_fit(hdf5::Group& g, const ConvergenceLine& l) {
  const RateFit& f = l.fit;
  g.set_int64("transition", l.transition);
  g.set_string("regime", l.regime);
  g.set_string("outcome", rate_outcome_name(f.outcome));
  g.set_bool("established", f.established);
  g.set_double("limit", f.established ? f.limit : NAN);
  g.set_double("limit_error", f.established ? l.limit_error : NAN);
  g.set_double("fit_limit_error", f.established ? f.limit_error : NAN);
  g.set_bool("paired_errors", l.paired);
  g.set_double("offset_error", l.offset_error);
  g.set_int64("points", static_cast<std::int64_t>(f.points));
  g.set_double("mean", f.mean);
  g.set_double("mean_error", f.mean_error);
  g.set_double("mean_chi2", f.mean_chi2);
  g.set_double("mean_p", f.mean_p);
  g.set_double("log_intercept", f.intercept);
  g.set_double("drift_per_decade", f.drift_per_decade);
  g.set_double("drift_error", f.drift_error);
  g.set_bool("power_law", f.power_law);
  g.set_double("phi0", f.power_law ? f.phi0 : NAN);
  g.set_double("phi0_error", f.power_law ? f.phi0_error : NAN);
  g.set_double("amplitude", f.power_law ? f.amplitude : NAN);
  g.set_double("amplitude_error", f.power_law ? f.amplitude_error : NAN);
  g.set_double("exponent", f.power_law ? f.exponent : NAN);
  g.set_double("exponent_lo", f.power_law ? f.exponent_lo : NAN);
  g.set_double("exponent_hi", f.power_law ? f.exponent_hi : NAN);
  g.set_double("power_chi2", f.power_law ? f.power_chi2 : NAN);
  g.set_int64("power_dof", f.power_dof);
  g.set_double("worst_residual_sigma", f.power_law ? f.worst_residual : NAN);
  g.set_double("extrapolation", f.power_law ? f.extrapolation : NAN);
  g.set_double("last_step", f.last_step);
  g.set_string("reason", f.reason);
  std::vector<double> rate, mean, std, sem, err;
  std::vector<std::int64_t> found, runs;
  for (const RateRow& r : l.rates) {
    rate.push_back(r.rate);
    mean.push_back(r.found ? r.stat.mean : NAN);
    std.push_back(r.found ? r.stat.std : NAN);
    sem.push_back(r.found ? r.stat.sem : NAN);
    err.push_back(r.found ? r.fit_error : NAN);
    found.push_back(static_cast<std::int64_t>(r.found));
    runs.push_back(static_cast<std::int64_t>(r.runs));
  }
  g.write_doubles("rate", rate, {"1", "peak strain rate eps_dot t_c"});
  g.write_doubles("mean", mean, {"1", "mean phi_J over the seeds at this rate"});
  g.write_doubles("std", std, {"1", "sample standard deviation of phi_J over the seeds"});
  g.write_doubles("sem", sem, {"1", "standard error of the mean phi_J"});
  g.write_doubles("fit_error", err, {"1", "the error the rate fit gave this point"});
  g.write_int64s("found", found, {"count", "runs at this rate that found this transition"});
  g.write_int64s("runs", runs, {"count", "finished runs at this rate"});
}

void write_verdict(hdf5::Group& g, const ConvergenceLine& l) {
  g.set_int64("transition", l.transition);
  g.set_string("regime", l.regime);
  g.set_double("slowest_rate", l.dem.count ? l.slowest_rate : NAN);
  g.set_double("dem_mean", l.dem.count ? l.dem.mean : NAN);
  g.set_double("dem_std", l.dem.count ? l.dem.std : NAN);
  g.set_int64("dem_count", static_cast<std::int64_t>(l.dem.count));
  g.set_double("fire_mean", l.fire.count ? l.fire.mean : NAN);
  g.set_double("fire_std", l.fire.count ? l.fire.std : NAN);
  g.set_int64("fire_count", static_cast<std::int64_t>(l.fire.count));
  g.set_int64("fire_runs", static_cast<std::int64_t>(l.fire_runs));
  const bool compared = l.agreement != Agreement::Unknown;
  g.set_double("difference", compared ? l.difference : NAN);
  g.set_double("difference_error", compared ? l.difference_error : NAN);
  g.set_int64("pairs", static_cast<std::int64_t>(l.pairs));
  g.set_string("agreement", agreement_name(l.agreement));
  const bool limit = compared && l.fit.established;
  g.set_double("limit_difference", limit ? l.limit_difference : NAN);
  g.set_double("limit_difference_error", limit ? l.limit_difference_error : NAN);
  g.set_string("verdict", l.verdict);
  std::vector<std::uint64_t> seeds;
  std::vector<double> d;
  for (const auto& [seed, x] : l.differences) {
    seeds.push_back(seed);
    d.push_back(x);
  }
  g.write_uint64s("seeds", seeds, {"index", "seeds with both a DEM and a FIRE value"});
  g.write_doubles("differences", d, {"1", "DEM (slowest rate) - FIRE phi_J, per seed"});
}

} // namespace

std::string convergence_line_name(const ConvergenceLine& line) {
  return fmt::format("{}_J{}", line.regime, line.transition);
}

void write_convergence_file(const std::string& path, const ConvergenceStudy& study,
                            const std::vector<ConvergenceRun>& runs,
                            const ConvergenceAnalysis& analysis,
                            const ConvergenceOptions& options) {
  write_hdf5_atomically(path, [&](hdf5::File& f) {
    f.set_string("program", result_program);
    f.set_string("kind", convergence_kind);
    f.set_int64("schema", convergence_schema);
    f.set_string("version", version);
    write_build_provenance(f);
    const Composition& c = study.composition;
    f.set_double("delta", c.delta);
    f.set_double("xs_requested", c.xs_requested);
    f.set_double("xs", c.xs);
    f.set_double("fn", c.fn);
    f.set_int64("N", static_cast<std::int64_t>(c.total()));
    f.set_int64("N_L", static_cast<std::int64_t>(c.n_large));
    f.set_int64("N_S", static_cast<std::int64_t>(c.n_small));
    // Absent for disks, as in a run file, so that a 2D study's file is what it was before 3D.
    if (c.dimension != 2)
      f.set_int64("dimension", c.dimension);
    f.set_string("contact", study.contact);
    std::vector<std::string> seeds, rates;
    std::vector<std::uint64_t> seed_values;
    for (std::uint64_t s : study.seeds) {
      seeds.push_back(std::to_string(s));
      seed_values.push_back(s);
    }
    for (double r : study.rates)
      rates.push_back(fmt::format("{:g}", r));
    f.set_string("seeds", joined(seeds, ","));
    f.set_string("rates", joined(rates, ","));
    f.set_string("damping", joined(study.dampings, ","));
    f.set_string("run_arguments", joined(study.run_arguments, " "));
    f.set_string("command", study.command);
    f.set_double("tolerance", options.tolerance);
    f.set_double("dem_resolution", study.dem_resolution);
    f.set_int64("runs", static_cast<std::int64_t>(analysis.runs));
    f.set_int64("failed", static_cast<std::int64_t>(analysis.failed));
    f.set_int64("unconverged", static_cast<std::int64_t>(analysis.unconverged));
    f.write_uint64s("seeds", seed_values, {"index", "the study's seeds"});
    f.write_doubles("rates", study.rates, {"1", "the study's DEM peak strain rates eps_dot t_c"});
    {
      hdf5::Group t = f.create_group("table");
      write_table(t, runs);
    }
    {
      hdf5::Group fits = f.create_group("fits");
      hdf5::Group verdicts = f.create_group("verdicts");
      for (const ConvergenceLine& l : analysis.lines) {
        hdf5::Group g = fits.create_group(convergence_line_name(l));
        write_fit(g, l);
        hdf5::Group v = verdicts.create_group(convergence_line_name(l));
        write_verdict(v, l);
      }
    }
    {
      hdf5::Group g = f.create_group("runs");
      for (std::size_t k = 0; k < runs.size(); ++k)
        if (runs[k].result) {
          hdf5::Group r = g.create_group(run_group(k));
          write_run(r, *runs[k].result);
        }
    }
  });
}

namespace {

std::vector<std::string> split_list(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::string item;
  for (char c : text) {
    if (c == separator) {
      if (!item.empty())
        out.push_back(item);
      item.clear();
    } else {
      item += c;
    }
  }
  if (!item.empty())
    out.push_back(item);
  return out;
}

} // namespace

ConvergenceContents read_convergence_file(const std::string& path) {
  if (!is_convergence_file(path))
    throw InputError(fmt::format("'{}' is not a convergence file (bijam converge -o)", path));
  ConvergenceContents out;
  try {
    const hdf5::File f = hdf5::File::open(path);
    if (f.get_int64("schema") > convergence_schema)
      throw InputError(fmt::format("'{}' is a convergence file of schema {}, newer than this "
                                   "bijam reads ({})",
                                   path, f.get_int64("schema"), convergence_schema));
    ConvergenceStudy& s = out.study;
    Composition& c = s.composition;
    c.delta = f.get_double("delta");
    c.xs_requested = f.get_double("xs_requested");
    c.xs = f.get_double("xs");
    c.fn = f.get_double("fn");
    c.n_large = static_cast<std::size_t>(f.get_int64("N_L"));
    c.n_small = static_cast<std::size_t>(f.get_int64("N_S"));
    if (f.has_attribute("dimension")) {
      const std::int64_t d = f.get_int64("dimension");
      if (!valid_dimension(static_cast<int>(d)) || d != static_cast<int>(d))
        throw InputError(
            fmt::format("'{}' has dimension {}; 2 (disks) or 3 (spheres) are allowed", path, d));
      c.dimension = static_cast<int>(d);
    }
    s.contact = f.get_string("contact");
    s.seeds = f.read_uint64s("seeds");
    s.rates = f.read_doubles("rates");
    s.dampings = split_list(f.get_string("damping"), ',');
    s.run_arguments = split_list(f.get_string("run_arguments"), ' ');
    s.command = f.get_string("command");
    s.dem_resolution = f.get_double("dem_resolution");
    out.options.tolerance = f.get_double("tolerance");

    const hdf5::Group t = f.open_group("table");
    const std::vector<std::string> group = t.read_strings("group");
    const std::vector<std::uint64_t> seed = t.read_uint64s("seed");
    const std::vector<std::string> backend = t.read_strings("backend");
    const std::vector<std::string> damping = t.read_strings("damping");
    const std::vector<double> rate = t.read_doubles("rate");
    const std::vector<std::string> status = t.read_strings("status");
    const std::vector<std::string> error = t.read_strings("error");
    const std::vector<std::string> part = t.read_strings("part");
    const std::size_t n = group.size();
    for (const std::size_t size : {seed.size(), backend.size(), damping.size(), rate.size(),
                                   status.size(), error.size(), part.size()})
      if (size != n)
        throw InputError(fmt::format("'{}': the columns of /table differ in length", path));
    const hdf5::Group runs = f.open_group("runs");
    for (std::size_t k = 0; k < n; ++k) {
      ConvergenceRun r;
      r.seed = seed[k];
      r.backend = backend[k];
      r.damping = damping[k];
      r.rate = rate[k];
      r.status = status[k];
      r.error = error[k];
      r.part = part[k];
      if (!group[k].empty()) {
        r.result = read_run(runs.open_group(group[k]));
        r.summary = run_summary(*r.result);
        if (r.backend == "fire")
          if (const auto* res = r.result->parameters.find("j1_resolution"))
            if (const auto* v = std::get_if<double>(res))
              s.fire_resolution = *v;
      }
      out.runs.push_back(std::move(r));
    }
  } catch (const hdf5::Error& e) {
    throw InputError(fmt::format("cannot read convergence file '{}': {}", path, e.what()));
  }
  return out;
}

bool is_convergence_file(const std::string& path) {
  return hdf5::File::is_of_kind(path, convergence_kind);
}

} // namespace bijam
