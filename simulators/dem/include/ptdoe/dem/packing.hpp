#pragma once
// Measures of a packing and the insertion of particles without overlaps.

#include <random>
#include <string>
#include <vector>

#include "ptdoe/dem/vec3.hpp"

namespace ptdoe::dem {

// Volume of a sphere of radius r centred at height c that lies between the planes z = z0 and z1.
double sphere_slab_volume(double c, double r, double z0, double z1);

struct Placement {
  Vec3 centre;
  double radius;
};

// Places spheres of the given radii (largest first) at uniformly random positions inside the box
// [low, high] (centres at least one radius from its faces) with no two overlapping; each sphere
// gets `attempts` tries. Throws std::runtime_error naming how many could not be placed.
// `periodic_y` lets spheres straddle the y faces (overlap checked through them).
std::vector<Placement> insert_without_overlap(std::vector<double> radii, Vec3 low, Vec3 high, std::mt19937_64& random,
                                              int attempts = 1000, bool periodic_y = false);

// Particles of one frame of a LIGGGHTS (LAMMPS) dump written by `dump custom ... radius x y z vx vy
// vz` (columns found by their names in the ATOMS header; velocities 0 where absent): placements
// and velocities. The last frame, or the one of `timestep` (>= 0). Every line is checked: a row
// with too few or too many fields, text or NaN, an atom count other than ITEM: NUMBER OF ATOMS,
// a frame that is not there; each is a std::runtime_error "FILE:LINE: ...".
struct DumpState {
  std::vector<Placement> placements;
  std::vector<Vec3> velocities;
  long long timestep = -1;  // of the frame read
};
DumpState read_liggghts_dump(const std::string& path, long long timestep = -1);
DumpState parse_liggghts_dump(const std::string& text, const std::string& file, long long timestep = -1);

}  // namespace ptdoe::dem
