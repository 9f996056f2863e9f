#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bijam {

// The paper's box profile (Supplemental Eq. 1) over half a period:
// L(t) = L_f + (L_0 - L_f)(1 + cos(2 pi (t - t0) / T)) / 2 for t in [t0, t0 + T/2],
// which starts and stops with zero rate, so the box never jerks the packing.
struct CosineRamp {
  double l_start = 1.0; // L_0
  double l_end = 1.0;   // L_f
  double t0 = 0.0;
  double duration = 0.0; // T / 2

  double box(double t) const {
    const double tau = std::clamp(t - t0, 0.0, duration);
    return l_end + 0.5 * (l_start - l_end) * (1.0 + std::cos(std::numbers::pi * tau / duration));
  }
  // (dL/dt) / L: the affine strain rate of every separation at time t.
  double strain_rate(double t) const {
    if (t <= t0 || t >= t0 + duration)
      return 0.0;
    const double w = std::numbers::pi / duration;
    return -0.5 * (l_start - l_end) * w * std::sin(w * (t - t0)) / box(t);
  }
  // The largest |dL/dt| / l_ref, reached half-way.
  double peak_rate(double l_ref) const {
    return std::abs(l_start - l_end) * std::numbers::pi / (2.0 * duration * l_ref);
  }
};

// The ramp from l_start to l_end whose peak |dL/dt| / l_ref is `rate`.
inline CosineRamp ramp_at_peak_rate(double l_start, double l_end, double l_ref, double rate,
                                    double t0) {
  return {l_start, l_end, t0, std::abs(l_start - l_end) * std::numbers::pi / (2.0 * l_ref * rate)};
}

} // namespace bijam
