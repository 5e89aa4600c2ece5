#pragma once
// The powder-spreading scene `dem.spreading` (seed 002, sections 2.2.4-2.3; DESIGN section 7): a
// heap of powder on a sample rectangle between four border plates, spread by a vibrating doctor
// blade; the layer left in the rectangle is measured with the surface metrics.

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
// h_th + A_vib (A_vib peak to peak) at f_vib, starting at h_th.
dem::Wall trial_blade(const sim::ParameterSet& p, double start);

// A trial's cost, for scheduling and estimates: the particle-steps of its blade phase, the particles
// (`powder.count`, or the dose over the sample divided by the distribution's mean particle volume)
// times the steps ((sample + blade length) / u_tr + relax_time, over the time step).
double spreading_cost(const sim::ParameterSet& p);

sim::EngineInfo engine_info();

}  // namespace ptdoe::dem_spreading
