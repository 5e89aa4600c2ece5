#pragma once
// The DEM engine: spheres in structure-of-arrays storage, Hertz-Mindlin contacts with tangential
// history and the Coulomb limit, constant-torque rolling friction, hysteretic JKR cohesion,
// gravity and air drag, plane and prism walls with prescribed motion, a multi-level grid with a
// Verlet skin, and a synchronised velocity-Verlet integrator.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "ptdoe/dem/contact.hpp"
#include "ptdoe/dem/contact_laws.hpp"
#include "ptdoe/dem/vec3.hpp"
#include "ptdoe/dem/output.hpp"
#include "ptdoe/dem/walls.hpp"

namespace ptdoe::dem {

struct PairBatch;  // the pair loop's scratch between its passes (engine.cpp)

// A trial stopped by its diagnostics (NaN, runaway energy, overlaps beyond the bound).
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Integrator {
  // Damping and friction limits see velocities advanced to the full step (v(t+dt/2) + a(t) dt/2),
  // in time with the positions, after Vyas et al.'s analysis of DEM with static friction; the
  // tangential spring grows by the slip between the positions (half-step velocity times dt),
  // measured about the mid-step contact normal.
  Synchronized,
  // Textbook velocity Verlet: forces see the half-step velocities.
  VelocityVerlet,
};

struct EngineSettings {
  double time_step = 1e-8;
  Vec3 gravity{0.0, 0.0, -9.81};
  bool air_drag = false;  // Schiller-Naumann drag in still air; skipped entirely when false
  double air_density = 1.225;
  double air_viscosity = 1.81e-5;
  double skin = 2e-6;  // Verlet skin; the list is rebuilt when a particle has moved half of it
  // The pair loop reads, of the Verlet list, the pairs closer than this fraction of the skin (the
  // near skin) and those JKR holds, taken anew from the list whenever a particle has moved half
  // the near skin: the list holds about twice as many pairs as touch, most of them far from
  // touching for many steps. Changes no result (a pair left out cannot touch before the next
  // take); 0 or 1: the whole list. An eighth: on the bed of 20 000 (single runs) 36 700 of 52 500
  // listed pairs, a take every 20 steps, 6 % faster than a quarter (40 200 pairs) and as fast as a
  // sixteenth (34 100 pairs, twice the takes). Where they should not pay, the list itself is read
  // (cut_pairs decides at each build).
  double near_skin_fraction = 0.125;
  bool near_lists_always = false;  // in use whether or not they are expected to pay (for tests)
  // How far a wall may move before only its candidate list is rebuilt (the pair list does not
  // depend on walls); candidates are taken within skin + wall_skin. A vibrating blade wants more.
  double wall_skin = 1e-6;
  // A frozen particle wakes (is integrated again) when it touches an unfrozen particle faster
  // than this, or one pressing into it deeper than wake_overlap_ratio of the smaller radius (a
  // slow squeeze): whatever pushes a resting particle sets it free (0: frozen ones never wake).
  double wake_speed = 0.0;
  double wake_overlap_ratio = 0.02;
  Integrator integrator = Integrator::Synchronized;
  double max_overlap_ratio = 0.5;  // overlap / smaller radius beyond which the trial stops
  // A particle pressed into a wall beyond that bound, or the smaller of two pressed into each
  // other, is removed (and counted) instead of stopping the trial: a blade sliding over a plate
  // as high as its gap crushes what it catches there.
  bool remove_crushed = false;
  double crush_overlap_ratio = 0.1;  // with remove_crushed: the overlap / radius at which a particle counts as crushed
  // The trial stops when the kinetic energy exceeds this many times a reference: the kinetic energy
  // at the first check plus what gravity could give by a fall across the particles' height extent.
  double runaway_factor = 1e3;
  int diagnostics_every = 1000;
  int threads = 1;  // OpenMP threads for forces and integration (the results are the same for any count)
  // Every this many neighbour builds the particles are renumbered along a space-filling (Morton)
  // curve, so that contact partners sit close in memory (0: never; indices then stay as added,
  // apart from removals). Scenes turn it on; code that keeps particle indices across steps must
  // not, or must go by Particles::id.
  int sort_every = 0;
  // Periodic in y between these bounds (minimum-image contacts, positions wrapped).
  bool periodic_y = false;
  double period_low_y = 0.0;
  double period_high_y = 0.0;
  // The engine may work in a frame turning steadily at frame_spin [rad/s] about an axis through
  // frame_origin (a rotating drum seen from the drum, whose walls then stand still). Positions,
  // velocities and spins are then relative to that frame; each particle feels the Coriolis and
  // centrifugal forces -m (2 W x v + W x (W x r)) and the torque -I W x w, which keep the motion
  // that of the inertial frame. Gravity is what set_gravity says (the scene turns it with the frame).
  Vec3 frame_spin{};
  Vec3 frame_origin{};
  // Particles that leave this box are removed (when remove_outside is true).
  bool remove_outside = false;
  Vec3 domain_low{-1.0, -1.0, -1.0};
  Vec3 domain_high{1.0, 1.0, 1.0};
};

struct Particles {
  std::vector<double> x, y, z, vx, vy, vz, wx, wy, wz;
  std::vector<double> fx, fy, fz, tx, ty, tz;
  std::vector<double> radius, mass, inverse_mass, inverse_inertia;
  std::vector<int> material;
  std::vector<std::int64_t> id;
  // Frozen particles are not moved and feel no wall; pairs of two frozen ones are skipped (their
  // history kept). Scenes freeze settled particles far from anything that moves.
  std::vector<unsigned char> frozen;
  std::size_t size() const { return x.size(); }
  Vec3 position(std::size_t i) const { return {x[i], y[i], z[i]}; }
  Vec3 velocity(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }
  Vec3 spin(std::size_t i) const { return {wx[i], wy[i], wz[i]}; }
};

struct Diagnostics {
  long step = 0;
  double time = 0.0;
  double kinetic_energy = 0.0;     // translational + rotational
  double max_overlap_ratio = 0.0;  // largest overlap / smaller radius
  std::size_t contacts = 0;        // particle-particle contacts with overlap > 0
  std::size_t wall_contacts = 0;
  std::size_t particles = 0;
  long neighbour_builds = 0;
  long near_takes = 0;        // times the near lists were taken from the list (EngineSettings::near_skin_fraction)
  std::size_t near_pairs = 0;  // pairs in them at the last take
  long crushed = 0;  // particles removed for overlapping a wall beyond the bound (remove_crushed)
};

struct Timings {
  double neighbour_s = 0.0, contacts_s = 0.0, walls_s = 0.0, integration_s = 0.0;
};

class Engine {
 public:
  // `interactions[a][b]` holds the pair properties of materials a and b (symmetric).
  Engine(std::vector<Material> materials, std::vector<std::vector<Interaction>> interactions, EngineSettings settings);

