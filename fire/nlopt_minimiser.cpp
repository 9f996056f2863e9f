#include "fire/nlopt_minimiser.hpp"

#include "fire/builtin_minimisers.hpp"
#include "fire/stopping_rule.hpp"
#include "packing/error.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <fmt/format.h>
#include <limits>
#include <nlopt.hpp>

namespace bijam {

namespace {

nlopt::algorithm algorithm_of(NloptMethod m) {
  switch (m) {
  case NloptMethod::Lbfgs:
    return nlopt::LD_LBFGS;
  case NloptMethod::TruncatedNewton:
    return nlopt::LD_TNEWTON_PRECOND_RESTART;
  case NloptMethod::Var2:
    return nlopt::LD_VAR2;
  case NloptMethod::Var1:
    return nlopt::LD_VAR1;
  }
  return nlopt::LD_LBFGS;
}

// State shared with the objective, which is where convergence is decided.
struct Objective {
  EnergyLandscape* landscape = nullptr;
  nlopt::opt* opt = nullptr;
  const StoppingRule* stopping = nullptr;
  std::size_t max_evaluations = 0;
  // Luksan's codes stop once the largest gradient component is below a fixed
  // 1e-8, whatever the units: each start rescales the objective so that this
  // means "forces fell 1e8-fold", and the force criterion stays ours.
  double scale = 1.0;

  std::vector<double> force;
  double last_energy = 0.0;
  bool stop_requested = false;
  std::size_t evaluations = 0;
  bool converged = false;
  std::vector<double> best_pos;
  double best_energy = std::numeric_limits<double>::infinity();
  double best_max_force = std::numeric_limits<double>::infinity();
  StopTest best_stop; // the stopping rule at best_pos (its force tolerance there)
  std::exception_ptr error;

