#pragma once
// Force transmission through one particle and random walks of force quanta through a die
// (seed 000, sections 3.2-3.6). Coordinates: die axis along z, z = 0 at the loaded top surface,
// z = H at the bottom punch; metres throughout.

#include <array>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include <Eigen/Core>

#include "ptdoe/compaction_mc/contact_statistics.hpp"

namespace ptdoe::compaction_mc {

using Vec3 = Eigen::Vector3d;

// xoshiro256** with SplitMix64 seeding: small state, so every walk gets its own stream seeded from
// (run seed, walk index) and the result does not depend on how walks are spread over threads.
class Random {
 public:
  Random(std::uint64_t seed, std::uint64_t stream);
  std::uint64_t next();
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)

 private:
  std::array<std::uint64_t, 4> s_{};
};

enum class ContactModel { Sphere, Irregular };
// What to do when the equilibrium needs a tensile (negative) force at a frictionless contact:
// Reverse takes the thesis's way (the contact's normal is turned round, so the same equilibrium is
// carried by a compressive force from the other side); Resample draws the contact set again.
enum class TensileContacts { Reverse, Resample };

// The contacts of one particle in its own frame: z' along the incoming force, origin at the input
// contact. `normal` is the direction in which the contact pushes the next particle.
struct ContactSet {
  int count = 0;  // 3 (sphere: concurrent normals leave three equations) or 6
  std::array<Vec3, 6> position;
  std::array<Vec3, 6> normal;
};

// Sphere model: three contacts uniformly on the far hemisphere (polar CDF 1 - cos theta), radial
// normals, for a sphere of the given radius.
ContactSet sphere_contacts(double radius, Random& random);
// Irregular model: six contacts placed by the sectioned Feret (axial) and sectioned filament
// (radial) distributions, alpha = atan(BA / OB) <= 45 degrees as in the thesis's GENERATOR,
// azimuth uniform; surface normals isotropic over the forward hemisphere.
ContactSet irregular_contacts(const SectionSampler& sampler, Random& random);

struct Balance {
  std::array<double, 6> force{};  // magnitudes per unit input force (after any reversal, >= 0)
  bool solved = false;            // false: singular or near-singular system
  bool tensile = false;           // some contact needed tension (before reversal)
  double reciprocal_condition = 0.0;  // smallest over largest pivot of the elimination
};

// Solves the equilibrium of a frictionless particle loaded by a unit force along z' at the origin:
// sum f_j n_j = e_z and sum f_j (r_j x n_j) = 0 (moments about the input contact); for three
// concurrent contacts the force balance alone. Gaussian elimination with partial pivoting; a smallest-to-largest pivot
// ratio below `singular_below` counts as singular (and the set is drawn again). With Reverse, negative forces flip their normals.
Balance solve_balance(ContactSet& contacts, TensileContacts tensile, double singular_below = 1e-12);

// The rotation taking a particle frame to the die frame with z' = direction, built from the
// thesis's two rotations (psi about Z, then gamma about the rotated Y axis, which stays in the XY
// plane).
Eigen::Matrix3d particle_frame(const Vec3& direction);

// The die wall (the README's Monte Carlo section): a quantum that reaches the wall travelling along the unit
// `direction` is held there by friction with probability min(1, mu |d . n| / |d_z|), n the wall's
// outward horizontal normal: the Coulomb limit mu F_n against the axial part the wall would have
// to carry. 1 for a quantum with no axial part.
double wall_hold_probability(double wall_friction, const Vec3& direction, const Eigen::Vector2d& outward);
// A quantum not held slides off: its outward radial part is reversed (one already heading inside
// keeps its direction).
Vec3 slid_off_wall(const Vec3& direction, const Eigen::Vector2d& outward);

// The stable scheme's choice of the contact a quantum follows: contact j with probability
// force[j] / sum(force), for u uniform in [0, 1). Returns the index; the last one for rounding.
int force_share_choice(const double* force, int count, double u);

enum class Mode { Stable, Faithful };

struct WalkSettings {
  double diameter = 0.0254;   // die diameter D
  double height = 0.01016;    // powder height H
  double wall_friction = 0.0; // Coulomb coefficient at the die wall
  ContactModel model = ContactModel::Irregular;
  TensileContacts tensile = TensileContacts::Reverse;
  Mode mode = Mode::Stable;
  double faithful_start = 1e50;   // the thesis's initial force quantum (plain doubles)
  double mean_diameter = 250e-6;  // for sphere radii when no sampler is given, and for reporting
  double d_min = 200e-6, d_max = 300e-6;  // sphere-model diameters (uniform)
  // The loaded top punch: Reflect sends a quantum that comes back up into the powder again, normal
  // to the punch (the press holds its load, so all of it must end at the bottom or the wall);
  // Absorb ends the walk there, as the thesis's walks did.
  bool top_reflects = true;
  long max_steps = 1000000;       // a walk still inside after this many particles is abandoned
  int profile_slices = 40;        // depth bins for the profiles
  double grid_dr = 0.02 * 0.0254; // force-diagram grid (the thesis: 0.02 x 0.1 inch)
  double grid_dz = 0.1 * 0.0254;
  double surface_spacing = 0.0;   // lattice spacing of the surface particles (appendix 3.3)

  // Cells of the force diagram: radial and axial lines over the die (at least one each).
  int grid_radial_lines() const;
  int grid_axial_lines() const;
  std::size_t grid_cells() const {
    return static_cast<std::size_t>(grid_radial_lines() + 1) * static_cast<std::size_t>(grid_axial_lines() + 1);
  }
};

