// compaction_mc_bench [OUT_DIR] [--quick] [--max-walks N]: the figures issue 6 asks of compaction.mc, written to
// OUT_DIR/report.md and report.html with gnuplot plots:
//  1. walks per second on 1 and 2 threads at the seed case (1 inch die, 0.4 inch compact);
//  2. the stable mode's conservation error next to the faithful mode's underflow depth, H/D = 0.4..20;
//  3. run time against the statistical error of the bottom fraction for growing walk counts;
//  4. the seed case's three curves (side-wall pressure, transmitted pressure, friction loss) with
//     the Janssen/Unckel closed form beside them.
// Besides the report it writes OUT_DIR/figures.json, the raw figures, from which
// scripts/bench_mc.sh writes the tables of simulators/compaction_mc/README.md.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ptdoe/compaction_mc/engine.hpp"
#include "ptdoe/janssen/janssen.hpp"
#include "ptdoe/reports/document.hpp"
#include "ptdoe/reports/line_plot.hpp"

using namespace ptdoe::compaction_mc;
namespace fs = std::filesystem;

namespace {

constexpr double kInch = 0.0254;
constexpr double kTon = 2240.0 * 4.4482216152605;
constexpr double kPi = 3.14159265358979323846;

struct Setup {
  WalkSettings settings;
  CumulativeCurve feret = uniform_size_curve(200e-6, 300e-6);
  CumulativeCurve filament = sphere_chord_curve(feret);
};

Setup seed_case(double height_to_diameter, double voidage, Mode mode) {
  Setup s;
  s.settings.diameter = kInch;
  s.settings.height = height_to_diameter * kInch;
  s.settings.wall_friction = 0.15;
  s.settings.mode = mode;
  s.settings.surface_spacing = surface_spacing(250e-6, voidage);
  s.settings.profile_slices = 20;
  return s;
}

// The engine's own run (run_scene): with `pooled`, the particle responses come from its pool of
// 2^20, drawn first; the time includes drawing it.
RunResult run(const Setup& s, long walks, int threads, std::uint64_t seed = 1, bool pooled = true) {
  Scene scene;
  scene.settings = s.settings;
  scene.feret = s.feret;
  scene.filament = s.filament;
  scene.walks = walks;
  scene.max_walks = walks;
  scene.particle_pool = pooled ? 1L << 20 : 0;
  scene.threads = threads;
  return run_scene(scene, seed);
}

void plot(const fs::path& dir, const std::string& name, const std::string& xlabel, const std::string& ylabel,
          const ptdoe::reports::Series& series, bool logxy = false) {
  ptdoe::reports::line_plot(dir, name, xlabel, ylabel, series, logxy);
}

std::string g(double v, int digits = 4) { return std::isfinite(v) ? fmt::format("{:.{}g}", v, digits) : "-"; }

}  // namespace

