#include "ptdoe/lattice/lattice_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace ptdoe::lattice {

namespace {
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// A grain's main bar at a contact: the first of its bars there.
std::size_t main_bar(const Contact& c, std::size_t grain) { return c.grain_a == grain ? c.bars_a.front() : c.bars_b.front(); }
}

double hertz_contact_radius(double normal_force, double radius, double shear_modulus, double poisson_ratio) {
  return std::cbrt(3.0 * (1.0 - poisson_ratio) * normal_force * radius / (8.0 * shear_modulus));
}

double hertz_bar_area(double normal_force, double radius, double shear_modulus, double poisson_ratio) {
  const double a = hertz_contact_radius(normal_force, radius, shear_modulus, poisson_ratio);
  return std::numbers::pi * a * a;
}

double cell_wall_force_ratio(double area_ratio) {
  const double kd_over_km = area_ratio / std::numbers::sqrt2;
  return kd_over_km / (1.0 + kd_over_km);
}

std::size_t LatticeModel::add_main_bar(std::size_t grain, std::size_t node) {
  const double area = settings_.area_factor * hertz_bar_area(settings_.reference_load, grains_[grain].radius, settings_.material.shear_modulus,
                                                             settings_.material.poisson_ratio);
  const std::size_t bar = truss_.add_bar(grains_[grain].centre_node, node, settings_.material.youngs_modulus, area);
  return bar;
}

LatticeModel LatticeModel::regular_array(int columns, int rows, double radius, const LatticeSettings& settings) {
  if (columns < 1 || rows < 1 || !(radius > 0.0)) throw std::invalid_argument("a regular array needs at least one grain of positive radius");
  std::vector<Disc> discs;
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) discs.push_back({{(2 * column + 1) * radius, (2 * row + 1) * radius}, radius});
  }
  LatticeModel m = from_discs(discs, 2.0 * radius * columns, settings);
  m.columns_ = columns;
  m.rows_ = rows;
  for (std::size_t g = 0; g < m.grains_.size(); ++g) {
    m.grains_[g].row = static_cast<int>(g) / columns;
    m.grains_[g].column = static_cast<int>(g) % columns;
  }
  return m;
}

