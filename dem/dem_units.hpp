#pragma once

#include "packing/contact_law.hpp"
#include "packing/packing.hpp"

namespace bijam {

// Internal units are d_L = 1, m_L = 1 and the law's constant (k or E*) = 1; the
// DEM states its times in t_c, the duration of an undamped head-on collision of
// two large disks. Hertzian collision times depend on the impact: they are taken
// at a largest overlap of reference_strain (r_i + r_j), 10 % by default, above the
// ~6 % affine strain from phi_J ~ 0.84 to phi_max = 0.95, so the time step also
// resolves the stiffest contacts the protocol reaches (overlaps grow the
// frequency only as alpha^(1/4)).
struct DemTimescales {
  double t_c = 0.0;               // LL collision time, internal units
  double t_c_min = 0.0;           // shortest collision time among the species pairs present
  const char* fastest = "";       // which pair that is: "LL", "LS" or "SS"
  double reference_overlap = 0.0; // LL overlap t_c is taken at, in d_L (Hertz)
};

DemTimescales dem_timescales(const ContactLaw& law, const Packing& p, double reference_strain);

} // namespace bijam
