#pragma once
// The lattice (truss) model of a particle packing after seed 001 (Budhu, Ramakrishnan and
// Frantziskonis; its chapters 3 and 4): nodes at the grain centres and at the contact points
// (grain-grain, grain-wall, and the loaded top of each top grain), main bars from each centre to
// its contact nodes with the Hertz contact area (eq. 3.1-3.2) at the contact's normal force, and
// diagonal bars between a grain's neighbouring contact nodes (the Poisson effect) with a fixed
// fraction of the main bars' area. A contact's normal and shear forces are those its grain's bars
// deliver at the contact node, resolved along and across the centre line (eq. 3.4-3.5); where the
// shear stress ratio tau / sigma exceeds the friction coefficient the excess shear (eq. 3.9) is
// redistributed as internal forces in the bars at that node (eq. 3.10-3.13) and the lattice solved
// again with the same factorisation, node by node, until no ratio exceeds it; then the areas and
// the stresses are updated and the next increment applied (the flow chart, Fig 3.6).
//
// Contacts that open: a contact (with a grain, a wall or the bottom) never carries tension. Where one
// would, its node is split, grain b's bars moved to a node of their own (a wall's or the bottom's
// node released), and the lattice solved again for what that leaves unbalanced; while it is open it
// carries nothing and its gap is followed, and where the gap closes the two nodes are joined again
// at grain a's position (the bars' forces changed by that last move), so that no overlap is lost.
// A contact whose opening would leave a grain free to move stays closed, in tension, and is reported.
// One contact changes at a time: at a stage's start the most overlapping open ones close, then the
// most tensile open, between passes of the friction redistribution.
//
// Small strain: the nodes are not moved between stages, where the seed's flow chart updates their
// coordinates. At its strains (at most 0.3 %) that turns bars by at most 0.3 %; done without the
// geometric stiffness it amplified a checkerboard of the horizontal contact forces from stage to
// stage (the nodal imbalance grew fivefold a stage from 1e-4 of the load at gamma = 0.0005), so
// it is left out and every stage balances to round-off.

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "ptdoe/lattice/packing.hpp"
#include "ptdoe/lattice/truss.hpp"

namespace ptdoe::lattice {

// Hertz's contact radius of eq. 3.2 as the issue and the seed write it, a = (3 (1 - nu) N R / (8 G))^(1/3),
// and the bar area pi a^2 (eq. 3.1). For seed 001's case (4.5 N, 1-inch quartz spheres, nu 0.25,
// G 2758 MPa) this gives 0.1615 mm2; the seed prints 0.132297 mm2, which its formula does not give.
double hertz_contact_radius(double normal_force, double radius, double shear_modulus, double poisson_ratio);
double hertz_bar_area(double normal_force, double radius, double shear_modulus, double poisson_ratio);

// The force ratio a single grain passes to rigid vertical walls under a vertical load P (seed 001,
// Fig 3.2b-c: four main bars of equal area, four diagonals of `area_ratio` times it): by the
// symmetry of the cell the horizontal main bars carry nothing and each wall takes
// H = k_d / (k_m + k_d) P with k_d / k_m = area_ratio / sqrt 2. The wall and the vertical contact
// stresses are H / A(H) and P / A(P) with Hertz areas, so K0 = (H / P)^(1/3).
double cell_wall_force_ratio(double area_ratio);

enum class Boundary { none, left_wall, right_wall, bottom, top };

struct Grain {
  Vec2 centre;
  double radius = 0.0;
  int row = 0, column = 0;  // in a regular array; -1 otherwise
  std::size_t centre_node = 0;
  std::vector<std::size_t> contacts;  // indices into LatticeModel::contacts(), counter-clockwise
};

struct Contact {
  std::size_t node = 0;
  std::size_t grain_a = 0;
  std::size_t grain_b = 0;  // == grain_a for a boundary contact
  Boundary boundary = Boundary::none;
  Vec2 normal;                         // unit, from grain a's centre toward the contact (toward b)
  std::vector<std::size_t> bars_a, bars_b;  // each grain's bars meeting at the node (main bar first)
  double normal_force = 0.0;  // compression positive, as grain a delivers it
  double shear_force = 0.0;   // along the normal turned +90 degrees
  double area = 0.0;          // the Hertz contact area at the last area update
  bool open = false;          // parted: it carries nothing (grain b's bars meet at node_b, a boundary's node is free)
  std::size_t node_b = static_cast<std::size_t>(-1);  // grain b's own node while open (made at the first opening)
  double gap = 0.0;           // while open: the separation along the normal (m)
  Vec2 support_displacement;  // a boundary contact: its wall's (the bottom's) displacement so far
  bool held_in_tension = false;  // opening it would free a grain (a mechanism): it stays closed
  bool vertical_plane() const { return boundary == Boundary::none && std::abs(normal.x) > std::abs(normal.y); }
  double ratio() const { return normal_force > 0.0 ? std::abs(shear_force) / normal_force : 0.0; }
};

struct Material {
  double youngs_modulus = 6895e6;
  double poisson_ratio = 0.25;
  double shear_modulus = 2758e6;
  double friction = 0.5;
};

struct LatticeSettings {
  Material material;
  double diagonal_area_ratio = 0.1;
  double area_factor = 1.0;        // scales every Hertz area (the seed's printed 0.1323 mm2 is 0.819 of eq. 3.2's)
  double reference_load = 4.5;     // N: the load whose Hertz area the bars start with; the floor's scale
  double area_floor_fraction = 1e-3;  // a contact below this fraction of the reference load keeps its area
  int max_redistribution_passes = 2000;  // per stage
  double ratio_tolerance = 1e-9;   // redistribution stops when no ratio exceeds mu (1 + this)
  bool update_areas = true;        // the main bars' areas from the stage's contact forces (its step 2)
  bool contacts_open = true;       // a contact in tension opens; false keeps every contact (the seed's lattice)
  double opening_tolerance = 1e-9;  // a contact opens beyond this fraction of the reference load in tension
  int max_contact_changes = 10000;  // openings and closings per stage
  double min_redistribution_progress = 0.01;  // a pass taking less of a contact's excess leaves it unresolved
  int max_passes_per_contact = 500;  // redistributions at one contact in a stage before it is left unresolved
};

// What one stage's redistribution did.
struct StageReport {
  double shear_strain = 0.0;
  int passes = 0;
  bool converged = true;
  double pivot_ratio = 0.0;
  double equilibrium_residual = 0.0;  // the largest nodal force imbalance, over the largest load
  double max_vertical_ratio = 0.0;    // the largest tau / sigma on vertical planes (unresolved contacts apart)
  int unresolved_contacts = 0;        // contacts above mu that no redistribution could bring down (grains friction cannot hold)
  double max_unresolved_ratio = 0.0;  // the largest tau / sigma among them
  int tensile_contacts = 0;           // closed contacts (walls and the bottom included) whose normal force pulls
  int contact_changes = 0;            // contacts opened or closed
  int open_contacts = 0;              // open at the end of the stage (boundaries included)
  double max_overlap = 0.0;           // the largest overlap of an open contact at the end, over its grain's radius
  int held_at_stage_end = 0;          // open contacts closed and held at the end, where the new areas found a mechanism
};

class LatticeModel {
 public:
  // A regular square array of `columns` x `rows` equal grains of `radius` between a fixed bottom
  // and two frictionless vertical walls, each top grain with a load node at its top.
  static LatticeModel regular_array(int columns, int rows, double radius, const LatticeSettings& settings);
  // Any packing of discs between walls at x = 0 and x = width on a bottom at y = 0 (touching within
  // 1e-9 of a radius): a load node on every disc no other disc covers from above. Throws Mechanism
  // (naming a node) where a grain is not held by its contacts.
  static LatticeModel from_discs(const std::vector<Disc>& discs, double width, const LatticeSettings& settings);
  // The same, first taking out the grains that cannot carry load (rattlers): those with fewer than
  // two contacts, again as their neighbours lose theirs, then any the factorisation finds free to
  // move (a mechanism: two contacts in line, say). `removed` lists them (indices into `discs`).
  static LatticeModel from_packing(std::vector<Disc> discs, double width, const LatticeSettings& settings, std::vector<std::size_t>& removed);
  // The grain a node belongs to (its centre, or the first grain at its contact, or grain b at an
  // open contact's second node).
  std::size_t grain_of_node(std::size_t node) const;

