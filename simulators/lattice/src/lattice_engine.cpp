// The engine `lattice.shear`: seed 001's lattice model of a regular array of spheres, or of a
// random polydisperse packing between the walls (deposited disc by disc, or settled by the DEM
// engine: the seed's next step), loaded vertically and then sheared (simple shear) or held between
// rigid walls (confined compression, the K0 test of its section 4.2.4), with the responses a study
// of it needs.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>

#include <fmt/format.h>

#include "ptdoe/lattice/lattice_model.hpp"
#include "ptdoe/lattice/packing.hpp"
#include "ptdoe/sim/simulator.hpp"

namespace ptdoe::lattice {
namespace {

using sim::Dimension;

constexpr double kQuartzDensity = 2650.0;  // [kg/m3], grains.density's default

LatticeSettings settings_of(const sim::ParameterSet& p) {
  LatticeSettings s;
  s.material.youngs_modulus = p.number("material.youngs_modulus");
  s.material.poisson_ratio = p.number("material.poisson_ratio");
  s.material.shear_modulus = s.material.youngs_modulus / (2.0 * (1.0 + s.material.poisson_ratio));
  s.material.friction = p.number("friction");
  s.diagonal_area_ratio = p.number("diagonal_area_ratio");
  s.area_factor = p.number("area_factor");
  s.reference_load = p.number("load_per_node");
  s.max_redistribution_passes = static_cast<int>(p.integer("max_redistribution_passes"));
  s.contacts_open = p.flag("contacts_open");
  return s;
}

void check_parameters(const sim::ParameterSet& p) {
  const double start = p.number("shear.initial_strain"), step = p.number("shear.strain_step"), end = p.number("shear.max_strain");
  if (!(end >= start)) {
    throw sim::InvalidParameters(fmt::format("shear.max_strain = {:.6g} lies below shear.initial_strain = {:.6g}", end, start));
  }
  const double grains = static_cast<double>(p.integer("grains.columns")) * static_cast<double>(p.integer("grains.rows"));
  if (p.text("grains.packing") == "settled" && grains > 5000) {
    throw sim::InvalidParameters(fmt::format("a settled packing of grains.columns x grains.rows = {:.0f} discs: over the 5 000 its DEM "
                                             "settling takes in reasonable time (256 discs take 10-45 s a trial, 2 025 about 100 s, 4 900 about 8 min)",
                                             grains));
  }
  // The settling's keys mean nothing to the other packings: set there, they would be ignored in silence.
  if (p.text("grains.packing") != "settled") {
    if (p.number("grains.compaction") != 1.0) {
      throw sim::InvalidParameters(fmt::format("grains.compaction = {:.6g} is for packing: settled (the DEM bed's second settling); this packing "
                                               "is {}", p.number("grains.compaction"), p.text("grains.packing")));
    }
    if (p.number("grains.density") != kQuartzDensity) {
      throw sim::InvalidParameters(fmt::format("grains.density = {:.6g} kg/m3 is for packing: settled (the DEM bed's weight); this packing is {}",
                                               p.number("grains.density"), p.text("grains.packing")));
    }
  }
  if (p.text("grains.packing") != "regular") {
    // Deposition tests every drop against every disc so far: quadratic in the count.
    if (grains > 20000) {
      throw sim::InvalidParameters(fmt::format("a random packing of grains.columns x grains.rows = {:.0f} discs: over the 20 000 its "
                                               "deposition (quadratic in the count) takes in reasonable time",
                                               grains));
    }
    if (!(p.number("grains.radius_spread") > 0.0)) {
      throw sim::InvalidParameters(fmt::format("a {} packing needs grains.radius_spread > 0: equal discs stack in degenerate three-way touches",
                                               p.text("grains.packing")));
    }
    if (p.integer("grains.columns") < 2) {
      throw sim::InvalidParameters(fmt::format("a {} packing needs grains.columns >= 2 (the box's width in mean diameters)", p.text("grains.packing")));
    }
  }
  if (grains > 1e6) {
    throw sim::InvalidParameters(fmt::format("grains.columns x grains.rows = {:.0f} grains: over the million (about three million nodes, "
                                             "tens of GB to factorise) this engine takes",
                                             grains));
  }
  if ((end - start) / step > 1e5) {
    throw sim::InvalidParameters(fmt::format("shear from {:.6g} to {:.6g} in steps of {:.6g} is over 100 000 stages; take a larger shear.strain_step",
                                             start, end, step));
  }
}

// The contacts as an artifact: x, y of the node, normal and shear force, ratio, plane (1 vertical,
// 0 horizontal, -1 a boundary).
sim::Artifact contact_table(const LatticeModel& m, const std::string& name) {
  sim::Artifact a{name, {m.contacts().size(), 6}, {}, "SI (m, N)", 0.0, {"x", "y", "normal_force", "shear_force", "stress_ratio", "plane"},
                  {"m", "m", "N", "N", "1", "1"}};
  for (const auto& c : m.contacts()) {
    const Vec2 at = m.truss().position(c.node);
    a.values.insert(a.values.end(), {at.x, at.y, c.normal_force, c.shear_force, c.ratio(),
                                     c.boundary != Boundary::none ? -1.0 : c.vertical_plane() ? 1.0 : 0.0});
  }
  return a;
}

// The stress ratio on vertical planes at each such contact (x, y, tau / sigma): the field of the
// seed's contour plots (Fig 4.5), which the report draws for the best and the worst trial.
sim::Artifact vertical_ratio_field(const LatticeModel& m, const std::string& name) {
  sim::Artifact a{name, {0, 3}, {}, "m, m, -", 0.0, {"x", "y", "stress_ratio"}, {"m", "m", "1"}};
  for (const auto& c : m.contacts()) {
    if (!c.vertical_plane()) continue;
    const Vec2 at = m.truss().position(c.node);
    a.values.insert(a.values.end(), {at.x, at.y, c.ratio()});
  }
  a.shape[0] = a.values.size() / 3;
  return a;
}

double sliding_fraction(const LatticeModel& m, double friction) {
  int sliding = 0, all = 0;
  for (const auto& c : m.contacts()) {
    if (c.boundary != Boundary::none) continue;
    ++all;
    sliding += c.ratio() >= 0.99 * friction;
  }
  return all > 0 ? static_cast<double>(sliding) / all : 0.0;
}

// Contacts per grain, walls and the bottom included (each grain contact counted at both grains).
double coordination(const LatticeModel& m) {
  double ends = 0.0;
  for (const auto& c : m.contacts()) {
    if (c.boundary == Boundary::top) continue;
    ends += c.boundary == Boundary::none ? 2.0 : 1.0;
  }
  return m.grains().empty() ? 0.0 : ends / static_cast<double>(m.grains().size());
}

// The packing the lattice was built on: every grain's centre and radius.
sim::Artifact grain_table(const LatticeModel& m, const std::string& name) {
  sim::Artifact a{name, {m.grains().size(), 3}, {}, "SI (m)", 0.0, {"x", "y", "radius"}, {"m", "m", "m"}};
  for (const auto& g : m.grains()) a.values.insert(a.values.end(), {g.centre.x, g.centre.y, g.radius});
  return a;
}

class LatticeSimulator final : public sim::Simulator {
 public:
  sim::TrialOutcome run(const sim::ParameterSet& p, const sim::TrialContext& context) override {
    check_parameters(p);
    const LatticeSettings settings = settings_of(p);
    const auto started = std::chrono::steady_clock::now();
    sim::TrialOutcome out;
    const bool random_packing = p.text("grains.packing") != "regular";  // deposited or settled
    std::size_t removed = 0;
    LatticeModel m = build(p, settings, context, removed, out);
    if (random_packing) {
      out.diagnostics["grains"] = static_cast<double>(m.grains().size());
      out.diagnostics["grains_removed"] = static_cast<double>(removed);
      out.artifacts.push_back(grain_table(m, "grains"));
    }
    out.responses["coordination"] = coordination(m);
    out.diagnostics["nodes"] = static_cast<double>(m.truss().nodes());
    out.diagnostics["bars"] = static_cast<double>(m.truss().bars().size());
    out.diagnostics["free_dofs"] = static_cast<double>(m.truss().free_dofs());
    Totals totals;
    try {
      const StageReport loaded = m.load(p.number("load_per_node"));
      record_stage(loaded, p, settings, m, totals);
      out.responses["load_sliding_fraction"] = sliding_fraction(m, settings.material.friction);
      // In a random packing the load alone brings contacts to the friction coefficient.
      if (loaded.max_vertical_ratio >= settings.material.friction * (1.0 - 1e-9)) out.responses["first_critical_strain"] = 0.0;
      out.diagnostics["condition_after_load"] = m.truss().condition_estimate();
      out.responses["k0"] = m.wall_stress_ratio();
      note_pulling_walls(m, out);
      // Plane strain: K0 = nu / (1 - nu).
      out.responses["poisson_ratio"] = out.responses["k0"] / (1.0 + out.responses["k0"]);
      if (p.text("test") == "simple_shear") shear(p, settings, m, context, totals, random_packing, out);
    } catch (const Mechanism& e) {
      // Contacts that opened left a group of grains nearly free (the check at each opening passed)
      // and a later factorisation, at the stage's new areas, found them free.
      const std::string when = totals.stages > 0 ? fmt::format("in the stage after shear strain {:.6g}", totals.last_strain) : "under the load";
      throw std::runtime_error(fmt::format("the lattice became a mechanism {} ({:.0f} contact change(s) before it): {}{}", when, totals.changes, e.what(),
                                           way_out(settings, p.text("grains.packing"))));
    }
    out.diagnostics["condition_final"] = m.truss().condition_estimate();
    out.diagnostics["stages"] = totals.stages;
    out.diagnostics["redistribution_passes"] = totals.passes;
    out.diagnostics["redistribution_passes_max_stage"] = totals.max_passes;
    out.diagnostics["redistribution_converged"] = totals.converged ? 1.0 : 0.0;
    out.diagnostics["pivot_ratio_max"] = totals.pivot_ratio;
    out.diagnostics["equilibrium_residual_max"] = totals.residual;
    out.diagnostics["tensile_contacts_max"] = totals.tensile;
    out.diagnostics["contact_changes"] = totals.changes;
    out.diagnostics["open_contacts_max"] = totals.open;
    out.diagnostics["unresolved_contacts_max"] = totals.unresolved;
    out.diagnostics["unresolved_ratio_max"] = totals.unresolved_ratio;
    out.diagnostics["open_contact_overlap_max"] = totals.overlap;  // over the grain's radius, at a stage's end
    out.diagnostics["contacts_held_at_stage_end"] = totals.held;
    if (p.flag("condition_each_stage")) out.diagnostics["condition_max"] = totals.condition;
    if (totals.tensile > 0) {
      out.notes["tensile_contacts"] =
          settings.contacts_open
              ? fmt::format("up to {} contact(s) stayed closed in tension at a stage: parting them would have left a grain free to move",
                            totals.tensile)
              : fmt::format("up to {} contact(s) carried tension at a stage (contacts_open is off, as in the seed's lattice)", totals.tensile);
    }
    if (totals.unresolved > 0) {
      out.notes["unresolved_contacts"] = fmt::format("up to {} contact(s) stayed above the friction coefficient at a stage: the grains' statics "
                                                     "fix their forces, so those grains would slide or roll, which the small-strain lattice "
                                                     "cannot follow; peak_stress_ratio leaves them out",
                                                     totals.unresolved);
    }
    out.diagnostics["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!totals.converged) out.notes["redistribution"] = "some stage reached max_redistribution_passes with a ratio still above the friction";
    out.artifacts.push_back(contact_table(m, "contacts_final"));
    if (p.text("test") == "simple_shear") out.artifacts.push_back(vertical_ratio_field(m, "field_vertical_plane_stress_ratio_final"));
    return out;
  }

 private:
  struct Totals {
    double stages = 0, passes = 0, max_passes = 0, pivot_ratio = 0, residual = 0, tensile = 0, changes = 0, open = 0, unresolved = 0, unresolved_ratio = 0, overlap = 0;
    double held = 0;
    double condition = 0;  // the largest condition estimate over the stages (condition_each_stage)
    double last_strain = 0.0;
    bool converged = true;
    void add(const StageReport& r) {
      ++stages;
      last_strain = r.shear_strain;
      passes += r.passes;
      max_passes = std::max(max_passes, static_cast<double>(r.passes));
      pivot_ratio = std::max(pivot_ratio, r.pivot_ratio);
      residual = std::max(residual, r.equilibrium_residual);
      converged = converged && r.converged;
      tensile = std::max(tensile, static_cast<double>(r.tensile_contacts));
      changes += r.contact_changes;
      open = std::max(open, static_cast<double>(r.open_contacts));
      unresolved = std::max(unresolved, static_cast<double>(r.unresolved_contacts));
      unresolved_ratio = std::max(unresolved_ratio, r.max_unresolved_ratio);
      overlap = std::max(overlap, r.max_overlap);
      held += r.held_at_stage_end;
    }
  };

  // Wall contacts that pull after the load (contacts that carry tension) make K0 an average of pulls
  // and pushes: said in a note, with their count as a diagnostic, so the number is not read as a
  // lateral stress ratio.
  static void note_pulling_walls(const LatticeModel& m, sim::TrialOutcome& out) {
    int walls = 0, pulling = 0;
    for (const auto& c : m.contacts()) {
      if (c.boundary != Boundary::left_wall && c.boundary != Boundary::right_wall) continue;
      ++walls;
      pulling += !c.open && c.normal_force < 0.0;
    }
    out.diagnostics["wall_contacts_in_tension"] = pulling;
    if (pulling == 0) return;
    out.notes["k0"] = fmt::format("{} of the {} wall contacts pull after the load (they carry tension): K0 = {:.4g} averages pulls with pushes "
                                  "and is no lateral stress ratio here",
                                  pulling, walls, out.responses["k0"]);
  }

  // What to change where contacts that open leave the lattice nearly or wholly a mechanism.
  static std::string way_out(const LatticeSettings& settings, const std::string& packing) {
    if (!settings.contacts_open) return "";
    return std::string("; set contacts_open: false (the seed's lattice, whose contacts carry tension) for this packing") +
           (packing == "settled" ? ", or compact it more (grains.compaction)" : packing == "deposited" ? ", or settle it (grains.packing: settled)" : "");
  }

  // A stage that ends out of balance (a group of grains nearly free, its forces lost in round-off),
  // with forces that are not numbers, or, with contacts that open, with more than a tenth of its
  // contacts held in tension (opening them would free grains: the answer would be the held
  // contacts', not the packing's; a packing the lattice can follow holds a few per cent) stops the
  // trial: no response is taken from it.
  static void check_trustworthy(const StageReport& r, const Totals& totals, const LatticeModel& m, const LatticeSettings& settings,
                                const std::string& packing) {
    constexpr double most_imbalance = 1e-6;  // of the largest load; balanced stages reach 1e-13 or better
    constexpr double most_held = 0.1;
    const std::string when = totals.stages > 1 ? fmt::format("at shear strain {:.6g}", r.shear_strain) : std::string("under the load");
    if (!(r.equilibrium_residual <= most_imbalance)) {
      throw std::runtime_error(fmt::format("the lattice lost equilibrium {} (nodal imbalance {:.3g} of the load, pivot ratio {:.3g}, {} contact(s) "
                                           "held in tension): the grains are nearly a mechanism{}",
                                           when, r.equilibrium_residual, r.pivot_ratio, r.tensile_contacts, way_out(settings, packing)));
    }
    std::size_t contacts = 0;
    for (const auto& c : m.contacts()) contacts += c.boundary != Boundary::top;
    if (settings.contacts_open && r.tensile_contacts > most_held * static_cast<double>(contacts)) {
      throw std::runtime_error(fmt::format("{} of the lattice's {} contacts were held in tension {} (opening them would free grains): the "
                                           "packing does not carry its load in compression, and the lattice cannot follow its grains as "
                                           "they move{}",
                                           r.tensile_contacts, contacts, when, way_out(settings, packing)));
    }
  }

  // A stage done: added to the totals, checked (the trial stops where it cannot be trusted), and
  // its condition estimated where the scene asks.
  static void record_stage(const StageReport& r, const sim::ParameterSet& p, const LatticeSettings& settings, const LatticeModel& m, Totals& totals) {
    totals.add(r);
    check_trustworthy(r, totals, m, settings, p.text("grains.packing"));
    if (p.flag("condition_each_stage")) totals.condition = std::max(totals.condition, m.truss().condition_estimate());
  }

  static LatticeModel build(const sim::ParameterSet& p, const LatticeSettings& settings, const sim::TrialContext& context,
                            std::size_t& removed, sim::TrialOutcome& outcome) {
    const int columns = static_cast<int>(p.integer("grains.columns")), rows = static_cast<int>(p.integer("grains.rows"));
    const double radius = p.number("grains.radius");
    try {
      if (p.text("grains.packing") == "regular") return LatticeModel::regular_array(columns, rows, radius, settings);
      // columns x rows discs in a box `columns` mean diameters wide, as many as the regular array holds.
      const double width = 2.0 * radius * columns;
      const double spread = p.number("grains.radius_spread");
      const std::uint64_t seed = context.seed_from_setting(p.integer("grains.seed"));
      std::vector<Disc> discs;
      if (p.text("grains.packing") == "settled") {
        SettleSettings settle;
        settle.density = p.number("grains.density");
        settle.youngs_modulus = settings.material.youngs_modulus;
        settle.poisson_ratio = settings.material.poisson_ratio;
        settle.compaction = p.number("grains.compaction");
        settle.between_chunks = [&context] { context.throw_if_cancelled(); };
        SettledBed bed = settle_discs(columns * rows, width, radius, spread, seed, settle);
        outcome.diagnostics["settle_steps"] = static_cast<double>(bed.steps);
        outcome.diagnostics["settle_kinetic_energy_ratio"] = bed.kinetic_energy_ratio;
        outcome.diagnostics["settle_max_overlap_ratio"] = bed.max_overlap_ratio;
        discs = std::move(bed.discs);
      } else {
        discs = deposit_discs(columns * rows, width, radius, spread, seed);
      }
      std::vector<std::size_t> out;
      LatticeModel m = LatticeModel::from_packing(discs, width, settings, out);
      removed = out.size();
      return m;
    } catch (const Mechanism& e) {
      throw std::runtime_error(fmt::format("the lattice cannot carry load: {}", e.what()));
    }
  }

  static void shear(const sim::ParameterSet& p, const LatticeSettings& settings, LatticeModel& m, const sim::TrialContext& context,
                    Totals& totals, bool random_packing, sim::TrialOutcome& out) {
    const double mu = settings.material.friction, report_at = p.number("report_strain");
    const double start = p.number("shear.initial_strain"), step = p.number("shear.strain_step"), end = p.number("shear.max_strain");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    double gamma = 0.0, first_critical = out.responses.count("first_critical_strain") ? 0.0 : nan, slip_plane = nan;
    bool reported = false;
    // The stage strains: the initial strain at once, then equal steps (counted, so that round-off
    // does not add a stage).
    const long steps = static_cast<long>(std::floor((end - start) / step + 1e-9));
    for (long k = 0; k <= steps; ++k) {
      context.throw_if_cancelled();
      const double next = k == 0 ? start : start + k * step;
      const StageReport r = m.shear(next - gamma);
      gamma = next;
      record_stage(r, p, settings, m, totals);
      if (std::isnan(first_critical) && r.max_vertical_ratio >= mu * (1.0 - 1e-9)) first_critical = gamma;
      if (!reported && gamma >= report_at * (1.0 - 1e-12)) {
        out.responses["peak_stress_ratio"] = r.max_vertical_ratio;
        out.artifacts.push_back(contact_table(m, "contacts_at_report_strain"));
        out.artifacts.push_back(vertical_ratio_field(m, "field_vertical_plane_stress_ratio_at_report_strain"));
        reported = true;
      }
      const auto planes = m.slipped_vertical_planes();
      if (!planes.empty() && std::isnan(slip_plane)) {
        slip_plane = gamma;
        out.diagnostics["slip_plane_strain"] = gamma;
        out.diagnostics["slip_plane_column"] = planes.front();
        break;
      }
    }
    if (!std::isnan(first_critical)) out.responses["first_critical_strain"] = first_critical;
    else out.notes["first_critical_strain"] = fmt::format("no contact reached the friction coefficient up to shear.max_strain = {:.6g}", end);
    if (!reported) out.notes["peak_stress_ratio"] = fmt::format("report_strain = {:.6g} lies beyond the shear reached ({:.6g})", report_at, gamma);
    if (random_packing) out.notes["slip_plane"] = "a random packing has no columns: slip planes are looked for in the regular array only";
    else if (std::isnan(slip_plane)) out.notes["slip_plane"] = fmt::format("no vertical plane wholly at the friction coefficient up to {:.6g}", gamma);
    out.responses["sliding_fraction"] = sliding_fraction(m, mu);
    out.diagnostics["final_strain"] = gamma;
  }
};

}  // namespace

sim::EngineInfo engine_info() {
  sim::EngineInfo info;
  info.kind = "lattice.shear";
  info.summary =
      "Seed 001's lattice (truss) model of a regular array of elastic spheres or a random packing of discs (deposited or DEM-settled): Hertz-area main "
      "bars, diagonal bars for the Poisson effect, shear beyond friction redistributed; simple shear or confined compression";
  info.scene = sim::object_field("scene", {
      sim::choice_field("test", {"simple_shear", "confined_compression"},
                        "simple_shear: the vertical load, then the walls moved by gamma times their height; confined_compression: the "
                        "vertical load between fixed walls (K0)")
          .def(std::string("simple_shear")),
      sim::object_field("grains", {
          sim::integer_field("columns", "grains per row (a random packing: the box's width in mean diameters)").at_least(1).at_most(100000).def(8.0),
          sim::integer_field("rows", "rows of grains (a random packing: columns x rows discs in all)").at_least(1).at_most(100000).def(8.0),
          sim::quantity_field("radius", Dimension::Length, "mm", "grain radius (seed 001: 1 inch quartz spheres); a random packing's mean")
              .above(0.0).def(0.0254),
          sim::choice_field("packing", {"regular", "deposited", "settled"},
                            "regular: seed 001's square array, columns x rows; deposited: columns x rows discs dropped one by one into a box "
                            "columns mean diameters wide, each rolling until it rests on two supports; settled: as many spheres in one plane "
                            "poured into that box by the DEM engine, frictionless, settled under gravity and then under compaction times "
                            "gravity (rattlers taken out of both)")
              .def(std::string("regular")),
          sim::real_field("radius_spread", "deposited, settled: radii uniform in radius x (1 +- this)").at_least(0.0).below(1.0).def(0.2),
          sim::integer_field("seed", "deposited, settled: random seed of the packing: 0 the run's (the trials of a replicate share one packing, "
                                     "replicates make independent ones), -1 a new packing every trial, N > 0 this packing in every run")
              .at_least(-1)
              .def(0.0),
          sim::real_field("compaction", "settled: the second settling's gravity over the first's (1: the bed's weight alone); more presses "
                                        "the spheres into more contacts")
              .at_least(1.0).at_most(1e4).def(1.0),
          sim::quantity_field("density", Dimension::Density, "kg/m3", "settled: the grains' density (quartz: 2650 kg/m3), for their weight")
              .above(0.0).def(kQuartzDensity),
      }, "the grains: the regular square array or a random packing"),
      sim::object_field("material", {
          sim::quantity_field("youngs_modulus", Dimension::Pressure, "MPa", "grains' Young's modulus E (quartz: 6895 MPa, seed 001)")
              .above(0.0).def(6895e6),
          sim::real_field("poisson_ratio", "grains' Poisson's ratio nu; G = E / (2 (1 + nu))").at_least(0.0).below(0.5).def(0.25),
      }, "the grains' material"),
      sim::real_field("friction", "friction coefficient mu: the largest shear stress ratio tau / sigma of a contact").above(0.0).at_most(10.0).def(0.5),
      sim::real_field("diagonal_area_ratio", "diagonal bars' area over the larger main bar's at their ends (seed 001: 0.1)")
          .above(0.0).at_most(10.0).def(0.1),
      sim::real_field("area_factor",
                      "scales every Hertz bar area; 1 is eq. 3.2 (0.1615 mm2 at 4.5 N), 0.819 the area seed 001 prints (0.1323 mm2)")
          .above(0.0).at_most(100.0).def(1.0),
      sim::quantity_field("load_per_node", Dimension::Force, "N", "vertical load on each top grain (seed 001: 4.5 N)").above(0.0).def(4.5),
      sim::object_field("shear", {
          sim::real_field("initial_strain", "shear strain of the first shear stage (seed 001: 0.05 %)").at_least(0.0).at_most(1.0).def(0.0005),
          sim::real_field("strain_step", "strain of each later stage (seed 001: 0.005 %)").above(0.0).at_most(1.0).def(0.00005),
          sim::real_field("max_strain", "last shear strain (the run stops earlier at a slip plane)").at_least(0.0).at_most(1.0).def(0.004),
      }, "simple-shear stages"),
      sim::real_field("report_strain", "shear strain at which peak_stress_ratio is taken (seed 001's Fig 4.5a: 0.1 %)")
          .above(0.0).at_most(1.0).def(0.001),
      sim::integer_field("max_redistribution_passes", "most redistributions (one node each) in one stage").at_least(1).at_most(1e9).def(100000.0),
      sim::boolean_field("condition_each_stage",
                         "estimate the stiffness's condition number after every stage (condition_max; 60 power iterations each way, "
                         "about 120 solves a stage: switch it off for lattices of hundreds of thousands of nodes); after the load and at "
                         "the end it is always estimated")
          .def(1.0),
      sim::boolean_field("contacts_open",
                         "a contact (grain, wall or bottom) that would carry tension parts, and closes again when its gap does; off: "
                         "every contact holds, as in seed 001's lattice (its array never pulls one)")
          .def(1.0),
  }, "settings of lattice.shear");
  info.responses = {
      {"peak_stress_ratio", Dimension::Dimensionless, "largest shear stress ratio on vertical planes at report_strain"},
      {"first_critical_strain", Dimension::Dimensionless, "shear strain at which the first contact reaches the friction coefficient"},
      {"sliding_fraction", Dimension::Dimensionless, "fraction of grain contacts at the friction coefficient (within 1 %) at the end", 0.0, 1.0},
      {"load_sliding_fraction", Dimension::Dimensionless, "fraction of grain contacts at the friction coefficient (within 1 %) after the load",
       0.0, 1.0},
      {"coordination", Dimension::Dimensionless, "contacts per grain, walls and the bottom included (4 in the regular array but at its edges)", 0.0},
      {"k0", Dimension::Dimensionless, "lateral stress ratio after the vertical load: mean wall over mean bottom contact stress", 0.0},
      {"poisson_ratio", Dimension::Dimensionless, "apparent Poisson's ratio K0 / (1 + K0) (plane strain)", 0.0, 0.5},
  };
  info.check = check_parameters;
  info.make = [] { return std::make_unique<LatticeSimulator>(); };
  return info;
}

}  // namespace ptdoe::lattice
