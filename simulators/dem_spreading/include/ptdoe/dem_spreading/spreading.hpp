#pragma once
// The powder-spreading scene `dem.spreading` (seed 002, sections 2.2.4-2.3; DESIGN section 7): a
// heap of powder on a sample rectangle between four border plates, spread by a vibrating doctor
// blade; the layer left in the rectangle is measured with the surface metrics.

#include <utility>
#include <vector>

#include "ptdoe/sim/simulator.hpp"

namespace ptdoe::dem_spreading {

// The blade's cross-section in (x, z) relative to its front bottom corner, counter-clockwise: the
// front face (x = 0) pushes the powder along +x; behind the front the bottom is a flat strip
// `flat` long, then a face rising at the relief angle back to the rear (x = -length). A relief of
// zero gives a flat bottom over the whole length.
std::vector<std::pair<double, double>> blade_profile(double length, double height, double flat, double relief);

// Where the blade's bottom is at time s after it started (z of the front bottom corner above the
// substrate): between h_th and h_th + amplitude, starting at h_th (amplitude peak to peak).
double blade_bottom(double h_th, double amplitude, double frequency, double s);

sim::EngineInfo engine_info();

}  // namespace ptdoe::dem_spreading
