#pragma once

#include "fire/minimiser.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace bijam {

// FIRE 2.0 of Guenole et al., Comput. Mater. Sci. 175, 109584 (2020), with their
// parameter set. Time is in units where the contact stiffness (k or E*), the
// large-disk diameter and every disk's mass are 1: FIRE only needs a descent
// flow, so unit masses keep small disks from limiting the time step.
struct Fire2Parameters {
  double dt_start = 0.1;
  double dt_max_factor = 10.0; // dt_max = dt_max_factor * dt_start
  double dt_min_factor = 0.02; // dt_min = dt_min_factor * dt_start
  std::size_t n_delay = 20;    // steps with P > 0 before dt may grow
  double f_inc = 1.1;
  double f_dec = 0.5;
  double alpha_start = 0.25;
  double f_alpha = 0.99;
  std::size_t n_p_negative_max = 2000; // consecutive P <= 0 steps before giving up
  bool initial_delay = true;           // no dt cut or alpha reset in the first n_delay steps
  // FIRE is fastest when dt_max sits just below the stability limit 2 / omega_max
  // of the integrator: above it each stretch of acceleration ends in an overshoot
  // and an alpha reset (harmonic packings at dt_start = 0.1, dt_max = 1 took
  // 10-50x more steps than below it), while far below it Hertz packings near
  // jamming, whose stiffness vanishes with the overlap, crawl. When positive,
  // dt_max is set to this fraction of 2 / omega_max, with omega_max^2 bounded
  // from the contact stiffnesses at the start of each minimisation and again
  // every stable_refresh steps (overlaps, and so Hertz stiffnesses, change a lot
  // while a random packing relaxes), and dt_start = dt_max / dt_max_factor.
  // 0 uses the paper's fixed dt_start as given; dt_start also stands in while
  // there are no contacts.
  double stable_fraction = 0.8;
  std::size_t stable_refresh = 200;
};

class Fire2Minimiser : public Minimiser {
public:
  explicit Fire2Minimiser(const Fire2Parameters& parameters = {});

  std::string name() const override { return "fire"; }
  MinimiserReport minimise(EnergyLandscape& landscape, const MinimiserSettings& s) override;
  const Fire2Parameters& parameters() const { return p_; }

  // The dt_start that stable_fraction asks for at the landscape's current positions.
  double stable_dt_start(EnergyLandscape& landscape);

private:
  Fire2Parameters p_;
  // Kept between calls so that a compression branch of many minimisations
  // allocates only once.
  std::vector<double> force_, velocity_, row_sum_;
};

} // namespace bijam