namespace {

// What touches what in a packing: pairs of discs touching or overlapping (within 1e-9 of a radius
// of touching: a packing settled by DEM overlaps a little), discs on or into the walls and the
// bottom, and a load node on every disc that no other disc covers from above. `reach` is how far
// the contact node lies from grain a's centre: its radius where the discs just touch, the middle
// of the overlap where they overlap, the boundary's face for a wall or the bottom.
struct Touch {
  std::size_t a, b;
  Boundary boundary;
  Vec2 normal;
  double reach;
};

// The deepest overlap a packing may have, over the smaller radius: a DEM bed's are a few per cent
// at most; deeper ones are not a packing (a table in other units, discs placed by mistake).
constexpr double kMaxPackingOverlap = 0.1;

void check_overlap(double overlap, double radius, const std::string& what) {
  if (overlap > kMaxPackingOverlap * radius) {
    throw std::invalid_argument(fmt::format("{} overlap by {:.3g} of the smaller radius (a packing may overlap {:.2g} at most)", what,
                                            overlap / radius, kMaxPackingOverlap));
  }
}

std::vector<Touch> touches_of(const std::vector<Disc>& discs, double width) {
  std::vector<Touch> touches;
  std::vector<std::size_t> by_x(discs.size());
  for (std::size_t i = 0; i < discs.size(); ++i) by_x[i] = i;
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t p, std::size_t q) { return discs[p].centre.x < discs[q].centre.x; });
  double largest = 0.0;
  for (const auto& d : discs) largest = std::max(largest, d.radius);
  std::vector<char> covered(discs.size(), 0);
  for (std::size_t k = 0; k < by_x.size(); ++k) {
    const std::size_t i = by_x[k];
    const Disc& di = discs[i];
    for (std::size_t l = k + 1; l < by_x.size() && discs[by_x[l]].centre.x - di.centre.x <= (di.radius + largest) * (1.0 + 1e-9); ++l) {
      const std::size_t j = by_x[l];
      const Disc& dj = discs[j];
      // One disc covers another when it lies higher over it (beyond round-off: side by side is not cover).
      if (std::abs(dj.centre.x - di.centre.x) < (di.radius + dj.radius) * (1.0 - 1e-6) && dj.centre.y != di.centre.y) {
        (dj.centre.y > di.centre.y ? covered[i] : covered[j]) = 1;
      }
      const Vec2 gap = dj.centre - di.centre;
      const double separation = length(gap) - di.radius - dj.radius, smaller = std::min(di.radius, dj.radius);
      if (separation <= 1e-9 * smaller) {
        check_overlap(-separation, smaller, fmt::format("discs {} and {}", i, j));
        const std::size_t a = std::min(i, j), b = std::max(i, j);
        const double reach = discs[a].radius + (std::abs(separation) <= 1e-9 * smaller ? 0.0 : 0.5 * separation);
        touches.push_back({a, b, Boundary::none, (a == i ? 1.0 : -1.0) * ((1.0 / length(gap)) * gap), reach});
      }
    }
  }
  for (std::size_t i = 0; i < discs.size(); ++i) {
    const Disc& d = discs[i];
    const double tolerance = 1e-9 * d.radius;
    // On a boundary the node lies on its face (the radius where the disc just touches it).
    auto face = [&](double distance, Boundary boundary, Vec2 normal) {
      if (distance - d.radius > tolerance) return;
      check_overlap(d.radius - distance, d.radius, fmt::format("disc {} and the {}", i, boundary == Boundary::bottom ? "bottom" : "wall"));
      touches.push_back({i, i, boundary, normal, d.radius - distance <= tolerance ? d.radius : distance});
    };
    face(d.centre.x, Boundary::left_wall, {-1.0, 0.0});
    face(width - d.centre.x, Boundary::right_wall, {1.0, 0.0});
    face(d.centre.y, Boundary::bottom, {0.0, -1.0});
    if (!covered[i]) touches.push_back({i, i, Boundary::top, {0.0, 1.0}, d.radius});
  }
  std::sort(touches.begin(), touches.end(), [](const Touch& p, const Touch& q) {
    return p.a != q.a ? p.a < q.a : p.b != q.b ? p.b < q.b : static_cast<int>(p.boundary) < static_cast<int>(q.boundary);
  });
  return touches;
}

}  // namespace

