#pragma once

namespace bijam {

// What a contact law returns for one pair: the repulsive force magnitude and the
// pair energy, given the overlap alpha > 0 and R* = R_i R_j / (R_i + R_j).
struct PairTerms {
  double force;
  double energy;
};

} // namespace bijam