  std::size_t add_particle(Vec3 position, double radius, int material, Vec3 velocity = {}, Vec3 spin = {});
  std::size_t add_wall(Wall wall);

  void step();
  void run(long steps);
  // Changes the body acceleration between steps (a tilting table, a load ramp).
  void set_gravity(Vec3 gravity) { settings_.gravity = gravity; }
  // Sets the frame's rotation between steps (EngineSettings::frame_spin).
  void set_frame_spin(Vec3 spin) { settings_.frame_spin = spin; }
  // A wall's motion may be set between steps (a blade that starts once the heap has settled);
  // keep it continuous (WallMotion::start does) or the contacts see a jump.
  WallMotion& wall_motion(std::size_t wall) { return walls_.at(wall).motion(); }
  // Swaps a wall's geometry between steps (a blade profile that differs only where no particle
  // touches it); the neighbour lists are rebuilt at the next step, histories kept.
  void replace_wall(std::size_t wall, Wall replacement);
  // Freezes (1) or releases (0) every particle; frozen particles stop (velocities zero).
  void set_frozen(const std::vector<unsigned char>& frozen);
  void set_wake_speed(double speed) { settings_.wake_speed = speed; }
  std::size_t frozen_count() const;

  double time() const { return time_; }
  // Snapshots into `series` every `every` seconds of simulated time, the first after the next step,
  // at most `most` of them (nullptr: none). Copies of the engine share the series: attach it to the
  // engine that runs, after any copy.
  void set_snapshots(std::shared_ptr<SnapshotSeries> series, double every, int most);
  int snapshots_written() const { return snapshots_written_; }
  long steps() const { return step_; }
  const Particles& particles() const { return p_; }
  Particles& particles() { return p_; }
  const std::vector<Wall>& walls() const { return walls_; }
  const EngineSettings& settings() const { return settings_; }
  Diagnostics diagnostics() const;
  const Timings& timings() const { return timings_; }
  // Number of pairs in the Verlet list (candidates within the skin).
  std::size_t neighbour_pairs() const { return pairs_.size(); }
  // Particle-particle pairs within contact range found by the multi-level grid (for tests).
  std::vector<std::pair<std::size_t, std::size_t>> candidate_pairs() const;

