#pragma once

#include "packing/contact_law.hpp"

namespace bijam {

// Normal viscous damping of the spring-dashpot contact, F_n = F_el(alpha) + gamma_n alpha_dot,
// with gamma_n = psi sqrt(m* k_n) and k_n = F_el / alpha the secant stiffness
// (docs/definitions.md, "Contact laws and damping").
//
// For a power-law force F_el = c alpha^p the head-on collision in the variables
// alpha = A x, t = T s reduces to x'' = -x^p - psi x^((p-1)/2) x', x(0) = 0, x'(0) = 1,
// whatever the masses, radii and impact speed: the restitution depends on psi alone,
// which is why one calibrated psi per (law, e) serves every species pair and speed.

// The force exponent p of a law (its force_exponent): 1 harmonic, 3/2 Hertz.
double force_exponent(const ContactLaw& law);

// beta = ln e / sqrt(ln^2 e + pi^2), in (-1, 0]; e in (0, 1].
double restitution_beta(double e);

// psi of the law's closed form (its closed_form_psi_per_beta times beta): -2 beta
// (harmonic, exact for the linear dashpot) and -sqrt(5) beta (the paper's Hertz
// form, approximate).
double closed_form_psi(const ContactLaw& law, double e);

// Restitution of the reduced collision for force exponent p and damping psi,
// integrated to well below 1e-6 relative accuracy; the contact ends when the
// overlap returns to zero (the total force may turn weakly tensile just before,
// as in the linear spring-dashpot whose closed form this reproduces).
double reduced_restitution(double p, double psi);

// The psi whose reduced collision gives restitution e (root-found on
// reduced_restitution; 0 for e = 1). Throws InputError for e outside (0, 1].
double calibrated_psi(const ContactLaw& law, double e);

// Duration of an undamped head-on collision of a pair of effective mass m_eff and
// effective radius reff whose largest overlap is max_overlap. Harmonic: pi sqrt(m*/k)
// for any overlap; Hertz: 2.943 alpha_max / v_impact, from
// t_c = (2 alpha_max / v) B(1/(p+1), 1/2) / (p+1).
double collision_time(const ContactLaw& law, double m_eff, double reff, double max_overlap);

} // namespace bijam
