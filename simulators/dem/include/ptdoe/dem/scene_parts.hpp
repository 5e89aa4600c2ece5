#pragma once
// Pieces the DEM scenes share: the declared fields of a material and of a contact, and reading
// them back from resolved parameters.

#include <random>
#include <string>
#include <vector>

#include "ptdoe/dem/contact.hpp"
#include "ptdoe/dem/engine.hpp"
#include "ptdoe/sim/schema.hpp"
#include "ptdoe/sim/simulator.hpp"

namespace ptdoe::dem {

// Fields density, shear_modulus, poisson_ratio under `name`.
sim::Field material_fields(const std::string& name, double density, double shear, double poisson, const std::string& doc);
// Fields restitution, friction, rolling_friction, work_of_adhesion, cohesion_energy_density under `name`.
sim::Field interaction_fields(const std::string& name, double restitution, double friction, double rolling, const std::string& doc,
                              double work_of_adhesion = 0.0);

// The size fields of a powder: d10, d50, d90, fit (two_quantile | least_squares), d_min, d_max.
std::vector<sim::Field> powder_size_fields();
// Fields of a powder under `name`: count (default `count`, at least `min_count`), d10, d50, d90,
// fit (two_quantile | least_squares), d_min, d_max; `extra` fields are appended.
sim::Field powder_fields(const std::string& name, double count, double min_count, const std::string& count_doc, std::vector<sim::Field> extra,
                         const std::string& doc);
// Radii sampled from such a powder; throws sim::InvalidParameters when the quantiles do not grow.
std::vector<double> sample_radii(const sim::ParameterSet& p, const std::string& prefix, std::mt19937_64& random);
// Radii sampled from the powder under `prefix` until their solid volume reaches `volume`.
std::vector<double> sample_radii_for_volume(const sim::ParameterSet& p, const std::string& prefix, double volume, std::mt19937_64& random);
// The check a powder needs beyond per-key ranges (d_min < d_max, d10 < d50 < d90).
void check_powder(const sim::ParameterSet& p, const std::string& prefix);
// With `air_drag`, a grain falling through air must not count as at rest: the speed under key
// `rest_speed` must lie below the terminal speed of the powder's smallest grains (d_min of
// `powder`, the density of `material`); throws sim::InvalidParameters saying what to set.
void check_rest_speed_in_air(const sim::ParameterSet& p, const std::string& powder, const std::string& material,
                             const std::string& rest_speed = "settle.rest_speed");

// The speed below which `fraction` of the particles move (0 when there are none).
double speed_quantile(const Particles& particles, double fraction);

// Steps `engine` until 99 % of its particles are slower than `rest_speed` (checked every 0.5 ms
// of simulated time, from `min_time` on) and returns the steps taken; throws SimulationError naming
// `what` when `max_time` passes first.
long settle(Engine& engine, double min_time, double max_time, double rest_speed, const sim::TrialContext& context, const std::string& what);

// The step of a scene: `fraction` of the Rayleigh time of its smallest particle (`r_min`), unless
// a cohesive contact of that particle with its own kind or with the wall needs less
// (cohesive_time_step), so that a calibration may raise Gamma freely.
double scene_time_step(double fraction, double r_min, const Material& particle, const Material& wall, const Interaction& pp,
                       const Interaction& pw);

// A cylinder's wall: `sides` plates `thickness` thick, tangent from outside to the circle of
// `radius` about the origin in the plane of the unit vectors e1 and e2, the k-th at the angle
// 2 pi (k + phase) / sides from e1, each extruded along e2 x e1 over [from, to] and made of
// material 1. The chords are 2 % longer than the polygon's sides, so that neighbours close the
// corners.
std::vector<Wall> ring_of_plates(double radius, double thickness, int sides, double phase, const Vec3& e1, const Vec3& e2, double from,
                                 double to);

Material material_of(const sim::ParameterSet& p, const std::string& prefix);
Interaction interaction_of(const sim::ParameterSet& p, const std::string& prefix);
// The check a contact needs beyond per-key ranges: at most one cohesion model.
void check_interaction(const sim::ParameterSet& p, const std::string& prefix);

// Coarse graining (the key `coarse_grain`, k): the powder is simulated with grains k times its own
// size, so that a test of the laboratory's size needs no more particles than a small one. The
// powder's diameters and the skin are multiplied by k and the work of adhesion (JKR, DMT) of each
// contact by k: a contact's pull-off (1.5 or 2 pi R* Gamma) grows by k^2 with the area a grain
// stands for, so the powder's cohesive strength (pull-off / d^2), which a heap's or a drum's flank
// feels against the weight of a bed of its height, stays the powder's. Friction, rolling
// friction, restitution and the moduli stay (JKR's contact radius keeps its share of the grain's).
// What does not carry over: effects of the grain count (the coarse test holds as many grains as the
// small one, the real powder k^3 times more) and of a grain's own Bond number (pull-off / weight, k
// times lower). A cohesion model without such a rule (the simplified JKR) is refused at k != 1.
sim::Field coarse_grain_field();
// The parameters the scene runs with at its `coarse_grain` (themselves at k = 1).
sim::ParameterSet coarse_grained(const sim::ParameterSet& p, const std::string& powder, const std::vector<std::string>& contacts);

// `output.snapshots`: every scene's snapshots for ParaView (HDF5 files and an XDMF index).
sim::Field output_fields();
// Attaches the scene's snapshots, if it asks for them, to the engine that runs: into
// OUTPUT_DIR/FOLDER/ as trial_NNNN_*.h5 and trial_NNNN.xmf (OUTPUT_DIR the run's directory in a
// plan, the current one for `doe sim`).
void attach_snapshots(Engine& engine, const sim::ParameterSet& p, const sim::TrialContext& context);
// The trial's note of where its snapshots are, and how many were written.
void report_snapshots(const Engine& engine, const sim::ParameterSet& p, const sim::TrialContext& context, sim::TrialOutcome& out);

}  // namespace ptdoe::dem