// Everything the walks leave behind. Fractions are of the applied load (each stable quantum
// carries 1 / walks of it); sums in fixed walk order, so any thread count gives the same bits.
struct Tally {
  long walks = 0;
  long steps = 0;
  long bottom = 0, wall = 0, top = 0, abandoned = 0;     // where quanta ended
  long top_returns = 0;                                  // reflections at the top punch
  double deposited = 0.0;          // stable: quanta absorbed at boundaries; faithful: their force
  double injected = 0.0;           // what was put in, same units
  long rejected_sets = 0;          // contact sets drawn again (tension with Resample, singular)
  long singular_sets = 0;
  long tensile_contacts = 0;       // contacts that needed tension (reversed or redrawn)
  // Depth profiles (profile_slices bins over H):
  double bottom_load = 0.0, top_load = 0.0;  // carried force of the quanta ending there
  std::vector<double> wall_absorbed;      // quanta taken by wall friction in the slice
  std::vector<double> wall_normal;        // sum of radial force components pressing the wall
  // Force diagram: forces crossing the cylinder r = i dr inside depth cell k (r and z components)
  // and crossing the plane z = k dz inside radial cell i; outward/downward positive.
  int grid_nr = 0, grid_nz = 0;
  std::vector<double> vertical_r, vertical_z, horizontal_r, horizontal_z;
  // Lateral spread of the quanta reaching the bottom (sum of squared horizontal displacement).
  double spread_sq = 0.0;
  // Faithful mode: walks whose force underflowed (fell below the smallest normal double) and the
  // sum of the depths at which that happened; the smallest force seen.
  long underflowed = 0;
  double underflow_depth_sum = 0.0;
  long underflow_steps_sum = 0;
  double smallest_force = 0.0;
  // Net downward crossings of the profile planes z = k H / slices (k = 1..slices): with the quanta
  // that ended above a plane they must add up to the quanta put in, for every depth.
  std::vector<double> plane_net_crossings;
  // Per batch (walk index modulo the batch count): walks and quanta reaching the bottom, for the
  // statistical error of the responses.
  std::vector<double> batch_walks, batch_bottom, batch_wall;

  void resize(const WalkSettings& settings, int batches);
  void add(const Tally& other);  // other's walks follow this one's
};

// What one particle does to the force passing it does not depend on where the walk is: the
// contacts are drawn in the particle's own frame, independently for every particle. So the
// responses (followed contact's offset and normal in that frame, and its force per unit input)
// can be drawn once, exactly as a walk would draw them, and walks then pick from the pool: a
// particle costs a table look-up and a rotation instead of a contact draw and a 6 x 6 solve.
// With a million responses the pool's distribution differs from the model's by about 1e-3 in any
// probability, below the statistical error of any practical walk count (a test compares the two).
// Memory for large tables read at random: aligned to 2 MB and offered to the kernel for huge
// pages, so that a random read does not also miss the TLB (Linux; elsewhere a plain allocation).
template <typename T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(std::size_t n);
  void deallocate(T* p, std::size_t) { std::free(p); }
  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
};
void* allocate_huge(std::size_t bytes);
template <typename T>
T* HugePageAllocator<T>::allocate(std::size_t n) {
  return static_cast<T*>(allocate_huge(n * sizeof(T)));
}

struct ParticlePool {
  // Two responses per cache line (single precision: 1e-7 of a particle size is far below anything
  // the walks resolve, and the direction is normalised again after the rotation).
  struct alignas(32) Response {
    float offset[3];
    float direction[3];
    float force;
  };
  std::vector<Response, HugePageAllocator<Response>> responses;
  long rejected_sets = 0, singular_sets = 0, tensile_contacts = 0;  // while drawing the pool
  std::size_t size() const { return responses.size(); }
};
ParticlePool draw_particle_pool(const WalkSettings& settings, const SectionSampler* sampler, std::uint64_t seed,
                                long size, int threads);

// Runs walks [first, first + count) of the run `seed` on `threads` threads; with a pool, the
// particles' responses come from it.
Tally run_walks(const WalkSettings& settings, const SectionSampler* sampler, std::uint64_t seed, long first,
                long count, int threads, int batches = 16, const ParticlePool* pool = nullptr);

// The thesis's single-particle force diagram (Figure 5.7) and its sub-systems (Appendix 3.2): walks
// from one surface particle at r = 0 in powder without a wall. For every sub-system, a cylinder of
// radius a dr and depth b dz (a = 1..nr, b = 1..nz), the walk's first exit is recorded as through
// its bottom or its side, so one set of walks answers every smaller system, which is what the
// thesis's four-index labels F(I, X, Z, J) achieve; the top punch reflects.
struct SubsystemDiagram {
  int nr = 0, nz = 0;
  double dr = 0.0, dz = 0.0;
  long walks = 0;
  long unfinished = 0;             // walks still inside the largest system after max_steps
  std::vector<double> bottom_exit; // [(a-1) * nz + (b-1)]: fraction leaving (a, b) through its bottom
  std::vector<double> side_exit;   // ... through its side
  double bottom(int a, int b) const { return bottom_exit[static_cast<std::size_t>((a - 1) * nz + (b - 1))]; }
  double side(int a, int b) const { return side_exit[static_cast<std::size_t>((a - 1) * nz + (b - 1))]; }
};
SubsystemDiagram run_point_load(const WalkSettings& settings, const SectionSampler* sampler, int nr, int nz,
                                std::uint64_t seed, long walks, int threads, const ParticlePool* pool = nullptr);

// Start position of walk i: the surface particles on a square lattice of spacing s inside the
// punch (appendix 3.3: neighbours 2r / (1 - voidage) apart), visited in turn.
std::vector<Eigen::Vector2d> surface_particles(double diameter, double spacing);
double surface_spacing(double mean_diameter, double voidage);

}  // namespace ptdoe::compaction_mc