LatticeModel LatticeModel::from_discs(const std::vector<Disc>& discs, double width, const LatticeSettings& settings) {
  LatticeModel m;
  m.settings_ = settings;
  for (const auto& d : discs) m.height_ = std::max(m.height_, d.centre.y + d.radius);
  for (const auto& d : discs) {
    Grain g;
    g.centre = d.centre;
    g.radius = d.radius;
    g.row = g.column = -1;
    g.centre_node = m.truss_.add_node(d.centre);
    m.grains_.push_back(g);
  }
  for (const Touch& t : touches_of(discs, width)) {
    Contact c;
    c.grain_a = t.a;
    c.grain_b = t.b;
    c.boundary = t.boundary;
    c.normal = t.normal;
    c.node = m.truss_.add_node(m.grains_[t.a].centre + t.reach * t.normal);
    m.contacts_.push_back(c);
    m.grains_[t.a].contacts.push_back(m.contacts_.size() - 1);
    if (t.b != t.a) m.grains_[t.b].contacts.push_back(m.contacts_.size() - 1);
  }
  // Each grain's contacts counter-clockwise; main bars (centre to contact node) first, then the
  // diagonals between neighbouring contacts.
  for (std::size_t g = 0; g < m.grains_.size(); ++g) {
    auto& around = m.grains_[g].contacts;
    auto angle = [&](std::size_t c) {
      const Vec2 d = m.truss_.position(m.contacts_[c].node) - m.grains_[g].centre;
      return std::atan2(d.y, d.x);
    };
    std::sort(around.begin(), around.end(), [&](std::size_t p, std::size_t q) { return angle(p) < angle(q); });
    for (const std::size_t c : around) {
      const std::size_t bar = m.add_main_bar(g, m.contacts_[c].node);
      (m.contacts_[c].grain_a == g ? m.contacts_[c].bars_a : m.contacts_[c].bars_b).push_back(bar);
      m.diagonal_of_.push_back({kNone, kNone, kNone});
    }
  }
  for (std::size_t g = 0; g < m.grains_.size(); ++g) {
    const auto& around = m.grains_[g].contacts;
    const std::size_t diagonals = around.size() > 2 ? around.size() : around.size() - (around.size() > 0 ? 1 : 0);
    for (std::size_t k = 0; k < diagonals; ++k) {
      const std::size_t c1 = around[k], c2 = around[(k + 1) % around.size()];
      const std::size_t bar = m.truss_.add_bar(m.contacts_[c1].node, m.contacts_[c2].node, settings.material.youngs_modulus,
                                               settings.diagonal_area_ratio * m.truss_.bars()[main_bar(m.contacts_[c1], g)].area);
      for (const std::size_t c : {c1, c2}) (m.contacts_[c].grain_a == g ? m.contacts_[c].bars_a : m.contacts_[c].bars_b).push_back(bar);
      m.diagonal_of_.push_back({c1, c2, g});
    }
  }
  // Boundary conditions: the bottom contact nodes fixed, the wall nodes held in x (rollers).
  for (const auto& c : m.contacts_) {
    if (c.boundary == Boundary::bottom) {
      m.truss_.prescribe(c.node, 0);
      m.truss_.prescribe(c.node, 1);
    } else if (c.boundary == Boundary::left_wall || c.boundary == Boundary::right_wall) {
      m.truss_.prescribe(c.node, 0);
    }
  }
  m.external_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(2 * m.truss_.nodes()));
  m.displacement_ = m.external_;
  m.truss_.factorise();
  return m;
}

namespace {


// The unit vector from `node` along bar b toward its other end.
Vec2 toward_other_end(const Truss& truss, std::size_t b, std::size_t node) {
  const Vec2 e = truss.direction(b);
  return truss.bars()[b].first == node ? e : -1.0 * e;
}

// The force a grain's bars deliver at a contact node (a bar in tension pulls the node toward its
// other end).
Vec2 delivered_force(const Truss& truss, const std::vector<std::size_t>& bars, std::size_t node) {
  Vec2 f;
  for (const std::size_t b : bars) f = f + truss.bars()[b].force * toward_other_end(truss, b, node);
  return f;
}

}  // namespace

Vec2 LatticeModel::displacement_of(std::size_t node) const {
  return {displacement_(static_cast<Eigen::Index>(2 * node)), displacement_(static_cast<Eigen::Index>(2 * node + 1))};
}

void LatticeModel::evaluate_contacts() {
  for (auto& c : contacts_) {
    if (c.open) {
      // Nothing passes an open contact; its gap is the separation of its two sides along the normal.
      c.normal_force = c.shear_force = 0.0;
      const Vec2 other = c.boundary == Boundary::none ? displacement_of(c.node_b) : c.support_displacement;
      c.gap = dot(other - displacement_of(c.node), c.normal);
      continue;
    }
    const Vec2 f = delivered_force(truss_, c.bars_a, c.node);
    // Along the centre line: a grain that presses on the contact pushes it away from its centre.
    c.normal_force = dot(f, c.normal);
    c.shear_force = dot(f, {-c.normal.y, c.normal.x});
  }
}

