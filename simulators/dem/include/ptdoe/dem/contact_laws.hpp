#pragma once
// The contact law, slot by slot, one file per model under models/: each a stateless kernel of its
// inputs (SI units), inline so that the engine's passes (the vectorised pair pass, the branching
// pair pass, the wall pass) all call the same code and the compiler still sees the whole law inside
// each loop. A contact runs the slots in this order:
//   normal      normal_hertz: the elastic force, the contact radius Mindlin's stiffnesses use, the
//               load
//   cohesion    none | cohesion_jkr (replaces Hertz; attaches on touch, holds to the tear-off
//               approach) | cohesion_sjkr (an attraction k A on top of Hertz, the load left as
//               Hertz's) | cohesion_dmt (a constant attraction 2 pi R* Gamma on top of Hertz while
//               touching)
//   damping     damping_viscous: 2 sqrt(5/6) zeta sqrt(S m*) for both directions
//   tangential  tangential_mindlin: the history spring turned into the tangent plane, stretched by
//               the slip, held to the Coulomb limit mu * load
//   rolling     none | rolling_cdt: a constant torque mu_r R* load against the relative rotation,
//               capped so that it cannot reverse it within a step | rolling_edem: each particle's
//               own torque mu_r R_i load against its own rotation | rolling_epsd2: a torque spring,
//               k_t R*^2 per radian of relative rolling, held to mu_r R* load (its history slot: the
//               torque)
// The geometry stays with the pass (a pair's centre line, a wall's touch): what the laws take of it
// is the overlap, R* (the sphere's radius against a wall), and for the simplified JKR the area
// where the surfaces cut. The models are registered in contact_models.inc, whose header says how to
// add one.

#include "ptdoe/dem/contact.hpp"
#include "ptdoe/dem/models/normal_hertz.hpp"
#include "ptdoe/dem/models/cohesion_jkr.hpp"
#include "ptdoe/dem/models/cohesion_sjkr.hpp"
#include "ptdoe/dem/models/cohesion_dmt.hpp"
#include "ptdoe/dem/models/damping_viscous.hpp"
#include "ptdoe/dem/models/tangential_mindlin.hpp"
#include "ptdoe/dem/models/rolling_cdt.hpp"
#include "ptdoe/dem/models/rolling_edem.hpp"
#include "ptdoe/dem/models/rolling_epsd2.hpp"