  const std::vector<Grain>& grains() const { return grains_; }
  const std::vector<Contact>& contacts() const { return contacts_; }
  const Truss& truss() const { return truss_; }
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  double height() const { return height_; }

  // Stage 0: the top load `load_per_node` on each top node (downward), the walls held at x = 0.
  StageReport load(double load_per_node);
  // A simple-shear increment: the wall nodes moved by d_gamma times their height above the bottom
  // (the seed's triangular distribution), the load kept.
  StageReport shear(double d_gamma);

  // Contacts at or above `fraction` of the friction coefficient on vertical planes: the
  // interfaces between columns c and c + 1 (c = 0 .. columns - 2) whose every contact is there.
  std::vector<int> slipped_vertical_planes(double fraction = 0.99) const;
  double wall_stress_ratio() const;  // mean wall contact stress over mean bottom contact stress (K0)

 private:
  StageReport stage(const Eigen::VectorXd& prescribed_increment, double shear_strain);
  void evaluate_contacts();
  bool redistribute_worst(StageReport& report);
  bool change_worst_contact(bool opening, StageReport& report);
  // Factorises the truss at its current areas. Where it is a mechanism (contacts opened during the
  // stage left a group of grains nearly free, and the stage's new areas made it exact), the open
  // contact nearest the free node closes again and is held, in tension if need be, as at an opening
  // that would free a grain, until the truss holds. True when it closed any; throws Mechanism when
  // no open contact lies within three grains of the free node.
  bool factorise_holding(StageReport& report);
  std::size_t open_contact_near(std::size_t node) const;
  void open_contact(std::size_t i);
  void close_contact(std::size_t i);
  void join_sides(std::size_t i);
  void apply(const Eigen::VectorXd& du);
  void solve_unbalanced(const Eigen::VectorXd& prescribed_increment);
  Vec2 displacement_of(std::size_t node) const;
  void update_areas();
  std::size_t add_main_bar(std::size_t grain, std::size_t node);

  LatticeSettings settings_;
  Truss truss_;
  std::vector<Grain> grains_;
  std::vector<Contact> contacts_;
  std::vector<std::array<std::size_t, 3>> diagonal_of_;  // per bar: a diagonal's two contacts and its grain; npos for main bars
  Eigen::VectorXd external_;  // the external loads (2 per node)
  Eigen::VectorXd displacement_;  // every node's displacement so far (2 per node)
  std::vector<char> unresolved_;   // per contact, this stage: redistribution makes no headway there
  std::vector<int> passes_at_;     // per contact, this stage: redistributions there
  int columns_ = 0, rows_ = 0;
  double height_ = 0.0, shear_strain_ = 0.0;
};

}  // namespace ptdoe::lattice