// Internal forces in `bars` (their far ends held, as the seed resolves them, Fig 3.4) whose
// resultant at `node` is `change`: T_b = k_b e_b . v with (sum k_b e_b e_b^T) v = change.
static void resolve_at_node(const Truss& truss, const std::vector<std::size_t>& bars, std::size_t node, Vec2 change, std::vector<double>& internal) {
  Eigen::Matrix2d k = Eigen::Matrix2d::Zero();
  for (const std::size_t b : bars) {
    const Vec2 e = toward_other_end(truss, b, node);
    const double kb = truss.axial_stiffness(b);
    k(0, 0) += kb * e.x * e.x;
    k(0, 1) += kb * e.x * e.y;
    k(1, 1) += kb * e.y * e.y;
  }
  k(1, 0) = k(0, 1);
  const Eigen::Vector2d v = k.ldlt().solve(Eigen::Vector2d(change.x, change.y));
  for (const std::size_t b : bars) {
    const Vec2 e = toward_other_end(truss, b, node);
    internal[b] += truss.axial_stiffness(b) * (e.x * v(0) + e.y * v(1));
  }
}

// A force this small a part of the load is round-off of the solve.
static constexpr double kRoundOffOfLoad = 1e-12;

// Whether a contact's shear exceeds mu N by round-off of the load at most (one that carries next to
// nothing, beside one that opened, say: its ratio is a ratio of round-off errors).
static bool shear_excess_is_round_off(const Contact& c, double mu, double reference_load) {
  return std::abs(c.shear_force) - mu * c.normal_force <= kRoundOffOfLoad * reference_load;
}

// The grain-grain contact with the largest ratio above mu: its excess shear (sr - mu) N (eq. 3.9)
// taken off as internal forces in both grains' bars there, and the lattice solved for them at the
// same factorisation. False when no ratio exceeds mu.
bool LatticeModel::redistribute_worst(StageReport& report) {
  const double mu = settings_.material.friction;
  std::size_t worst = kNone;
  double worst_ratio = mu * (1.0 + settings_.ratio_tolerance);
  // A contact whose excess shear is round-off of the load is left alone: no redistribution can
  // bring a ratio of round-off errors down.
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    if (contacts_[i].boundary != Boundary::none || unresolved_[i]) continue;
    if (shear_excess_is_round_off(contacts_[i], mu, settings_.reference_load)) continue;
    if (contacts_[i].ratio() > worst_ratio) {
      worst_ratio = contacts_[i].ratio();
      worst = i;
    }
  }
  if (worst == kNone) return false;
  const Contact& c = contacts_[worst];
  const double excess = (c.ratio() - mu) * c.normal_force;
  const Vec2 tangent{-c.normal.y, c.normal.x};
  const Vec2 change = (c.shear_force > 0.0 ? -excess : excess) * tangent;  // grain a's delivered force, less the excess
  std::vector<double> internal(truss_.bars().size(), 0.0);
  resolve_at_node(truss_, c.bars_a, c.node, change, internal);
  resolve_at_node(truss_, c.bars_b, c.node, -1.0 * change, internal);
  apply(truss_.solve(truss_.internal_force_loads(internal), Eigen::VectorXd::Zero(external_.size())));
  for (std::size_t b = 0; b < internal.size(); ++b) {
    if (internal[b] == 0.0) continue;
    truss_.bar(b).force += internal[b];
    truss_.bar(b).internal_force += internal[b];
  }
  ++report.passes;
  evaluate_contacts();
  // Where a pass takes (nearly) nothing off the excess, or the excess keeps coming back, the grains'
  // statics fix the contact's force (a grain left with two load-bearing contacts passes its load
  // along their chord, say): friction cannot hold it, the grain would slide or roll, and the
  // small-strain lattice cannot follow. The contact is left for the rest of the stage and reported.
  if (std::abs(c.shear_force) - mu * c.normal_force > (1.0 - settings_.min_redistribution_progress) * excess ||
      ++passes_at_[worst] >= settings_.max_passes_per_contact) {
    unresolved_[worst] = 1;
  }
  return true;
}

