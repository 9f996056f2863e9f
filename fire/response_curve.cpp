#include "fire/response_curve.hpp"

#include "backbone/small_subnetwork.hpp"

#include <cmath>

namespace bijam {

std::vector<double> log_spaced(double lo, double hi, std::size_t n) {
  std::vector<double> out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = n == 1 ? 0.0 : static_cast<double>(k) / static_cast<double>(n - 1);
    out.push_back(lo * std::pow(hi / lo, t));
  }
  return out;
}

Trace response_above(QuasiStaticDriver& driver, const RecordedBranch& branch, std::size_t index,
                     const std::vector<double>& dphis, const std::string& name,
                     const NetworkOptions& network, Trace* small_trace) {
  Trace out{name, {}};
  const double phi = branch.trace.states[index].phi;
  std::vector<double> with_start{0.0};
  with_start.insert(with_start.end(), dphis.begin(), dphis.end());
  for (double dphi : with_start) {
    if (phi + dphi >= max_response_phi)
      break;
    driver.restore(branch, index);
    out.states.push_back(driver.relax_at(phi + dphi));
    if (small_trace) {
      StateObservables s = observe_small_subnetwork(
          driver.packing(), driver.landscape().neighbours(), driver.landscape().law(), network);
      s.converged = out.states.back().converged;
      small_trace->states.push_back(s);
    }
  }
  return out;
}

} // namespace bijam