  // Positions, radii, velocities, forces and ids at this step (HDF5; see SnapshotSeries for XDMF).
  void write_snapshot(const std::filesystem::path& file) const;
  // The complete state (particles, contact histories, neighbour lists, clock) to an HDF5 file, and
  // back into an engine built with the same materials, settings and walls: the run then continues
  // bit for bit as if it had not stopped (with any thread count).
  void save_restart(const std::filesystem::path& file) const;
  void load_restart(const std::filesystem::path& file);

 private:
  struct PairModel {
    double e_star, g_star, zeta, friction, rolling, gamma, tear_off_factor;
    double sjkr;  // simplified JKR's cohesion energy density k [J/m3] (0: none)
    double tangential_damping_factor;  // c_t / c_n = sqrt(S_t / S_n) = sqrt(4 G* / E*)
    JkrConstants jkr;
    Cohesion cohesion = Cohesion::none;  // the cohesion slot's model (contact_laws.hpp)
    Rolling rolling_model = Rolling::cdt;  // the rolling slot's model (none: rolling is 0)
    JkrLoad jkr_load = JkrLoad::effective;  // the load JKR's limits see
    JkrStiffness jkr_stiffness = JkrStiffness::contact_radius;  // the radius of JKR's stiffnesses
  };
  // A listed pair as the first pass of the pair loop reads it every step: its ends and what it
  // must know before it knows whether the pair touches (12 bytes). What the pair remembers
  // (PairHistory) sits beside the list, read only for the pairs that touch: the list streams past
  // about twice as many pairs as touch (a 2 um skin on the LIGGGHTS bed: 52 000 listed, 22 000
  // touching).
  struct Contact {
    std::uint32_t i, j;
    bool attached = false;           // JKR: touching once, held until tear-off
    bool tangential_loaded = false;  // its tangential spring may be non-zero (a -0 spring counts as none)
    bool spring_loaded = false;      // epsd2: its rolling spring may be non-zero
  };
  static_assert(sizeof(Contact) <= 12);
  // One line of cache a pair, aligned, so that a touching pair's history costs one line to read.
  struct alignas(64) PairHistory {
    double sx = 0.0, sy = 0.0, sz = 0.0;  // tangential spring
    double radius = 0.0;                  // JKR contact radius of the last step (Newton's start)
    double mx = 0.0, my = 0.0, mz = 0.0;  // epsd2's rolling spring: the torque taken from i and given to j
    float tear_off = 0.0f;                // JKR: the separation at which the contact breaks (set at the build)
  };
  static_assert(sizeof(PairHistory) == 64);
  struct WallState {
    double sx = 0.0, sy = 0.0, sz = 0.0;
    bool active = false;
    double radius = 0.0;  // JKR contact radius of the last step
    double mx = 0.0, my = 0.0, mz = 0.0;  // epsd2's rolling spring: the torque taken from the sphere
    double reach = 0.0;   // JKR: the tear-off distance, found at the first touch (a cube root each step otherwise)
  };