void LatticeModel::update_areas() {
  const Material& mat = settings_.material;
  const double floor = settings_.area_floor_fraction * settings_.reference_load;
  for (auto& c : contacts_) {
    c.area = settings_.area_factor * hertz_bar_area(std::max(c.normal_force, floor), grains_[c.grain_a].radius, mat.shear_modulus, mat.poisson_ratio);
    truss_.bar(c.bars_a.front()).area = c.area;
    if (c.boundary == Boundary::none) truss_.bar(c.bars_b.front()).area = c.area;
  }
  // A diagonal takes its fraction of the larger main bar at its ends (the vertical, load-carrying
  // one in the seed's array: its ratio is to the vertical bars' area, section 4.2.4).
  for (std::size_t b = 0; b < truss_.bars().size(); ++b) {
    const auto [c1, c2, grain] = diagonal_of_[b];
    if (c1 == kNone) continue;
    truss_.bar(b).area = settings_.diagonal_area_ratio *
                         std::max(truss_.bars()[main_bar(contacts_[c1], grain)].area, truss_.bars()[main_bar(contacts_[c2], grain)].area);
  }
}

StageReport LatticeModel::stage(const Eigen::VectorXd& prescribed_increment, double shear_strain) {
  StageReport report;
  report.shear_strain = shear_strain;
  // The load increment: what the current bar forces leave unbalanced of the external loads (zero
  // but for the geometry's update and round-off after the first stage).
  solve_unbalanced(prescribed_increment);
  evaluate_contacts();
  unresolved_.assign(contacts_.size(), 0);
  passes_at_.assign(contacts_.size(), 0);
  // Open contacts that the increment made overlap close first; then, until nothing changes, the
  // most tensile contact opens or the worst excess shear is redistributed. Within a stage contacts
  // only close and then only open, so the stage ends (an opened contact that the redistribution
  // makes overlap again closes at the next stage's start: at most an increment's overlap, reported).
  if (settings_.contacts_open) {
    while (report.contact_changes < settings_.max_contact_changes && change_worst_contact(false, report)) {
    }
  }
  for (;;) {
    for (;;) {
      if (settings_.contacts_open && report.contact_changes < settings_.max_contact_changes && change_worst_contact(true, report)) continue;
      if (report.passes < settings_.max_redistribution_passes && redistribute_worst(report)) continue;
      break;
    }
    // The next stage's areas from this one's forces (the forces themselves stay as solved), and the
    // truss factorised at them. Where that finds a mechanism, contacts are held closed until it
    // holds; what closing them left unbalanced is solved, and the stage goes on from there (held
    // contacts never open again, so this ends).
    if (settings_.update_areas) update_areas();
    if (!factorise_holding(report)) break;
    solve_unbalanced(Eigen::VectorXd::Zero(external_.size()));
    evaluate_contacts();
  }
  report.converged = report.passes < settings_.max_redistribution_passes && report.contact_changes < settings_.max_contact_changes;
  evaluate_contacts();
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    const Contact& c = contacts_[i];
    if (unresolved_[i] && c.ratio() > settings_.material.friction * (1.0 + settings_.ratio_tolerance)) {
      ++report.unresolved_contacts;
      report.max_unresolved_ratio = std::max(report.max_unresolved_ratio, c.ratio());
      continue;
    }
    // A contact whose shear exceeds mu N by round-off counts at mu, as the redistribution leaves it.
    const double mu = settings_.material.friction;
    const bool round_off = shear_excess_is_round_off(c, mu, settings_.reference_load);
    if (c.vertical_plane()) report.max_vertical_ratio = std::max(report.max_vertical_ratio, round_off ? std::min(c.ratio(), mu) : c.ratio());
    if (c.boundary != Boundary::top && !c.open && c.normal_force < 0.0) ++report.tensile_contacts;
    if (c.open) {
      ++report.open_contacts;
      report.max_overlap = std::max(report.max_overlap, -c.gap / grains_[c.grain_a].radius);
    }
  }
  // Equilibrium on the updated geometry: the imbalance at the free degrees of freedom.
  const Eigen::VectorXd residual = external_ + truss_.bar_forces_on_nodes();
  double worst = 0.0, scale = std::max(external_.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
  for (std::size_t n = 0; n < truss_.nodes(); ++n) {
    for (int d = 0; d < 2; ++d) {
      if (!truss_.prescribed(n, d)) worst = std::max(worst, std::abs(residual(static_cast<Eigen::Index>(2 * n + static_cast<std::size_t>(d)))));
    }
  }
  report.equilibrium_residual = worst / scale;
  report.pivot_ratio = truss_.pivot_ratio();
  shear_strain_ = shear_strain;
  return report;
}

