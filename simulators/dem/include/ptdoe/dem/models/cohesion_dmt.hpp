#pragma once
// The cohesion slot's `dmt` (Derjaguin-Muller-Toporov, the stiff-sphere limit of adhesion that seed
// 002's Table 4 weighs against JKR): the attraction 2 pi R* Gamma, the pull-off force, acts on top
// of Hertz while the surfaces touch, with no hysteresis. The contact itself carries the Hertz load
// (the adhesion acts around it), so the Coulomb and rolling limits take Hertz's.

#include "ptdoe/dem/models/normal_hertz.hpp"

namespace ptdoe::dem {

inline double dmt_pull_off_force(double r_star, double work_of_adhesion) { return 2.0 * 3.14159265358979324 * r_star * work_of_adhesion; }
inline void add_dmt_attraction(NormalForce& normal, double pull_off) { normal.elastic -= pull_off; }

}  // namespace ptdoe::dem
