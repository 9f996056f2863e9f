#include "sweeps/progress_lines.hpp"

#include <fmt/format.h>

namespace bijam {

std::string progress_duration(double s) {
  if (!(s >= 0.0) || s > 1e8)
    return "?";
  const auto t = static_cast<long>(s + 0.5);
  if (t >= 3600)
    return fmt::format("{}h{:02d}m", t / 3600, (t % 3600) / 60);
  if (t >= 60)
    return fmt::format("{}m{:02d}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

std::string jamming_note(const RunResult& r) {
  const Transitions& t = r.transitions;
  std::string s = t.count == 0 ? "never jammed" : fmt::format("phi_J1 {:.5f}", t.phi_j1);
  if (t.count >= 2 && t.phi_j2)
    s += fmt::format(", phi_J2 {:.5f}", *t.phi_j2);
  if (!r.converged)
    s += ", not converged";
  return s;
}

std::string start_line(const StartCounts& c) {
  return fmt::format("{}: {} tasks{}, {} already done (in {}), {} to run on {} job(s)", c.label,
                     c.tasks, c.scope, c.already_done, c.parts, c.to_run, c.jobs);
}

std::string finished_line(const FinishedCounts& c) {
  return fmt::format("{}: {}/{} done, {} failed, elapsed {}, ETA {}; last: {} in {}: {}", c.label,
                     c.done, c.tasks, c.failed, progress_duration(c.elapsed),
                     progress_duration(c.eta), c.task, progress_duration(c.took), c.result);
}

std::string end_line(const std::string& label, std::size_t ran, std::size_t failed,
                     double wall_seconds) {
  return fmt::format("{}: ran {} task(s) this time, {} failed in all, {} wall", label, ran, failed,
                     progress_duration(wall_seconds));
}

bool is_finished_line(const std::string& line) {
  return line.find(" done, ") != std::string::npos &&
         line.find("already done") == std::string::npos;
}

void EtaModel::add(const std::string& cost_class, double cost, double seconds) {
  auto& [sec, units] = seen_[cost_class];
  sec += seconds;
  units += cost;
  seconds_ += seconds;
  ++runs_;
}

double EtaModel::estimate(const std::string& cost_class, double cost) const {
  const auto it = seen_.find(cost_class);
  if (it != seen_.end() && it->second.second > 0.0)
    return it->second.first / it->second.second * cost;
  return runs_ > 0 ? seconds_ / static_cast<double>(runs_) : -1.0;
}

} // namespace bijam