StageReport LatticeModel::load(double load_per_node) {
  for (const auto& c : contacts_) {
    if (c.boundary == Boundary::top) external_(static_cast<Eigen::Index>(2 * c.node + 1)) = -load_per_node;
  }
  return stage(Eigen::VectorXd::Zero(external_.size()), shear_strain_);
}

StageReport LatticeModel::shear(double d_gamma) {
  Eigen::VectorXd prescribed = Eigen::VectorXd::Zero(external_.size());
  for (const auto& c : contacts_) {
    if (c.boundary != Boundary::left_wall && c.boundary != Boundary::right_wall) continue;
    // The triangular distribution: each wall node (at its grain's equator) moved by d_gamma times its
    // height above the bottom, as built, so that the increments add up to gamma times it.
    const double height = grains_[c.grain_a].centre.y;
    prescribed(static_cast<Eigen::Index>(2 * c.node)) = d_gamma * height;  // read only while the contact is closed
  }
  for (auto& c : contacts_) {
    if (c.boundary == Boundary::left_wall || c.boundary == Boundary::right_wall) c.support_displacement.x += d_gamma * grains_[c.grain_a].centre.y;
  }
  return stage(prescribed, shear_strain_ + d_gamma);
}

std::vector<int> LatticeModel::slipped_vertical_planes(double fraction) const {
  std::vector<int> planes;
  const double mu = settings_.material.friction;
  for (int column = 0; column + 1 < columns_; ++column) {
    bool all = true;
    for (const auto& c : contacts_) {
      if (!c.vertical_plane() || grains_[c.grain_a].column != column) continue;
      all = all && c.ratio() >= fraction * mu;
    }
    if (all) planes.push_back(column);
  }
  return planes;
}

double LatticeModel::wall_stress_ratio() const {
  double wall = 0.0, bottom = 0.0;
  int walls = 0, bottoms = 0;
  for (const auto& c : contacts_) {
    const double stress = c.area > 0.0 ? c.normal_force / c.area : 0.0;
    if (c.boundary == Boundary::left_wall || c.boundary == Boundary::right_wall) wall += stress, ++walls;
    if (c.boundary == Boundary::bottom) bottom += stress, ++bottoms;
  }
  return walls > 0 && bottoms > 0 && bottom != 0.0 ? (wall / walls) / (bottom / bottoms) : 0.0;
}

// What the current bar forces leave unbalanced of the external loads, solved with the prescribed
// increments at the last factorisation, and applied.
void LatticeModel::solve_unbalanced(const Eigen::VectorXd& prescribed_increment) {
  apply(truss_.solve(external_ + truss_.bar_forces_on_nodes(), prescribed_increment));
}

void LatticeModel::apply(const Eigen::VectorXd& du) {
  truss_.add_elastic_forces(du);
  displacement_ += du;
}

bool LatticeModel::factorise_holding(StageReport& report) {
  bool held = false;
  for (;;) {
    try {
      truss_.factorise();
      return held;
    } catch (const Mechanism& mechanism) {
      const std::size_t nearest = open_contact_near(mechanism.node());
      if (nearest == kNone) throw;
      close_contact(nearest);  // its gap taken up, as at a stage's start
      contacts_[nearest].held_in_tension = true;
      ++report.contact_changes;
      ++report.held_at_stage_end;
      held = true;
    }
  }
}

