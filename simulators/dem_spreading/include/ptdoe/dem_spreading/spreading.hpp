#pragma once
// The powder-spreading scene `dem.spreading` (seed 002, sections 2.2.4-2.3; DESIGN section 7): a
// heap of powder on a sample rectangle between four border plates, spread by a vibrating doctor
// blade; the layer left in the rectangle is measured with the surface metrics.

#include <cstdint>
#include <utility>
#include <vector>

#include "ptdoe/dem/walls.hpp"
#include "ptdoe/sim/simulator.hpp"

namespace ptdoe::dem_spreading {

// The blade's cross-section in (x, z) relative to its front bottom corner, counter-clockwise: the
// front face (x = 0) pushes the powder along +x; behind the front the bottom is a flat strip
// `flat` long, then a face rising at the relief angle back to the rear (x = -length). A relief of
// zero gives a flat bottom over the whole length.
std::vector<std::pair<double, double>> blade_profile(double length, double height, double flat, double relief);

// The blade of one trial, as the scene hands it to the engine: its front face over the start end of
// the sample, moving along +x at u_tr from `start` on while its bottom oscillates between h_th and
// h_th + A_vib (A_vib peak to peak) at f_vib, starting at h_th; with `blade.ramp` it speeds up from
// rest to u_tr over that distance first.
dem::Wall trial_blade(const sim::ParameterSet& p, double start);

// A trial's cost, for scheduling and estimates: the particle-steps of its blade phase, the particles
// (`powder.count`, or the dose over the sample divided by the distribution's mean particle volume)
// times the steps ((sample + blade length + ramp) / u_tr + relax_time, over the time step).
double spreading_cost(const sim::ParameterSet& p);

// Where the powder is generated before it settles into the heap: over `heap.footprint` of the
// sample's length from its start end and its whole width; for `fall` from the end plates' top
// (h_th) to `heap.factory_height` above it, for `compact` from the substrate up to the height at
// which `solid_volume` fills the box at `heap.fill_fraction`.
struct GenerationBox {
  dem::Vec3 low, high;
};
GenerationBox generation_box(const sim::ParameterSet& p, double solid_volume);

// How far the bed's bottom slid along the substrate during the pass. `before`: the grains resting on
// the substrate over the sample when the blade starts (id, x); `after`: every particle left at the
// end. A grain no longer there (removed beyond the far plate) counts as having reached `far_end`
// (the sample's far end: at least that far) and as slid. The median of the displacements along x,
// and the share of grains that moved more than `threshold` along +x or left. On the paper's square
// the fast blade moves the whole bed's bottom ahead of it: what leaves the pass's start bare
// (dem_spreading's README, "The paper's scale").
struct SubstrateGrain {
  std::int64_t id;
  double x;
};
struct SubstrateSlide {
  double median = 0.0;         // m, signed (+x is the spreading direction)
  double slid_fraction = 0.0;  // moved more than the threshold along +x, or left
  std::size_t grains = 0;
};
SubstrateSlide substrate_slide(const std::vector<SubstrateGrain>& before, std::vector<SubstrateGrain> after, double far_end,
                               double threshold);

sim::EngineInfo engine_info();

}  // namespace ptdoe::dem_spreading