  // Evaluates packing().pos and keeps it if it is the best point so far.
  double evaluate() {
    const ForceSummary s = landscape->evaluate(force);
    ++evaluations;
    const double max_force = max_particle_force(force);
    const StopTest stop = stopping->test(s, max_force);
    // Line searches may probe further points after the stop was asked for; the
    // first converged point is the one returned.
    if (!converged && (stop.converged() || s.energy < best_energy)) {
      best_pos = landscape->packing().pos;
      best_energy = s.energy;
      best_max_force = max_force;
      best_stop = stop;
      converged = stop.converged();
    }
    return s.energy;
  }
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto& o = *static_cast<Objective*>(data);
  try {
    // Luksan's line searches only look at the stop flag between iterations;
    // answering their remaining probes from memory keeps the budget exact.
    if (!o.stop_requested) {
      std::copy(x, x + n, o.landscape->packing().pos.begin());
      o.last_energy = o.evaluate();
    }
    if (grad)
      for (unsigned k = 0; k < n; ++k)
        grad[k] = -o.scale * o.force[k];
    if (!o.stop_requested && (o.converged || o.evaluations >= o.max_evaluations)) {
      o.stop_requested = true;
      o.opt->force_stop();
    }
    return o.scale * o.last_energy;
  } catch (...) {
    // NLopt's C++ wrapper would swallow our exception types; carry it out by hand.
    o.error = std::current_exception();
    o.stop_requested = true;
    o.opt->force_stop();
    return std::numeric_limits<double>::infinity();
  }
}

} // namespace

NloptMinimiser::NloptMinimiser(NloptMethod method, const NloptOptions& options)
    : method_(method), options_(options) {
  if (options_.vector_storage == 0)
    throw InputError("NLopt vector storage must be at least 1");
}

std::string NloptMinimiser::name() const {
  switch (method_) {
  case NloptMethod::Lbfgs:
    return "lbfgs";
  case NloptMethod::TruncatedNewton:
    return "tnewton";
  case NloptMethod::Var2:
    return "var2";
  case NloptMethod::Var1:
    return "var1";
  }
  return "lbfgs";
}

MinimiserReport NloptMinimiser::minimise(EnergyLandscape& landscape, const MinimiserSettings& s) {
  Packing& packing = landscape.packing();
  const std::size_t dofs = packing.pos.size();
  const StoppingRule stopping(s, packing.size());
  Objective o;
  o.landscape = &landscape;
  o.stopping = &stopping;
  o.max_evaluations = std::max<std::size_t>(s.max_iterations, 1);
  o.evaluate();

  std::string last_stop = "no NLopt run was needed";
  std::size_t runs = 0;
  std::size_t stalled = 0;
  while (!o.converged && runs <= options_.max_restarts && dofs > 0 &&
         o.evaluations < o.max_evaluations) {
    const double force_at_start = o.best_max_force;
    nlopt::opt opt(algorithm_of(method_), static_cast<unsigned>(dofs));
    o.opt = &opt;
    o.stop_requested = false;
    o.scale = force_at_start > 0.0 && std::isfinite(force_at_start) ? 1.0 / force_at_start : 1.0;
    opt.set_min_objective(objective, &o);
    opt.set_vector_storage(options_.vector_storage);
    // Zero would make Luksan's codes substitute their own defaults (1e-14 on f,
    // 1e-16 on x); the smallest positive tolerances leave only exact stagnation.
    opt.set_ftol_rel(std::numeric_limits<double>::min());
    opt.set_xtol_rel(std::numeric_limits<double>::min());
    opt.set_maxeval(static_cast<int>(
        std::min<std::size_t>(o.max_evaluations - o.evaluations,
                              static_cast<std::size_t>(std::numeric_limits<int>::max()))));

    std::vector<double> x = o.best_pos;
    double value = 0.0;
    try {
      last_stop = nlopt_result_to_string(static_cast<nlopt_result>(opt.optimize(x, value)));
    } catch (const nlopt::forced_stop&) {
      last_stop = "FORCED_STOP";
    } catch (const nlopt::roundoff_limited&) {
      last_stop = "ROUNDOFF_LIMITED";
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::invalid_argument& e) {
      throw std::logic_error(fmt::format("NLopt rejected its arguments: {}", e.what()));
    } catch (const std::runtime_error&) {
      last_stop = "FAILURE";
    }
    o.opt = nullptr;
    if (o.error)
      std::rethrow_exception(o.error);
    ++runs;
    stalled = o.best_max_force < 0.5 * force_at_start ? 0 : stalled + 1;
    if (stalled >= options_.max_stalled_restarts)
      break;
  }

  // The last evaluation may have been a probe; leave the packing at the best
  // point, with a neighbour list that is valid for it.
  packing.pos = o.best_pos;
  landscape.neighbours().update(packing);
  MinimiserReport report;
  report.converged = o.converged;
  report.iterations = o.evaluations;
  report.force_evaluations = o.evaluations;
  report.energy = o.best_energy;
  report.max_force = o.best_max_force;
  const std::string where = fmt::format("after {} evaluations in {} NLopt run(s), last stop {}",
                                        o.evaluations, runs, last_stop);
  if (o.converged)
    report.status = stopping.converged_status(o.best_stop, where);
  else if (o.evaluations >= o.max_evaluations)
    report.status = fmt::format("not converged: reached the limit of {} evaluations, max force "
                                "{:.3g} {}",
                                o.max_evaluations, o.best_max_force, where);
  else
    report.status = fmt::format("not converged: NLopt made no further progress, max force {:.3g} "
                                "above {:.3g} {}",
                                o.best_max_force, o.best_stop.force_tolerance, where);
  return report;
}

namespace detail {

std::vector<NamedFactory> nlopt_minimisers() {
  std::vector<NamedFactory> out;
  // By name, the order the registry has always listed them in.
  for (NloptMethod m :
       {NloptMethod::Lbfgs, NloptMethod::TruncatedNewton, NloptMethod::Var1, NloptMethod::Var2}) {
    NloptMinimiser probe(m);
    out.emplace_back(probe.name(), [m] { return std::make_unique<NloptMinimiser>(m); });
  }
  return out;
}

} // namespace detail

} // namespace bijam