std::size_t LatticeModel::open_contact_near(std::size_t node) const {
  const std::size_t start = grain_of_node(node);
  if (start == kNone) return kNone;
  // Breadth first over the grains by their contacts (open ones too: they still name both grains),
  // three rings out at most; in the first ring that has an open contact, the one with the smallest gap.
  std::vector<char> seen(grains_.size(), 0);
  std::vector<std::size_t> ring{start};
  seen[start] = 1;
  for (int depth = 0; depth < 4 && !ring.empty(); ++depth) {
    std::size_t best = kNone;
    std::vector<std::size_t> next;
    for (const std::size_t g : ring) {
      for (const std::size_t i : grains_[g].contacts) {
        const Contact& c = contacts_[i];
        if (c.open && (best == kNone || c.gap < contacts_[best].gap)) best = i;
        const std::size_t other = c.grain_a == g ? c.grain_b : c.grain_a;
        if (c.boundary == Boundary::none && !seen[other]) seen[other] = 1, next.push_back(other);
      }
    }
    if (best != kNone) return best;
    ring = std::move(next);
  }
  return kNone;
}

// The closed contact in the most tension beyond the tolerance opens (`opening`), or the open one
// that overlaps most closes; either is re-solved at once. False when none is left to change.
bool LatticeModel::change_worst_contact(bool opening, StageReport& report) {
  std::size_t worst = kNone;
  double most = opening ? settings_.opening_tolerance * settings_.reference_load : 0.0;
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    const Contact& c = contacts_[i];
    if (c.boundary == Boundary::top || c.open != !opening || (opening && c.held_in_tension)) continue;
    // An overlap counts beyond round-off of the displacements (1e-12 of the grain).
    const double measure = opening ? -c.normal_force : -c.gap - 1e-12 * grains_[c.grain_a].radius;
    if (measure > most) most = measure, worst = i;
  }
  if (worst == kNone) return false;
  if (opening) open_contact(worst);
  else close_contact(worst);
  ++report.contact_changes;
  try {
    truss_.factorise();
  } catch (const Mechanism&) {
    // Parting this contact would leave a grain free to move (a grain held only there, or at two
    // contacts in line): the small-strain lattice cannot follow a grain that falls away, so the
    // contact stays closed, in tension, and is reported.
    if (!opening) throw;
    join_sides(worst);
    contacts_[worst].held_in_tension = true;
    truss_.factorise();
    return true;
  }
  // What the change left unbalanced at the free nodes, solved at the new stiffness.
  solve_unbalanced(Eigen::VectorXd::Zero(external_.size()));
  evaluate_contacts();
  return true;
}

void LatticeModel::open_contact(std::size_t i) {
  Contact& c = contacts_[i];
  if (c.boundary == Boundary::none) {
    if (c.node_b == kNone) {
      c.node_b = truss_.add_node(truss_.position(c.node));
      external_.conservativeResize(static_cast<Eigen::Index>(2 * truss_.nodes()));
      displacement_.conservativeResize(external_.size());
      external_.tail(2).setZero();
    } else {
      truss_.release(c.node_b, 0);
      truss_.release(c.node_b, 1);
    }
    displacement_.segment(static_cast<Eigen::Index>(2 * c.node_b), 2) = displacement_.segment(static_cast<Eigen::Index>(2 * c.node), 2);
    for (const std::size_t b : c.bars_b) truss_.reattach(b, c.node, c.node_b);
  } else {
    truss_.release(c.node, 0);
    if (c.boundary == Boundary::bottom) truss_.release(c.node, 1);
  }
  c.open = true;
  c.gap = 0.0;
}

