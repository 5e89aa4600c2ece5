#pragma once
// Random polydisperse disc packings for the lattice model (seed 001's conclusion names them as the
// next step beyond its regular array): discs deposited one at a time between two vertical walls on
// a flat bottom, each falling straight down and then rolling over what it lands on until it rests
// on two supports (discs, a wall or the bottom) that straddle its centre, or on the bottom (the
// sequential deposition of Visscher and Bolsterli). Every contact of the result touches exactly (to
// round-off), and every disc is held against gravity.

#include <cstdint>
#include <vector>

#include "ptdoe/lattice/truss.hpp"

namespace ptdoe::lattice {

struct Disc {
  Vec2 centre;
  double radius = 0.0;
};

// `count` discs of radii uniform in [mean (1 - spread), mean (1 + spread)] deposited between walls
// at x = 0 and x = width, the bottom at y = 0, their drop positions from `seed`. Throws
// std::invalid_argument for a disc wider than the box.
std::vector<Disc> deposit_discs(int count, double width, double mean_radius, double spread, std::uint64_t seed);

}  // namespace ptdoe::lattice
