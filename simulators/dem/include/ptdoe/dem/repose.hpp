#pragma once
// Measuring the slope of a free surface: the highest particle top in bins along a line, and a
// least-squares line through those tops. A heap's flank (bins in the radius around the heap's axis
// x = y = 0) and a rotating drum's surface (bins across the drum, seen in the laboratory frame)
// both use it; the drum's avalanches are found in the history of its surface angle.

#include <cstddef>
#include <vector>

#include "ptdoe/dem/vec3.hpp"

namespace ptdoe::dem {

struct SlopeFit {
  double slope = 0.0;  // dz / ds
  double angle = 0.0;  // atan(-slope) [rad]: positive where the surface falls as s grows
  double r2 = 0.0;
  int bins_used = 0;
};

// The line through the highest `tops` in `bins` equal bins of `abscissa` over [low, high).
// Throws std::invalid_argument for an empty range or fewer than three bins, std::runtime_error when
// fewer than three bins hold a top.
SlopeFit top_line_fit(const std::vector<double>& abscissa, const std::vector<double>& tops, double low, double high, int bins);

// A heap's flank between the radii `inner` and `outer` (bins in rho = hypot(x, y)).
SlopeFit heap_slope(const std::vector<Vec3>& centres, const std::vector<double>& radii, double inner, double outer, int bins);

// A heap's surface is that of its particles at rest. A grain still falling (one the cylinder's wall
// carried up and let go of as it left) is no part of the flank, yet as a bin's highest top it would
// set the envelope's slope: keeps the particles slower than `speed` (the scene's rest speed).
struct RestingParticles {
  std::vector<Vec3> centres;
  std::vector<double> radii;
  std::size_t left_out = 0;  // particles at or above `speed`
};
RestingParticles resting_particles(const std::vector<Vec3>& centres, const std::vector<double>& radii, const std::vector<Vec3>& velocities,
                                   double speed);

// The flank fitted in `sectors` equal sectors of azimuth on their own (heap_slope's bins in each):
// where heap_slope's tops are the highest over every azimuth (the envelope, which leans to the
// steepest side of a lopsided heap and to single proud particles), these are each side's own.
struct SectorSlopes {
  std::vector<double> angles;  // of the sectors with three or more occupied bins [rad]
  double mean = 0.0;           // NaN where none could be fitted
  double spread = 0.0;         // sample standard deviation over the sectors (NaN below two)
};
SectorSlopes heap_sector_slopes(const std::vector<Vec3>& centres, const std::vector<double>& radii, double inner, double outer, int bins,
                                int sectors);

// A drum's surface, the drum's axis along y through the origin: the particles (given in the drum's
// frame) are turned by `tilt` about +y into the laboratory frame (gravity along -z), and the tops
// fitted across |x| < half_width. The angle is positive where the surface rises towards -x, the
// side a drum turning about +y lifts.
SlopeFit drum_surface(const std::vector<Vec3>& centres, const std::vector<double>& radii, double tilt, double half_width, int bins);

// Avalanches in a history of surface angles: the surface steepens until it fails and falls back.
// An avalanche is counted when the angle falls `drop` below the highest value since the last one;
// its peak is that highest value and its rest angle the lowest value before the surface has
// steepened by `drop` again. The series is read as starting at rest: nothing counts until the
// surface has risen `drop` above its lowest angle, so a settling slump at the start is no avalanche.
struct Avalanches {
  std::vector<double> peaks;  // angle at the onset of each avalanche
  std::vector<double> rests;  // angle after each (one fewer when the series ends inside one)
  // The sample standard deviation of the peaks (NaN below two): how much one run's avalanches
  // scatter, against which the seed-to-seed scatter of their mean can be read.
  double peak_spread() const;
};
Avalanches find_avalanches(const std::vector<double>& angles, double drop);

}  // namespace ptdoe::dem