// The two sides joined again where grain a's side is (a boundary's node moved onto its support):
// the bars of the side that moves change their forces by that move, so that the overlap is taken up.
void LatticeModel::close_contact(std::size_t i) {
  Contact& c = contacts_[i];
  Eigen::VectorXd move = Eigen::VectorXd::Zero(external_.size());
  if (c.boundary == Boundary::none) {
    move.segment(static_cast<Eigen::Index>(2 * c.node_b), 2) =
        displacement_.segment(static_cast<Eigen::Index>(2 * c.node), 2) - displacement_.segment(static_cast<Eigen::Index>(2 * c.node_b), 2);
  } else {
    const Vec2 onto = c.support_displacement - displacement_of(c.node);
    move(static_cast<Eigen::Index>(2 * c.node)) = onto.x;
    if (c.boundary == Boundary::bottom) move(static_cast<Eigen::Index>(2 * c.node + 1)) = onto.y;
  }
  apply(move);
  join_sides(i);
}

// The contact's two sides made one node again (a boundary's node held again), with no move: after
// close_contact's move, or to take back an opening before anything was solved on it.
void LatticeModel::join_sides(std::size_t i) {
  Contact& c = contacts_[i];
  if (c.boundary == Boundary::none) {
    for (const std::size_t b : c.bars_b) truss_.reattach(b, c.node_b, c.node);
    // The spare node keeps no bar; held, it stays out of the stiffness until the contact opens again.
    truss_.prescribe(c.node_b, 0);
    truss_.prescribe(c.node_b, 1);
  } else {
    truss_.prescribe(c.node, 0);
    if (c.boundary == Boundary::bottom) truss_.prescribe(c.node, 1);
  }
  c.open = false;
  c.gap = 0.0;
}

std::size_t LatticeModel::grain_of_node(std::size_t node) const {
  for (std::size_t g = 0; g < grains_.size(); ++g) {
    if (grains_[g].centre_node == node) return g;
  }
  for (const auto& c : contacts_) {
    if (c.node == node) return c.grain_a;
    if (c.node_b == node) return c.grain_b;
  }
  return kNone;
}

LatticeModel LatticeModel::from_packing(std::vector<Disc> discs, double width, const LatticeSettings& settings,
                                        std::vector<std::size_t>& removed) {
  std::vector<std::size_t> original(discs.size());
  for (std::size_t i = 0; i < discs.size(); ++i) original[i] = i;
  auto drop = [&](const std::vector<char>& out) {
    std::vector<Disc> kept;
    std::vector<std::size_t> kept_index;
    for (std::size_t i = 0; i < discs.size(); ++i) {
      if (out[i]) removed.push_back(original[i]);
      else kept.push_back(discs[i]), kept_index.push_back(original[i]);
    }
    discs = std::move(kept);
    original = std::move(kept_index);
  };
  // Fewer than two supports (grain contacts, walls, the bottom; a load node is none), until none is left.
  for (bool again = true; again;) {
    std::vector<int> supports(discs.size(), 0);
    for (const Touch& t : touches_of(discs, width)) {
      if (t.boundary == Boundary::top) continue;
      ++supports[t.a];
      if (t.b != t.a) ++supports[t.b];
    }
    std::vector<char> out(discs.size(), 0);
    again = false;
    for (std::size_t i = 0; i < discs.size(); ++i) again = again || (out[i] = supports[i] < 2) != 0;
    if (again) drop(out);
  }
  for (int attempt = 0; attempt < 10000; ++attempt) {
    try {
      return from_discs(discs, width, settings);
    } catch (const Mechanism& mechanism) {
      // The grain the free node belongs to goes, and the lattice is built again without it. The
      // nodes are numbered as from_discs adds them: the centres in disc order, then one node a touch.
      const std::size_t node = mechanism.node();
      const std::vector<Touch> touches = touches_of(discs, width);
      const std::size_t grain = node < discs.size() ? node : node - discs.size() < touches.size() ? touches[node - discs.size()].a : kNone;
      std::vector<char> out(discs.size(), 0);
      if (grain == kNone || grain >= discs.size()) throw;
      out[grain] = 1;
      drop(out);
      if (discs.empty()) throw std::runtime_error("no grain of the packing can carry load");
    }
  }
  throw std::runtime_error("the packing kept finding loose grains (10 000 removed)");
}

}  // namespace ptdoe::lattice
