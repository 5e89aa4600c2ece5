#pragma once
// A plane pin-jointed truss solved by the direct stiffness method (seed 001, eq. 3.3 and 3.13-3.17):
// bars of axial stiffness E A / L between nodes with two degrees of freedom each; some degrees of
// freedom prescribed (displacement control), the rest loaded (load control). The free block of
// the stiffness matrix is factorised by a sparse LDL^T (Eigen's SimplicialLDLT), its pattern
// analysed once: a later factorisation (new areas, new geometry) reuses the ordering, and further
// right-hand sides at the same stiffness (the redistribution loop) reuse the factorisation.
//
// Sign conventions: axial forces are positive in tension. A bar may carry an internal force T (the
// seed's element load term, eq. 3.13): its axial force is then E A / L times its elongation plus T,
// and T enters the nodal equilibrium as the pair of nodal loads +T e at its first node and -T e at
// its second (e the unit vector from the first to the second).

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Sparse>

namespace ptdoe::lattice {

struct Vec2 {
  double x = 0.0, y = 0.0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double length(Vec2 a);

struct Bar {
  std::size_t first = 0, second = 0;
  double modulus = 0.0, area = 0.0;
  double force = 0.0;           // axial force (tension positive), accumulated over the solves
  double internal_force = 0.0;  // the part of `force` applied as an internal force (not elastic)
};

// Thrown where the stiffness cannot be factorised: the structure is a mechanism (a node or a group
// of nodes free to move without straining a bar). The message names the first such degree of freedom.
class Mechanism : public std::runtime_error {
 public:
  Mechanism(const std::string& what, std::size_t node) : std::runtime_error(what), node_(node) {}
  std::size_t node() const { return node_; }

 private:
  std::size_t node_;
};

class Truss {
 public:
  std::size_t add_node(Vec2 position);
  std::size_t add_bar(std::size_t first, std::size_t second, double modulus, double area);
  // Prescribes a degree of freedom (0 x, 1 y) of a node; its displacement is given per solve.
  void prescribe(std::size_t node, int dof);
  // Frees a prescribed degree of freedom again (a contact with a wall that opens).
  void release(std::size_t node, int dof);
  // Moves bar b's end at node `from` to node `to` (a contact node split between two grains, or
  // joined again). Its force is kept.
  void reattach(std::size_t b, std::size_t from, std::size_t to);

  std::size_t nodes() const { return position_.size(); }
  const std::vector<Bar>& bars() const { return bars_; }
  Bar& bar(std::size_t b) { return bars_[b]; }
  Vec2 position(std::size_t node) const { return position_[node]; }
  // The unit vector from a bar's first node to its second, and its length, on the current geometry.
  Vec2 direction(std::size_t b) const;
  double bar_length(std::size_t b) const;
  double axial_stiffness(std::size_t b) const { return bars_[b].modulus * bars_[b].area / bar_length(b); }
  bool prescribed(std::size_t node, int dof) const { return fixed_[2 * node + static_cast<std::size_t>(dof)] != 0; }

  // Assembles and factorises the free block of the stiffness at the current areas and geometry
  // (the pattern is analysed on the first call, and again after the structure changed: a node or a
  // bar added, a bar reattached, a degree of freedom prescribed or released). Throws Mechanism
  // where a pivot vanishes.
  void factorise();
  // The displacement increment (2 per node) for nodal load increments `loads` (2 per node; read at
  // free degrees of freedom) and prescribed displacement increments `prescribed` (read at
  // prescribed ones), at the last factorisation. Does not change the truss.
  Eigen::VectorXd solve(const Eigen::VectorXd& loads, const Eigen::VectorXd& prescribed) const;
  // Adds the bars' elastic force increments for displacement increment `du` to their forces.
  void add_elastic_forces(const Eigen::VectorXd& du);
  // Nodal loads equivalent to internal force increments `internal` (one per bar, tension positive).
  Eigen::VectorXd internal_force_loads(const std::vector<double>& internal) const;
  // The forces the bars exert on the nodes (2 per node) at their current axial forces.
  Eigen::VectorXd bar_forces_on_nodes() const;

  // The ratio of the largest to the smallest pivot of the last factorisation: a cheap lower bound
  // on the condition number of the free stiffness, reported per stage.
  double pivot_ratio() const { return pivot_ratio_; }

  std::size_t free_dofs() const { return free_count_; }
  // The 2-norm condition number of the free stiffness at the last factorisation, estimated by
  // power iterations: the largest eigenvalue from products with the matrix, the smallest from
  // solves with its factorisation (`iterations` of each, from a fixed start, so it is reproducible).
  // Unlike the pivot ratio it sees a soft mode that spreads over many unknowns.
  double condition_estimate(int iterations = 60) const;

 private:
  void number_dofs();

  std::vector<Vec2> position_;
  std::vector<Bar> bars_;
  std::vector<char> fixed_;       // per degree of freedom: prescribed
  std::vector<long> free_index_;  // per degree of freedom: index among the free ones, or -1 - index among the prescribed
  std::size_t free_count_ = 0, prescribed_count_ = 0;
  Eigen::SparseMatrix<double> coupling_;  // free rows, prescribed columns
  Eigen::SparseMatrix<double> stiffness_;  // the free block, as last factorised
  // Held by pointer: Eigen's solvers cannot be moved, and a model is built and returned by value.
  std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> solver_ = std::make_unique<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>();
  bool analysed_ = false;
  double pivot_ratio_ = 0.0;
};

}  // namespace ptdoe::lattice
