#include "ptdoe/janssen/janssen.hpp"

#include <cmath>

#include <fmt/format.h>

namespace ptdoe::janssen {

using sim::Dimension;

double max_wall_friction(double internal_friction) {
  return internal_friction / (1.0 + internal_friction);
}

double unckel_stress_ratio(double wall_friction, double internal_friction) {
  if (!(internal_friction > 0.0)) {
    throw sim::InvalidParameters(fmt::format("internal_friction = {} must be positive", internal_friction));
  }
  if (wall_friction < 0.0) {
    throw sim::InvalidParameters(fmt::format("wall_friction = {} must not be negative", wall_friction));
  }
  const double a = 1.0 + internal_friction;
  double discriminant = internal_friction * internal_friction - a * a * wall_friction * wall_friction;
  // At the edge mu = mu_i / (1 + mu_i) round-off may leave a tiny negative value.
  if (discriminant < 0.0 && wall_friction <= max_wall_friction(internal_friction)) discriminant = 0.0;
  if (discriminant < 0.0) {
    throw sim::InvalidParameters(fmt::format(
        "wall_friction = {:.6g} exceeds internal_friction / (1 + internal_friction) = {:.6g}: Unckel's "
        "stress ratio (seed 000, eq. 2.3) has no real solution there",
        wall_friction, max_wall_friction(internal_friction)));
  }
  const double root = std::sqrt(discriminant);
  return (a - root) / (a + root);
}

double axial_pressure(double applied_pressure, double wall_friction, double stress_ratio, double depth,
                      double diameter) {
  return applied_pressure * std::exp(-4.0 * wall_friction * stress_ratio * depth / diameter);
}

double friction_integral(double wall_friction_top, double wall_friction_gradient, double internal_friction,
                         double depth, long intervals, const sim::TrialContext& context) {
  if (intervals < 2) intervals = 2;
  if (intervals % 2 != 0) ++intervals;
  const double step = depth / static_cast<double>(intervals);
  auto integrand = [&](double s) {
    const double mu = wall_friction_top + wall_friction_gradient * s;
    return mu * unckel_stress_ratio(mu, internal_friction);
  };
  double odd = 0.0;
  double even = 0.0;
  constexpr long kPollEvery = 1L << 20;
  for (long i = 1; i < intervals; ++i) {
    const double value = integrand(step * static_cast<double>(i));
    if (i % 2 == 1) odd += value;
    else even += value;
    if (i % kPollEvery == 0) context.throw_if_cancelled();
  }
  return step / 3.0 * (integrand(0.0) + 4.0 * odd + 2.0 * even + integrand(depth));
}

namespace {

void check_parameters(const sim::ParameterSet& p) {
  const double mu_i = p.number("internal_friction");
  const double mu_top = p.number("wall_friction");
  const double mu_bottom = mu_top + p.number("wall_friction_gradient") * p.number("height");
  for (double mu : {mu_top, mu_bottom}) {
    if (mu < 0.0) {
      throw sim::InvalidParameters(fmt::format(
          "wall friction {:.6g} at the {} of the compact is negative (wall_friction = {:.6g}, "
          "wall_friction_gradient = {:.6g} 1/m)",
          mu, mu == mu_top ? "top" : "bottom", mu_top, p.number("wall_friction_gradient")));
    }
    unckel_stress_ratio(mu, mu_i);
  }
  if (p.text("method") == "closed_form" && p.number("wall_friction_gradient") != 0.0) {
    throw sim::InvalidParameters(
        "method closed_form needs wall_friction_gradient = 0; use quadrature (or auto) for a friction "
        "that varies with depth");
  }
}

class JanssenSimulator final : public sim::Simulator {
 public:
  sim::TrialOutcome run(const sim::ParameterSet& p, const sim::TrialContext& context) override {
    check_parameters(p);
    const double mu = p.number("wall_friction");
    const double gradient = p.number("wall_friction_gradient");
    const double mu_i = p.number("internal_friction");
    const double height = p.number("height");
    const double diameter = p.number("diameter");
    const double p0 = p.number("applied_pressure");
    const bool quadrature = p.text("method") == "quadrature" || gradient != 0.0;

    sim::TrialOutcome out;
    const double beta_top = unckel_stress_ratio(mu, mu_i);
    const double mu_mid = mu + gradient * 0.5 * height;
    const double mu_bottom = mu + gradient * height;
    double p_mid = 0.0;
    double p_bottom = 0.0;
    if (quadrature) {
      const long intervals = p.integer("slices");
      const double half = friction_integral(mu, gradient, mu_i, 0.5 * height, intervals / 2, context);
      const double rest = friction_integral(mu_mid, gradient, mu_i, 0.5 * height, intervals / 2, context);
      p_mid = p0 * std::exp(-4.0 * half / diameter);
      p_bottom = p0 * std::exp(-4.0 * (half + rest) / diameter);
      out.diagnostics["integrand_evaluations"] = static_cast<double>(2 * (intervals / 2 + 1));
      out.notes["method"] = "quadrature";
    } else {
      p_mid = axial_pressure(p0, mu, beta_top, 0.5 * height, diameter);
      p_bottom = axial_pressure(p0, mu, beta_top, height, diameter);
      out.notes["method"] = "closed_form";
    }
    out.responses["bottom_fraction"] = p_bottom / p0;
    out.responses["friction_loss_fraction"] = 1.0 - p_bottom / p0;
    out.responses["wall_pressure_mid"] = unckel_stress_ratio(mu_mid, mu_i) * p_mid;
    out.responses["stress_ratio"] = beta_top;
    out.diagnostics["stress_ratio_bottom"] = unckel_stress_ratio(mu_bottom, mu_i);
    out.diagnostics["wall_friction_bottom"] = mu_bottom;
    out.diagnostics["height_to_diameter"] = height / diameter;
    return out;
  }
};

}  // namespace

sim::EngineInfo engine_info() {
  constexpr double kInch = 0.0254;
  constexpr double kPi = 3.14159265358979323846;
  // Seed case: 2 tonnes-force on a 1 inch punch, a 0.4 inch compact.
  const double seed_pressure = 2.0 * 9806.65 / (kPi * 0.25 * kInch * kInch);

  sim::EngineInfo info;
  info.kind = "compaction.janssen";
  info.summary =
      "Closed-form die compaction (Janssen/Unckel): axial pressure p0 exp(-4 mu beta h / D) in a "
      "cylindrical die, beta from Unckel's yield relation";
  info.scene = sim::object_field("scene", {
      sim::real_field("wall_friction", "Coulomb friction coefficient mu between powder and die wall")
          .at_least(0.0).below(1.0).def(0.15),
      sim::real_field("internal_friction", "coefficient of internal friction mu_i of the powder (Unckel)")
          .above(0.0).at_most(10.0).def(0.25),
      sim::quantity_field("height", Dimension::Length, "mm", "powder height H in the die")
          .above(0.0).at_most(10.0).def(0.4 * kInch),
      sim::quantity_field("diameter", Dimension::Length, "mm", "die diameter D")
          .above(0.0).at_most(10.0).def(1.0 * kInch),
      sim::quantity_field("applied_pressure", Dimension::Pressure, "MPa",
                          "axial pressure p0 applied by the top punch (default: 2 tf on a 1 inch punch)")
          .above(0.0).at_most(1e11).def(seed_pressure),
      sim::quantity_field("wall_friction_gradient", Dimension::InverseLength, "1/m",
                          "change of wall friction with depth, mu(h) = wall_friction + gradient * h "
                          "(Kamm et al. measured 0.625 at the top to 0.07 at the bottom)")
          .def(0.0),
      sim::choice_field("method", {"auto", "closed_form", "quadrature"},
                        "closed_form for constant friction, quadrature integrates mu(h) beta(mu(h)) "
                        "numerically; auto picks closed_form unless the friction varies")
          .def(std::string("auto")),
      sim::integer_field("slices", "Simpson intervals over the height for the quadrature")
          .at_least(2).at_most(4e9).def(2000.0),
  }, "settings of compaction.janssen");
  info.responses = {
      {"bottom_fraction", Dimension::Dimensionless, "fraction of the applied pressure reaching the bottom punch", 0.0, 1.0},
      {"friction_loss_fraction", Dimension::Dimensionless, "fraction of the applied force carried by wall friction", 0.0, 1.0},
      {"wall_pressure_mid", Dimension::Pressure, "radial (side-wall) pressure at mid-height"},
      {"stress_ratio", Dimension::Dimensionless, "Unckel's radial-to-axial stress ratio beta at the top", 0.0, 1.0},
  };
  info.check = check_parameters;
  info.make = [] { return std::make_unique<JanssenSimulator>(); };
  return info;
}

}  // namespace ptdoe::janssen