  // The contact histories slot by slot, as restart files name them (from format 2,
  // "slot.quantity") and as format 1 named them (a dataset per field); a model with history adds
  // its slot here, with the format that first wrote it (older files leave it zero).
  template <class State>
  struct HistorySlot {
    const char* name;
    const char* first_format_name;
    double State::*field;
    long long since_format = 1;
  };
  struct FlagSlot {
    const char* name;
    const char* first_format_name;
  };
  static std::span<const HistorySlot<PairHistory>> pair_history_slots();
  static std::span<const HistorySlot<WallState>> wall_history_slots();
  static constexpr FlagSlot kPairAttached{"jkr.attached", "pair_attached"};
  static constexpr FlagSlot kWallActive{"contact.active", "active"};
  static constexpr long long kRestartFormat = 3;

  void build_neighbours();
  // Renumbers the particles slab after slab across the box (slabs at least `reach` thick, the
  // reach of a typical pair), in Morton order of cells `cell` wide within each slab, carrying every
  // per-particle array and the pair histories along.
  void sort_spatially(double cell, double reach);
  void cache_tear_off(std::span<const Contact> pairs, std::span<PairHistory> histories) const;
  void build_wall_candidates();
  // The JKR tear-off distance of the most cohesive pair model at radius r_max: how far beyond
  // touching a contact can still hold (0 without cohesion).
  double largest_tear_off(double r_max) const;
  // The forces of the current state; with `kick`, the step's second half kick with them, in the
  // same team of threads. `moved_known`: whether a particle has moved half the skin since the
  // last build (0 or 1, found by the drift), or -1 to look here.
  // `near_moved`: whether a particle may have moved half the near skin since the near lists were
  // taken (true where unknown).
  void compute_forces(bool kick, int moved_known = -1, bool near_moved = true);
  // Whether a particle of [begin, end) has moved more than half the skin since the last build.
  bool moved_half_skin(long begin, long end) const;
  // Whether a particle of [begin, end) has moved more than half the near skin since the near
  // lists were taken.
  bool moved_half_near_skin(long begin, long end) const;
  // The arrays the integration loops read and write, as plain pointers (the loops are `omp simd`,
  // so the compiler need not prove them apart).
  struct StepArrays {
    double *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz, *ux, *uy, *uz, *ox, *oy, *oz;
    const double *fx, *fy, *fz, *tx, *ty, *tz, *inverse_mass, *inverse_inertia;
    const unsigned char* frozen;
  };
  StepArrays step_arrays();
  // The integration's loops over the particles [begin, end) (each thread's own).
  void first_half_kick_and_drift(long begin, long end);
  void second_half_kick(long begin, long end);
  void body_forces(long begin, long end);
  // The contact forces: serial preparation, the parts every thread of the team runs (each on its
  // parts of the cut), and the serial checks after the team (which throw SimulationError).
  void prepare_contact_forces();
  void pair_forces_team();
  // The pair loop's passes over a batch of the list (pair_forces_team): the touching pairs, their
  // normal slots (vectorised where one model without JKR serves all, else branching), their forces,
  // and the forces into the particles' sums; after the team's barrier, the shares that crossed
  // between threads.
  int gather_touching(PairBatch& b, const std::uint32_t* near, long& next, long last, bool plain, bool jkr);
  int plain_normals(PairBatch& b, int count, const PairModel& m, double& worst, std::size_t& worst_pair) const;
  int jkr_normals(PairBatch& b, int count, const PairModel& m, double& worst, std::size_t& worst_pair);
  int branching_normals(PairBatch& b, int count, double& worst, std::size_t& worst_pair);
  void solve_jkr_batch(PairBatch& b, const PairModel* uniform);
  static void forget_torn_contact(Contact& c, PairHistory& h, bool spring);
  void batch_forces(PairBatch& b, int kept) const;
  void edem_rolling_torques(PairBatch& b, int kept) const;
  void add_batch(const PairBatch& b, int kept, std::size_t thread);
  void add_deferred_shares(int threads);
  void wall_forces_team();
  // The wall pass's passes over a batch of one wall's candidates (wall_forces_team): the touching
  // ones with their normal slots, their forces, the forces into the particles' sums.
  int gather_wall_contacts(std::size_t w, long& next, long last);
  void wall_batch_forces(std::size_t w, int kept) const;
  void add_wall_batch(std::size_t w, int kept);
  void finish_contact_forces();
  std::vector<double> worst_of_;  // per part: the worst overlap / smaller radius and its pair
  std::vector<std::size_t> worst_pair_of_;
  std::string wall_failure_;
  void check();
  void remove_outside();
  // The y separation under the minimum-image convention when y is periodic.
  // Positions are kept inside the period, so |dy| < length and one correction suffices.
  double wrap_dy(double dy) const {
    if (!settings_.periodic_y) return dy;
    const double length = settings_.period_high_y - settings_.period_low_y;
    if (dy > 0.5 * length) return dy - length;
    if (dy < -0.5 * length) return dy + length;
    return dy;
  }
  // The pair model of every pair when the pair loop may take its vectorised second pass (see
  // shared_material_), or null.
  const PairModel* plain_pair_model() const;
  // The pair model of every pair when it is JKR (one material), for the second pass that decides
  // the pairs' fates vectorised (jkr_normals), or null.
  const PairModel* uniform_jkr_model() const;
  // Where the pair model of materials a and b stands in models_, of `materials` materials.
  static std::size_t model_index(int a, int b, std::size_t materials) { return static_cast<std::size_t>(a) * materials + static_cast<std::size_t>(b); }
  const PairModel& model(int a, int b) const { return models_[model_index(a, b, materials_.size())]; }