int main(int argc, char** argv) {
  const fs::path dir = argc > 1 && argv[1][0] != '-' ? fs::path(argv[1]) : fs::path("runs/compaction_mc_bench");
  bool quick = false;
  long max_reflect = 1000000, max_absorb = 10000000;  // --max-walks N: the largest thesis-walk count
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    quick = quick || a == "--quick";
    if (a == "--max-walks" && i + 1 < argc) max_absorb = std::atol(argv[++i]);
  }
  fs::create_directories(dir);
  nlohmann::json figures = {{"quick", quick}};
  ptdoe::reports::Document doc;
  doc.heading(1, "compaction.mc: speed, numerical stability and the seed case");
  doc.paragraph("Iron powder 200-300 um (uniform by number; filament curve from the chord law of spheres), "
                "1 inch die, wall friction 0.15, irregular contact model, top punch reflecting.");

  // 1. Speed.
  const long speed_walks = quick ? 2000 : 20000;
  std::vector<std::vector<std::string>> speed_rows;
  for (bool pooled : {false, true}) {
    for (bool reflect : {true, false}) {
      double one_thread = 0.0;
      for (int threads : {1, 2}) {
        Setup s = seed_case(0.4, 0.53, Mode::Stable);
        s.settings.top_reflects = reflect;
        const long walks = pooled ? 10 * speed_walks : speed_walks;
        const RunResult t = run(s, walks, threads, 1, pooled);
        const double rate = static_cast<double>(t.tally.walks) / t.seconds;  // pool drawing included
        if (threads == 1) one_thread = rate;
        figures["speed"].push_back({{"pooled", pooled}, {"top_reflects", reflect}, {"threads", threads}, {"walks", walks},
                                    {"particles_per_walk", t.summary.mean_steps}, {"walks_per_second", rate},
                                    {"pool_seconds", pooled ? t.pool_seconds : 0.0}});
        speed_rows.push_back({pooled ? "pool of 2^20" : "every particle", reflect ? "reflect" : "absorb (thesis)",
                              std::to_string(threads), std::to_string(walks), g(t.summary.mean_steps), g(rate),
                              g(rate * 60.0 / 1e6, 3), pooled ? g(t.pool_seconds, 3) : "",
                              threads == 2 ? g(rate / one_thread, 3) : ""});
        std::cout << fmt::format("speed: {}, top {}, {} thread(s): {:.0f} walks/s, {:.1f} particles/walk\n",
                                 pooled ? "pool" : "direct", reflect ? "reflect" : "absorb", threads, rate,
                                 t.summary.mean_steps);
      }
    }
  }
  doc.heading(2, "Walks per second (seed case, H = 0.4 inch)");
  doc.paragraph("Rates include drawing the pool. A pooled particle is a look-up and a rotation; a drawn one is six "
                "contacts and a 6 x 6 elimination.");
  doc.table({"particle responses", "top punch", "threads", "walks", "particles/walk", "walks/s", "M walks/min",
             "pool drawn in s", "x 1 thread"},
            speed_rows);

  // 2. Stability: stable conservation against faithful underflow.
  std::vector<std::vector<std::string>> stability_rows;
  for (double hd : {0.4, 2.0, 5.0, 20.0}) {
    const long walks = quick ? 300 : 20000;
    const RunResult stable = run(seed_case(hd, 0.53, Mode::Stable), walks, 2);
    const RunResult faithful = run(seed_case(hd, 0.53, Mode::Faithful), walks, 2);
    figures["stability"].push_back({{"height_to_diameter", hd}, {"walks", walks},
                                    {"stable_conservation_error", stable.summary.conservation_error},
                                    {"stable_subsystem_balance_error", stable.summary.subsystem_balance_error},
                                    {"faithful_conservation_error", faithful.summary.conservation_error},
                                    {"faithful_underflow_fraction", faithful.summary.underflow_fraction},
                                    {"faithful_underflow_depth", std::isfinite(faithful.summary.underflow_depth)
                                                                     ? nlohmann::json(faithful.summary.underflow_depth)
                                                                     : nlohmann::json(nullptr)},
                                    {"faithful_underflow_steps", faithful.summary.underflow_steps}});
    stability_rows.push_back({g(hd, 3), g(stable.summary.conservation_error, 3), g(stable.summary.subsystem_balance_error, 3),
                              g(stable.summary.bottom_fraction), g(faithful.summary.conservation_error, 3),
                              g(100.0 * faithful.summary.underflow_fraction, 3),
                              std::isfinite(faithful.summary.underflow_depth) ? g(faithful.summary.underflow_depth * 1e3, 3) : "none",
                              g(faithful.summary.underflow_steps, 4), g(faithful.tally.smallest_force, 3)});
    std::cout << fmt::format("H/D {}: stable conservation {:.2g}, faithful {:.3g}, underflow {:.1f}% at {:.3g} mm\n", hd,
                             stable.summary.conservation_error, faithful.summary.conservation_error,
                             100.0 * faithful.summary.underflow_fraction, faithful.summary.underflow_depth * 1e3);
  }
  doc.heading(2, "Conservation (stable) against underflow (faithful)");
  doc.paragraph("Conservation error: |load at the boundaries - load put in| / load put in. Sub-system balance: the "
                "worst depth at which the net load crossing a plane differs from the load that ended below it. "
                "Faithful: the thesis's scheme, the followed force carried in plain doubles from 1e50.");
  doc.table({"H/D", "stable conservation", "stable sub-system balance", "stable bottom fraction", "faithful conservation",
             "faithful walks underflowed %", "mean underflow depth mm", "particles to underflow", "smallest force"},
            stability_rows);

  // 3. Run time against error, for the default (reflecting punch) and the thesis's walk.
  std::vector<std::vector<std::string>> error_rows;
  std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>> error_series;
  for (bool reflect : {true, false}) {
    std::vector<std::pair<double, double>> points;
    const long largest = quick ? 4000 : (reflect ? max_reflect : max_absorb);  // pooled responses
    for (long walks = 1000; walks <= largest; walks *= 10) {
      Setup s = seed_case(0.4, 0.53, Mode::Stable);
      s.settings.top_reflects = reflect;
      const RunResult t = run(s, walks, 2, 17);
      error_rows.push_back({reflect ? "reflect" : "absorb", std::to_string(walks), g(t.seconds, 3), g(t.summary.bottom_fraction),
                            g(t.summary.bottom_fraction_error, 3), g(t.summary.friction_loss_error, 3)});
      points.emplace_back(t.seconds, t.summary.bottom_fraction_error);
      figures["time_against_error"].push_back({{"top_reflects", reflect}, {"walks", walks}, {"threads", 2},
                                               {"seconds", t.seconds}, {"bottom_fraction", t.summary.bottom_fraction},
                                               {"bottom_fraction_error", t.summary.bottom_fraction_error}});
      std::cout << fmt::format("top {}: {} walks: {:.2f} s, bottom {:.4f} +- {:.4f}\n", reflect ? "reflect" : "absorb", walks,
                               t.seconds, t.summary.bottom_fraction, t.summary.bottom_fraction_error);
    }
    error_series.push_back({reflect ? "top punch reflects (default)" : "top absorbs (thesis's walk)", points});
  }
  doc.heading(2, "Run time against error (2 threads)");
  doc.table({"top punch", "walks", "seconds", "bottom fraction", "standard error", "friction-loss standard error"}, error_rows);
  plot(dir, "time_vs_error", "wall time, s", "standard error of the bottom fraction", error_series, true);
  doc.figure("time_vs_error.svg", "Standard error (16 batches) of the bottom fraction against wall time; the error falls as 1/sqrt(walks).");

  // 4. The seed case's curves.
  const long walks = quick ? 1000 : 100000;
  struct Load { double tons, voidage; };
  std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>> wall_series, transmitted_series, loss_series;
  std::vector<std::vector<std::string>> seed_rows;
  const double beta = ptdoe::janssen::unckel_stress_ratio(0.15, 0.25);
  for (const Load load : {Load{2.0, 0.53}, Load{4.0, 0.50}, Load{6.5, 0.472}}) {
    const Setup s = seed_case(0.4, load.voidage, Mode::Stable);
    const RunResult t = run(s, walks, 2);
    const double p0 = load.tons * kTon / (kPi * 0.25 * kInch * kInch);
    std::vector<std::pair<double, double>> wall;
    const int slices = s.settings.profile_slices;
    for (int k = 0; k < slices; ++k) {
      wall.emplace_back((k + 0.5) * s.settings.height / slices / kInch, p0 * t.summary.profile.wall_pressure[k] / 1e6);
    }
    wall_series.push_back({fmt::format("{} tons", load.tons), wall});
    figures["seed_case"].push_back({{"tons", load.tons}, {"voidage", load.voidage}, {"walks", walks},
                                    {"bottom_fraction", t.summary.bottom_fraction},
                                    {"wall_pressure_mid_height", p0 * wall_pressure_at(t.summary, s.settings, 0.5 * s.settings.height)},
                                    {"janssen_wall_pressure_mid_height", beta * p0 * std::exp(-4.0 * 0.15 * beta * 0.2)},
                                    {"lateral_spread_diameters", t.summary.lateral_spread / 250e-6}});
    seed_rows.push_back({g(load.tons, 3), g(load.voidage, 3), g(p0 / 1e6), g(t.summary.bottom_fraction),
                         g(t.summary.friction_loss_fraction), g(p0 * wall_pressure_at(t.summary, s.settings, 0.5 * s.settings.height) / 1e6),
                         g(beta * p0 * std::exp(-4.0 * 0.15 * beta * 0.2) / 1e6), g(t.summary.lateral_spread / 250e-6, 3)});
  }
  doc.heading(2, "Seed case: 2, 4 and 6.5 tons on a 0.4 inch compact (voidage from Table 5.1)");
  doc.table({"tons", "voidage", "applied MPa", "bottom fraction", "friction loss", "side-wall MPa at mid-height",
             "Janssen side-wall MPa at mid-height", "lateral spread (diameters)"},
            seed_rows);
  plot(dir, "side_wall_pressure", "depth, inch", "side-wall pressure, MPa", wall_series);
  doc.figure("side_wall_pressure.svg", "Side-wall pressure against depth (thesis Figure 5.10's quantity).");
  for (double hd : {0.4, 1.0, 2.0}) {
    const Setup s = seed_case(hd, 0.53, Mode::Stable);
    const RunResult t = run(s, walks, 2);
    std::vector<std::pair<double, double>> transmitted{{0.0, 100.0}}, loss{{0.0, 0.0}}, janssen{{0.0, 100.0}};
    for (std::size_t k = 0; k < t.summary.profile.depth.size(); ++k) {
      const double z = t.summary.profile.depth[k];
      transmitted.emplace_back(z / kInch, 100.0 * t.summary.profile.transmitted[k]);
      loss.emplace_back(z / kInch, 100.0 * t.summary.profile.friction_loss[k]);
      janssen.emplace_back(z / kInch, 100.0 * std::exp(-4.0 * 0.15 * beta * z / kInch));
    }
    transmitted_series.push_back({fmt::format("H/D = {}", hd), transmitted});
    loss_series.push_back({fmt::format("H/D = {}", hd), loss});
    if (hd == 2.0) transmitted_series.push_back({"Janssen/Unckel (mu 0.15, mu_i 0.25)", janssen});
  }
  plot(dir, "transmitted_pressure", "depth, inch", "% of applied pressure transmitted", transmitted_series);
  doc.figure("transmitted_pressure.svg", "Percentage of the applied pressure transmitted against depth (thesis Figure 5.8).");
  plot(dir, "friction_loss", "depth, inch", "wall friction loss, % of applied force", loss_series);
  doc.figure("friction_loss.svg", "Friction loss at the wall against depth (thesis Figure 5.9).");

  // 5. The single-particle force diagram and its sub-systems (thesis Figure 5.7, Appendix 3.2).
  {
    Setup s = seed_case(0.4, 0.53, Mode::Stable);
    const SectionSampler sampler(s.feret, s.filament);
    const int nr = 10, nz = 7;  // 0.2 inch by 0.7 inch in the thesis's 0.02 x 0.1 inch grid
    const ParticlePool pool = draw_particle_pool(s.settings, &sampler, 3, 1L << 20, 2);
    const SubsystemDiagram d = run_point_load(s.settings, &sampler, nr, nz, 3, quick ? 1000 : 100000, 2, &pool);
    std::vector<std::string> header{"depth (inch) \\ radius (inch)"};
    for (int a = 1; a <= nr; ++a) header.push_back(g(a * 0.02, 2));
    std::vector<std::vector<std::string>> rows;
    for (int b = 1; b <= nz; ++b) {
      std::vector<std::string> row{g(b * 0.1, 2)};
      for (int a = 1; a <= nr; ++a) row.push_back(g(d.bottom(a, b), 3));
      rows.push_back(row);
    }
    doc.heading(2, "Force from one surface particle: the sub-systems of one set of walks");
    doc.paragraph(fmt::format(
        "Fraction of the force put in by one particle at r = 0 that leaves the cylinder of the given radius "
        "and depth through its bottom ({} walks, no die wall; {} walks still inside the largest system).",
        d.walks, d.unfinished));
    doc.table(header, rows);
  }

  std::ofstream(dir / "figures.json") << figures.dump(1) << "\n";
  std::ofstream(dir / "report.md") << doc.markdown();
  std::ofstream(dir / "report.html") << doc.html("compaction.mc benchmark", dir);
  std::cout << "wrote " << (dir / "report.md").string() << " and report.html\n";
  return 0;
}