  std::vector<Material> materials_;
  std::vector<PairModel> models_;
  // Some pair model rolls by EDEM's rule (the pair loop's extra pass after the vectorised one,
  // edem_rolling_torques), or by epsd2's spring (its history carried through the batch).
  bool edem_rolling_any_ = false;
  bool spring_rolling_any_ = false;
  // The one material all particles share, or -1 (found at each neighbour build): with it, and
  // without JKR, waking or crushing, the pair loop's second pass has nothing to branch on and runs
  // vectorised (plain_pair_model).
  int shared_material_ = -1;
  EngineSettings settings_;
  Particles p_;
  std::vector<Wall> walls_;
  std::vector<std::vector<WallState>> wall_states_;
  std::vector<Contact> pairs_;
  std::vector<PairHistory> histories_;  // one per listed pair, in the list's order
  // The neighbour build's buffers, kept from build to build: the pairs each thread found, by the
  // part of the list they fall in, and the next list with its histories (swapped with the list).
  struct FoundPair {
    std::uint32_t i, j;
  };
  std::vector<std::vector<std::vector<FoundPair>>> found_by_;
  std::vector<Contact> spare_pairs_;
  std::vector<PairHistory> spare_histories_;
  std::vector<std::vector<std::uint32_t>> wall_candidates_;  // particles within reach of each wall
  std::vector<Vec3> built_wall_offset_;                       // wall positions at the last build
  std::vector<double> built_x_, built_y_, built_z_;  // positions at the last neighbour build
  // Velocities the forces see (synchronised or half-step).
  std::vector<double> ux_, uy_, uz_, ox_, oy_, oz_;
  double time_ = 0.0;
  std::shared_ptr<SnapshotSeries> snapshots_;
  double snapshot_every_ = 0.0, next_snapshot_ = 0.0;
  int snapshots_most_ = 0, snapshots_written_ = 0;
  long step_ = 0;
  long builds_ = 0;
  bool forces_valid_ = false;
  // What the pair loop's force pass reads of each particle, in one record of two cache lines (in
  // the order of detail::KinematicsNumber, records.hpp): the velocities the forces see, the
  // half-step velocities, the inverse mass and inertia; written by the drift, or by compute_forces
  // where no drift came before or a build has sorted or removed particles since. From 14 arrays
  // the force pass touches 14 lines of a pair's particle where it touches two records' lines, and
  // a second thread reading a boundary particle's arrays took their lines from their owner, whose
  // drift then had to take them back (a fifth of that thread's drift on the bed of 20 000). Kept
  // where that pays (records_pay): copying them costs more than it saves in a small scene that
  // fits in the caches.
  struct alignas(64) ParticleRecord {
    double number[16];
  };
  std::vector<ParticleRecord> kinematics_;
  bool records_in_use_ = false;  // for this force computation
  bool kinematics_set_ = false;  // by the step's drift, for the particles as they are now
  bool records_pay() const;
  void set_kinematics(long begin, long end);
  std::int64_t next_id_ = 0;
  double reference_energy_ = -1.0;
  std::vector<bool> survivors_;
  // The pair list cut between the threads: thread t takes pairs pair_cut_[t] .. pair_cut_[t + 1]
  // and owns particles owner_cut_[t] .. owner_cut_[t + 1], every i of its pairs among them
  // (cut_pairs; cleared when the list changes). Where the cut lies changes no result.
  std::vector<std::size_t> pair_cut_, owner_cut_;
  void cut_pairs();
  // Each thread's near list: the positions in pairs_ of its pairs (of its part of the cut) that
  // may touch before a particle moves half the near skin, in list order (near_count_ of them); the
  // positions they were taken at; the largest distance a particle then lay from its position at
  // the neighbour build, by part. Taken anew (near_stale_) after a cut, or once a particle has
  // moved half the near skin. While that distance plus half the near skin stays within half the
  // skin, no particle can have moved half the skin either (outer_settled_): the drift's check of
  // the list is skipped.
  std::vector<std::vector<std::uint32_t>> near_pairs_;
  std::vector<long> near_count_, near_close_;  // by part: the pairs in the near list, and those close (in it where in use)
  std::vector<double> near_x_, near_y_, near_z_;
  std::vector<double> near_offset_;
  bool near_stale_ = true, outer_settled_ = false;
  bool near_on_ = false;     // the near lists in use until the next build (cut_pairs decides)
  double near_share_ = -1.0;  // the close pairs' share of the list at the last take (-1: none yet)
  long last_build_step_ = 0;
  long near_takes_ = 0;
  double near_skin() const { return settings_.near_skin_fraction * settings_.skin; }
  bool near_lists_used() const;
  void take_near_pairs(std::size_t thread);
  // Forgets a pair's springs, tangential and (where a model has it) rolling, where its flags say
  // they may be loaded: a pair apart.
  static void forget_springs(Contact& c, PairHistory& h, bool spring);
  // Per part of the cut: its estimated work per step and the seconds it took in the pair loop
  // since the cut, from which the next cut takes the threads' speeds.
  std::vector<double> part_work_, part_seconds_;
  // The particles thread `thread` of `threads` works on in every per-particle loop: those it owns
  // in the pair loop, so that a particle's cache lines stay with one core from loop to loop (what
  // one core wrote the other reads slowly); an even share while no cut is known. [begin, end).
  std::pair<long, long> owned_particles(int thread, int threads) const;
  // A pair's share of one of its particles' sums, added after the pair loop: given to a later
  // thread's particle (a spill), or to one of the thread's own that an earlier thread's pair also
  // touches (deferred, so that the sum keeps the list order).
  struct Spill {
    std::uint32_t particle;
    bool as_i, rolls;
    double force[3], torque[3], rolling[3];
  };
  struct alignas(64) SpillList {  // one cache line or more each: the threads append side by side
    std::vector<Spill> items;
  };
  std::vector<SpillList> spills_, deferrals_;
  std::vector<unsigned char> deferred_;  // particles whose shares wait for an earlier thread's
  std::vector<unsigned char> wake_;  // frozen particles touched by a fast one during this step
  std::vector<unsigned char> crushed_;  // particles to remove at the next build (remove_crushed)
  long crushed_count_ = 0;  // particles removed for being crushed
  Timings timings_;
};

}  // namespace ptdoe::dem
