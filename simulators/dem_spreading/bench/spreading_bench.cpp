// spreading_bench [OUT_DIR] [--presets quick,standard,fine] [--seeds N] [--geometry strip|paper] [--heaps N]
//                 [--ablations N] [--skips freeze,spill,drag] [--noise N] [--candidate NAME=YAML ...]
//
// Run time against error for dem.spreading (DESIGN section 10, the paper's Table 7 as the model):
// the paper's trial 9 (0.01 m/s, 2000 Hz, 5 um, 5 deg) at every fidelity preset over several heap
// seeds, each response's mean and seed-to-seed scatter, its deviation from the last (finest)
// preset, and the wall time of a trial; then the two ways of building the heap (the paper's fall
// from the factory box, and the compact build) compared on the quick preset over `--heaps` seeds.
// `--geometry strip` (default) gives every preset the quick preset's small periodic strip, so the
// presets differ in stiffness and step only and the finest still runs in tens of minutes;
// `--geometry paper` runs each preset as it is (hours a trial for standard and fine).
// `--ablations N` adds, for each skip switch (resting far particles, removing the spill, leaving
// out air drag), the quick preset with and without it on the same N heaps: the paired difference
// of every response with its standard error and what the skip saves in the blade's wall time (the
// heap's build left out: heaps the two runs share are built by whichever comes first). `--skips`
// picks some of the three. The suite only checks that each switch does what it says; whether its
// error is worth its saving is decided here.
// `--noise N` runs only the noise study (the sections above run when asked for by their options):
// each candidate scene (a preset with keys over it; default the quick preset and the quick preset
// twice as wide) at the paper's trial 9 settings with the slowest and the fastest blade (trials 9
// and 25 differ in more than the speed; the speed alone is what the main job's share measures) on
// heaps 1..N, each heap spread at both speeds. It prints each response's mean and heap-to-heap
// standard deviation at both speeds, the scatter of a trial about its heap (what the main job's
// regression sees), the effect of the speed in units of each, the blade speed's share of the main
// job's regression that such a ratio alone predicts, and what a main job on the candidate costs; it writes OUT_DIR/noise.yaml (the reference file the noise test
// reads: plans/reference-runs/spreading_noise.yaml). A candidate whose scene is refused stops it
// before the first heap (exit status 1, the candidate named).
// Writes OUT_DIR/report.md, report.html and the plot; two runs at a time (one per core).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "ptdoe/dem_spreading/spreading.hpp"
#include "ptdoe/reports/document.hpp"
#include "ptdoe/reports/line_plot.hpp"
#include "ptdoe/stats/regression.hpp"

namespace fs = std::filesystem;
using namespace ptdoe;

namespace {

const char* const kResponses[] = {"LTD", "SCR", "Sq", "PD_tr", "Ssk", "Sku"};

// Plan units: um for lengths, % for fractions.
double shown(const std::string& name, double si) {
  if (name == "LTD" || name == "Sq") return si * 1e6;
  if (name == "SCR" || name == "PD_tr") return si * 100.0;
  return si;
}

struct Run {
  std::map<std::string, double> responses;  // plan units
  double wall_s = 0.0;
  double heap_s = 0.0;  // the heap's build inside wall_s (0 when it was reused)
  double blade_s = 0.0;  // the trial from its copy of the heap on (no build, no wait for one)
  double time_step = 0.0;
  double particles = 0.0;
  double layer = 0.0;  // particles in the layer
  std::string error;
};

// The scene of one run (trial 9 at `preset`, with `extra`'s keys over it), resolved and checked:
// throws what the schema or the engine's check refuses.
sim::ParameterSet bench_scene(const sim::EngineInfo& info, const std::string& preset, const std::string& geometry, const std::string& extra,
                              int seed) {
  std::string text = fmt::format("u_tr: 0.01\nf_vib: 2000\nA_vib: 5.0e-6\ntheta_rel: {:.17g}\n", 5.0 * M_PI / 180.0);
  if (geometry == "strip" && preset != "quick") {
    // The quick preset's geometry and heap, so that only the stiffness and the step differ.
    text += "sample: {length: 0.4e-3, width: 0.2e-3, periodic_y: true}\nblade: {length: 0.25e-3}\npowder: {dose: 0.25e-3}\n";
    text += "heap: {build: fall, factory_height: 0.6e-3}\nmeasure: {map_step: 2.0e-6}\n";
  }
  YAML::Node scene = YAML::Load(text);
  scene["heap"]["seed"] = seed;
  if (!extra.empty()) {
    for (const auto& item : YAML::Load(extra)) {
      if (item.second.IsMap() && scene[item.first.Scalar()].IsMap()) {
        for (const auto& inner : item.second) scene[item.first.Scalar()][inner.first.Scalar()] = inner.second;
      } else {
        scene[item.first.Scalar()] = item.second;
      }
    }
  }
  sim::Diagnostics d;
  scene = sim::with_preset(info, scene, preset, d, "scene");
  sim::check_object(info.scene, scene, "scene", d);
  if (!d.empty()) throw std::runtime_error(d.format("bench scene"));
  const sim::ParameterSet p = sim::resolve_parameters(info.scene, scene);
  info.check(p);
  return p;
}

Run run_one(const std::string& preset, const std::string& geometry, const std::string& extra, int seed) {
  const sim::EngineInfo info = dem_spreading::engine_info();
  const sim::ParameterSet p = bench_scene(info, preset, geometry, extra, seed);
  Run run;
  static sim::SharedCache heaps;  // runs on one heap share it, as a plan's trials do
  sim::TrialContext context;
  context.seed = static_cast<std::uint64_t>(seed);
  context.cache = &heaps;
  const auto start = std::chrono::steady_clock::now();
  try {
    const sim::TrialOutcome out = info.make()->run(p, context);
    for (const char* name : kResponses) run.responses[name] = shown(name, out.responses.at(name));
    run.responses["absLTD"] = std::abs(run.responses["LTD"]);
    run.time_step = out.diagnostics.at("time_step");
    run.particles = out.diagnostics.at("particles_in_heap");
    run.layer = out.diagnostics.at("particles_in_layer");
    run.heap_s = out.diagnostics.at("heap_wall_time_s");
    run.blade_s = out.diagnostics.at("blade_wall_time_s");
  } catch (const std::exception& error) {
    run.error = error.what();
  }
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

// Runs the jobs (preset, extra, seed) in order on two workers, each taking the next job when it
// is free: a heap seed's two speeds are neighbours, so the second finds the first's heap cached.
std::vector<Run> run_queue(const std::vector<std::tuple<std::string, std::string, int>>& jobs, const std::string& geometry) {
  std::vector<Run> out(jobs.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k = next++; k < jobs.size(); k = next++) {
      const auto& [preset, extra, seed] = jobs[k];
      try {
        out[k] = run_one(preset, geometry, extra, seed);
      } catch (const std::exception& error) {  // a scene the engine refuses (a candidate's key, say): a failed run, reported
        out[k].error = error.what();
      }
    }
  };
  std::thread a(worker), b(worker);
  a.join();
  b.join();
  return out;
}

// Runs every (preset, seed) on the two workers, in that order.
std::vector<Run> run_all(const std::vector<std::pair<std::string, std::string>>& jobs, const std::string& geometry, int seed0, int seeds) {
  std::vector<std::tuple<std::string, std::string, int>> queue;
  for (const auto& [preset, extra] : jobs) {
    for (int s = 0; s < seeds; ++s) queue.emplace_back(preset, extra, seed0 + s);
  }
  return run_queue(queue, geometry);
}

struct Stat {
  double mean = NAN, sd = NAN;
};

Stat stat(const std::vector<double>& v) {
  Stat s;
  if (v.empty()) return s;
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0.0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return s;
}

std::string g(double v, int digits = 4) { return std::isfinite(v) ? fmt::format("{:.{}g}", v, digits) : "-"; }
std::string percent(double fraction) { return std::isfinite(fraction) ? fmt::format("{:.0f} %", 100.0 * fraction) : "-"; }

// The blade speed's share of the main job's regression ANOVA that an effect of r standard
// deviations alone predicts: the L27 holds 9 trials at each of 0.01, 0.05 and 0.1 m/s (2.3 for
// 50 %, 3.7 for 70 %).
double predicted_share(double r) { return stats::expected_linear_share({0.01, 0.05, 0.1}, 9, r); }

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

// The noise study (`--noise N`): see the header.
void noise_study(reports::Document& doc, const fs::path& dir, std::vector<std::pair<std::string, std::string>> candidates, int heaps,
                 std::vector<std::string>& errors) {
  if (candidates.empty()) candidates = {{"quick", ""}, {"quick, twice as wide", "sample: {width: 0.4e-3}\n"}};
  const double slow = 0.01, fast = 0.1;
  std::vector<std::tuple<std::string, std::string, int>> jobs;
  std::vector<std::string> bases;  // each candidate's scene keys
  for (const auto& [name, extra] : candidates) {
    std::string base = (extra.find("fidelity") == std::string::npos ? "fidelity: quick\n" : "") + extra;
    if (base.back() != '\n') base += '\n';
    bases.push_back(base);
    for (int seed = 1; seed <= heaps; ++seed) {
      jobs.emplace_back("", base + fmt::format("u_tr: {}\n", slow), seed);
      jobs.emplace_back("", base + fmt::format("u_tr: {}\n", fast), seed);
    }
  }
  // Every candidate's scene checked before the first heap, so that a key the schema refuses stops
  // the study at once instead of failing each of its runs in turn.
  const sim::EngineInfo info = dem_spreading::engine_info();
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    try {
      bench_scene(info, "", "paper", bases[c] + fmt::format("u_tr: {}\n", slow), 1);
    } catch (const std::exception& error) {
      throw std::runtime_error(fmt::format("candidate '{}': {}", candidates[c].first, error.what()));
    }
  }
  const std::vector<Run> runs = run_queue(jobs, "paper");
  const std::vector<std::string> names = {"absLTD", "SCR", "Sq"};
  const std::map<std::string, std::string> units = {{"absLTD", "um"}, {"SCR", "%"}, {"Sq", "um"}};
  doc.heading(2, "Noise against the blade speed's effect");
  doc.paragraph(fmt::format(
      "The paper's trial 9 settings (2000 Hz, 5 um, 5 deg) with the slowest ({} m/s) and the fastest ({} m/s) blade on heaps 1 to {}, "
      "each heap spread at both speeds. sd: the heap-to-heap standard deviation; r: the fast-minus-slow change of the mean over the "
      "pooled sd; share: the blade speed's share of the main job's regression ANOVA that r alone predicts (9 trials a speed, a "
      "response linear in u_tr, no other factor acting). Within a heap: sd(fast - slow on one heap) / sqrt 2, the scatter a trial "
      "has about its heap (the main job's trials share theirs), with r and the share on it. Main job: the 27 trials' blade phases (a + b / u through the two speeds' "
      "times) and one heap, in core-seconds; two workers at a time.",
      slow, fast, heaps));
  YAML::Emitter yaml;
  yaml.SetDoublePrecision(6);
  yaml << YAML::BeginMap << YAML::Key << "heaps" << YAML::Value << heaps << YAML::Key << "speeds" << YAML::Value << YAML::Flow
       << YAML::BeginSeq << slow << fast << YAML::EndSeq << YAML::Key << "settings" << YAML::Value
       << "f_vib 2000 Hz, A_vib 5 um, theta_rel 5 deg (trial 9 of Table 6)" << YAML::Key << "candidates" << YAML::Value << YAML::BeginMap;
  std::vector<std::vector<std::string>> rows;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    std::map<std::string, std::vector<double>> at_slow, at_fast;
    std::vector<double> slow_wall, fast_wall, heap_wall, layer;
    for (int k = 0; k < heaps; ++k) {
      const Run& a = runs[c * 2 * static_cast<std::size_t>(heaps) + 2 * static_cast<std::size_t>(k)];
      const Run& b = runs[c * 2 * static_cast<std::size_t>(heaps) + 2 * static_cast<std::size_t>(k) + 1];
      if (!a.error.empty()) errors.push_back(fmt::format("{} heap {} slow: {}", candidates[c].first, k + 1, a.error));
      if (!b.error.empty()) errors.push_back(fmt::format("{} heap {} fast: {}", candidates[c].first, k + 1, b.error));
      if (!a.error.empty() || !b.error.empty()) continue;
      for (const auto& n : names) {
        at_slow[n].push_back(a.responses.at(n));
        at_fast[n].push_back(b.responses.at(n));
      }
      slow_wall.push_back(a.blade_s);
      fast_wall.push_back(b.blade_s);
      heap_wall.push_back(a.heap_s + b.heap_s);  // one of the two built it
      layer.push_back(0.5 * (a.layer + b.layer));
    }
    const double ts = stat(slow_wall).mean, tf = stat(fast_wall).mean;
    const double b_coef = (ts - tf) / (1.0 / slow - 1.0 / fast), a_coef = ts - b_coef / slow;
    double main_job = stat(heap_wall).mean;
    for (double u : {0.01, 0.05, 0.1}) main_job += 9.0 * (a_coef + b_coef / u);
    yaml << YAML::Key << candidates[c].first << YAML::Value << YAML::BeginMap << YAML::Key << "scene" << YAML::Value
         << (candidates[c].second.empty() ? std::string("fidelity: quick") : candidates[c].second) << YAML::Key << "particles_in_layer"
         << YAML::Value << stat(layer).mean << YAML::Key << "blade_core_s" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
         << "slow" << YAML::Value << ts << YAML::Key << "fast" << YAML::Value << tf << YAML::EndMap << YAML::Key << "heap_core_s"
         << YAML::Value << stat(heap_wall).mean << YAML::Key << "main_job_core_s" << YAML::Value << main_job << YAML::Key << "responses"
         << YAML::Value << YAML::BeginMap;
    std::cout << fmt::format("{}: {:.0f} particles in the layer, blade {:.1f} s slow / {:.1f} s fast, main job ~{:.0f} core-s\n",
                             candidates[c].first, stat(layer).mean, ts, tf, main_job);
    for (const auto& n : names) {
      const Stat s = stat(at_slow[n]), f = stat(at_fast[n]);
      const double pooled = std::sqrt(0.5 * (s.sd * s.sd + f.sd * f.sd));
      const double r = std::abs(f.mean - s.mean) / pooled;
      // The trials of a main-job replicate share their heap, so what its regression sees as error is
      // the scatter of a trial about its heap's mean: sd(fast - slow on one heap) / sqrt 2 when the
      // heap moves both speeds alike.
      std::vector<double> differences;
      for (std::size_t k = 0; k < at_slow[n].size(); ++k) differences.push_back(at_fast[n][k] - at_slow[n][k]);
      const double within = stat(differences).sd / std::sqrt(2.0), r_within = std::abs(f.mean - s.mean) / within;
      rows.push_back({candidates[c].first, n + " [" + units.at(n) + "]", g(stat(layer).mean, 3), fmt::format("{} ({})", g(s.mean), g(s.sd, 2)),
                      fmt::format("{} ({})", g(f.mean), g(f.sd, 2)), g(r, 2), percent(predicted_share(r)), g(within, 2),
                      g(r_within, 2), percent(predicted_share(r_within)), fmt::format("{:.0f}", main_job)});
      std::cout << fmt::format("  {:>6}: slow {} ({})  fast {} ({})  r {}  predicted share {};  within a heap sd {}  r {}  share {}\n", n,
                               g(s.mean), g(s.sd, 2), g(f.mean), g(f.sd, 2), g(r, 2), percent(predicted_share(r)), g(within, 2),
                               g(r_within, 2), percent(predicted_share(r_within)));
      yaml << YAML::Key << n << YAML::Value << YAML::BeginMap << YAML::Key << "unit" << YAML::Value << units.at(n);
      for (const auto& [speed, values] : {std::pair{"slow", &at_slow[n]}, std::pair{"fast", &at_fast[n]}}) {
        yaml << YAML::Key << speed << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (double v : *values) yaml << v;
        yaml << YAML::EndSeq;
      }
      yaml << YAML::Key << "r" << YAML::Value << r << YAML::Key << "within_heap_sd" << YAML::Value << within << YAML::Key << "r_within"
           << YAML::Value << r_within << YAML::EndMap;
    }
    yaml << YAML::EndMap << YAML::EndMap;
  }
  yaml << YAML::EndMap << YAML::EndMap;
  doc.table({"candidate", "response", "particles in the layer", "slow: mean (sd)", "fast: mean (sd)", "r", "predicted share",
             "within-heap sd", "r within", "share within", "main job [core-s]"},
            rows);
  std::ofstream(dir / "noise.yaml") << yaml.c_str() << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  fs::path dir = "runs/spreading_bench";
  std::vector<std::string> presets = {"quick", "standard", "fine"};
  std::string geometry = "strip";
  int seeds = 2, heaps = 3, ablations = 0, noise = 0;
  bool presets_given = false, heaps_given = false;
  std::vector<std::string> skips = {"freeze", "spill", "drag"};
  std::vector<std::pair<std::string, std::string>> candidates;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--presets" && i + 1 < argc) presets = split(argv[++i]), presets_given = true;
    else if (a == "--seeds" && i + 1 < argc) seeds = std::max(1, std::atoi(argv[++i]));
    else if (a == "--heaps" && i + 1 < argc) heaps = std::max(0, std::atoi(argv[++i])), heaps_given = true;
    else if (a == "--geometry" && i + 1 < argc) geometry = argv[++i];
    else if (a == "--ablations" && i + 1 < argc) ablations = std::max(0, std::atoi(argv[++i]));
    else if (a == "--skips" && i + 1 < argc) skips = split(argv[++i]);
    else if (a == "--noise" && i + 1 < argc) noise = std::max(0, std::atoi(argv[++i]));
    else if (a == "--candidate" && i + 1 < argc && std::string(argv[i + 1]).find('=') != std::string::npos) {
      const std::string c = argv[++i];
      candidates.emplace_back(c.substr(0, c.find('=')), c.substr(c.find('=') + 1));
    } else if (a[0] != '-') dir = a;
    else {
      std::cerr << "usage: spreading_bench [OUT_DIR] [--presets quick,standard,fine] [--seeds N] [--geometry strip|paper] [--heaps N] "
                   "[--ablations N] [--skips freeze,spill,drag] [--noise N] [--candidate NAME=YAML ...]\n";
      return 1;
    }
  }
  if (noise > 0 && !heaps_given) heaps = 0;
  if (noise > 0 && !presets_given) presets.clear();
  fs::create_directories(dir);
  reports::Document doc;
  doc.heading(1, "dem.spreading: run time against error");
  std::vector<std::string> errors;
  const std::vector<std::string> shown_names = {"absLTD", "SCR", "Sq", "PD_tr", "Ssk", "Sku"};
  if (noise > 0) {
    try {
      noise_study(doc, dir, candidates, noise, errors);
    } catch (const std::exception& error) {
      std::cerr << "spreading_bench: " << error.what() << "\n";
      return 1;
    }
  }
  if (!presets.empty()) {
    doc.paragraph(fmt::format("The paper's trial 9 (u_tr 0.01 m/s, f_vib 2000 Hz, A_vib 5 um, theta_rel 5 deg) at each preset over {} heap "
                              "seeds; geometry: {}. Two runs at a time on this machine (one per core), so a run's wall time is that of one "
                              "core shared with one other run. Deviation = preset mean - {} mean; scatter = the standard deviation over seeds.",
                              seeds, geometry == "strip" ? "every preset on the quick preset's 0.4 x 0.2 mm periodic strip and heap"
                                                         : "each preset's own",
                              presets.back()));
    std::vector<std::pair<std::string, std::string>> jobs;
    for (const auto& p : presets) jobs.emplace_back(p, "");
    const std::vector<Run> runs = run_all(jobs, geometry, 1, seeds);
    std::map<std::string, std::map<std::string, Stat>> stats;
    std::map<std::string, Stat> wall;
    std::map<std::string, double> steps;
    for (std::size_t k = 0; k < presets.size(); ++k) {
      std::map<std::string, std::vector<double>> values;
      std::vector<double> walls;
      for (int s = 0; s < seeds; ++s) {
        const Run& r = runs[k * static_cast<std::size_t>(seeds) + static_cast<std::size_t>(s)];
        if (!r.error.empty()) {
          errors.push_back(fmt::format("{} seed {}: {}", presets[k], s + 1, r.error));
          continue;
        }
        for (const auto& [name, v] : r.responses) values[name].push_back(v);
        walls.push_back(r.wall_s);
        steps[presets[k]] = r.time_step;
      }
      for (const auto& [name, v] : values) stats[presets[k]][name] = stat(v);
      wall[presets[k]] = stat(walls);
    }
    const std::string finest = presets.back();
    std::vector<std::string> header = {"preset", "time step [ns]", "wall time / trial [s]"};
    for (const auto& n : shown_names) header.push_back(n + " (scatter) deviation");
    std::vector<std::vector<std::string>> rows;
    reports::Series series;
    std::map<std::string, std::vector<std::pair<double, double>>> points;
    for (const auto& p : presets) {
      std::vector<std::string> row = {p, g(steps[p] * 1e9), g(wall[p].mean)};
      for (const auto& n : shown_names) {
        const Stat s = stats[p][n];
        const double deviation = s.mean - stats[finest][n].mean;
        row.push_back(fmt::format("{} ({}) {}", g(s.mean), g(s.sd, 2), p == finest ? "-" : fmt::format("{:+.3g}", deviation)));
        if (p != finest && std::isfinite(deviation) && std::isfinite(wall[p].mean) && n != "Ssk" && n != "Sku" && n != "PD_tr") {
          points[n].emplace_back(wall[p].mean, std::max(std::abs(deviation), 1e-3));
        }
      }
      rows.push_back(row);
      std::cout << fmt::format("{:>9}  dt {:>6} ns  wall {:>8} s", p, g(steps[p] * 1e9), g(wall[p].mean));
      for (const auto& n : shown_names) std::cout << fmt::format("  {} {} ({})", n, g(stats[p][n].mean), g(stats[p][n].sd, 2));
      std::cout << '\n';
    }
    doc.heading(2, "Presets");
    doc.table(header, rows);
    for (const auto& [n, pts] : points) series.push_back({n + (n == "SCR" ? " [%]" : " [um]"), pts});
    if (!series.empty()) {
      reports::line_plot(dir, "time_vs_error", "wall time per trial [s]", "|deviation from " + finest + "|", series, true);
      doc.figure("time_vs_error.svg", "Deviation from the finest preset against the wall time of a trial (log-log).");
    }
  }

  if (heaps > 0) {
    // The heap built by the paper's fall against the compact build, on the quick preset.
    const std::vector<Run> heap_runs =
        run_all({{"quick", "heap: {build: fall, factory_height: 0.6e-3}\n"}, {"quick", "heap: {build: compact}\n"}}, "strip", 101, heaps);
    doc.heading(2, "Heap: fall from the factory box against the compact build");
    doc.paragraph(fmt::format("The quick preset over {} heap seeds each: the powder generated in a 0.6 mm box above the plates and dropped "
                              "(the paper's way), or generated from the substrate up at a solid fraction of 0.3. The difference of the "
                              "means is given in units of its standard error (pooled scatter).",
                              heaps));
    std::vector<std::vector<std::string>> heap_rows;
    std::map<std::string, std::vector<double>> fall, compact;
    std::vector<double> fall_wall, compact_wall;
    for (int s = 0; s < heaps; ++s) {
      const Run& a = heap_runs[static_cast<std::size_t>(s)];
      const Run& b = heap_runs[static_cast<std::size_t>(heaps + s)];
      if (!a.error.empty()) errors.push_back("fall: " + a.error);
      if (!b.error.empty()) errors.push_back("compact: " + b.error);
      if (!a.error.empty() || !b.error.empty()) continue;
      for (const auto& n : shown_names) {
        fall[n].push_back(a.responses.at(n));
        compact[n].push_back(b.responses.at(n));
      }
      fall_wall.push_back(a.wall_s);
      compact_wall.push_back(b.wall_s);
    }
    for (const auto& n : shown_names) {
      const Stat f = stat(fall[n]), c = stat(compact[n]);
      const double se = std::sqrt(0.5 * (f.sd * f.sd + c.sd * c.sd) * 2.0 / std::max(1.0, static_cast<double>(fall[n].size())));
      heap_rows.push_back({n, fmt::format("{} ({})", g(f.mean), g(f.sd, 2)), fmt::format("{} ({})", g(c.mean), g(c.sd, 2)),
                           g((f.mean - c.mean) / se, 2)});
      std::cout << fmt::format("heap {:>6}: fall {} ({})  compact {} ({})  difference / se {}\n", n, g(f.mean), g(f.sd, 2), g(c.mean),
                               g(c.sd, 2), g((f.mean - c.mean) / se, 2));
    }
    heap_rows.push_back({"wall time [s]", g(stat(fall_wall).mean), g(stat(compact_wall).mean), ""});
    doc.table({"response", "fall: mean (scatter)", "compact: mean (scatter)", "difference / standard error"}, heap_rows);
  }
  if (ablations > 0) {
    // Each skip against its reference on the same heaps (heap seeds 301..): paired differences.
    struct Ablation {
      const char* id;
      const char* name;
      const char* with;
      const char* without;
    };
    const Ablation list[] = {
        {"freeze", "resting far particles (200 um)", "skip: {freeze: true}\n", "skip: {freeze: false}\n"},
        {"spill", "removing the spill", "skip: {remove_spilled: true}\n", "skip: {remove_spilled: false}\n"},
        {"drag", "leaving out air drag", "air_drag: false\n", "air_drag: true\n"},
    };
    doc.heading(2, "Skips: the error each one makes against what it saves");
    doc.paragraph(fmt::format("The quick preset with and without each skip on the same {} heaps: mean paired difference (with - "
                              "without) and its standard error, and the ratio of the blade's wall times (with / without; the "
                              "heap's build left out).",
                              ablations));
    std::vector<std::vector<std::string>> ablation_rows;
    for (const Ablation& a : list) {
      if (std::find(skips.begin(), skips.end(), a.id) == skips.end()) continue;
      const std::vector<Run> pair_runs = run_all({{"quick", a.with}, {"quick", a.without}}, "strip", 301, ablations);
      std::vector<std::string> row = {a.name};
      double with_wall = 0.0, without_wall = 0.0;
      for (const auto& n : shown_names) {
        std::vector<double> d;
        for (int s = 0; s < ablations; ++s) {
          const Run& on = pair_runs[static_cast<std::size_t>(s)];
          const Run& off = pair_runs[static_cast<std::size_t>(ablations + s)];
          if (!on.error.empty() || !off.error.empty()) continue;
          d.push_back(on.responses.at(n) - off.responses.at(n));
        }
        const Stat st = stat(d);
        row.push_back(fmt::format("{:+.3g} ({})", st.mean, g(st.sd / std::sqrt(static_cast<double>(std::max<std::size_t>(1, d.size()))), 2)));
      }
      for (int s = 0; s < ablations; ++s) {
        const Run& on = pair_runs[static_cast<std::size_t>(s)];
        const Run& off = pair_runs[static_cast<std::size_t>(ablations + s)];
        if (!on.error.empty()) errors.push_back(std::string(a.name) + " on: " + on.error);
        if (!off.error.empty()) errors.push_back(std::string(a.name) + " off: " + off.error);
        with_wall += on.blade_s;
        without_wall += off.blade_s;
      }
      row.push_back(g(with_wall / without_wall, 3));
      std::cout << "skip " << a.name << ":";
      for (std::size_t k = 1; k < row.size(); ++k) std::cout << "  " << row[k];
      std::cout << '\n';
      ablation_rows.push_back(row);
    }
    std::vector<std::string> ablation_header = {"skip"};
    for (const auto& n : shown_names) ablation_header.push_back(n + " difference (se)");
    ablation_header.push_back("blade wall time ratio");
    doc.table(ablation_header, ablation_rows);
  }
  if (!errors.empty()) {
    doc.heading(2, "Runs that failed");
    for (const auto& e : errors) doc.paragraph(e);
    for (const auto& e : errors) std::cerr << e << '\n';
  }
  std::ofstream(dir / "report.md") << doc.markdown();
  std::ofstream(dir / "report.html") << doc.html("dem.spreading: run time against error", dir);
  std::cout << "wrote " << (dir / "report.md").string() << " and report.html\n";
  return errors.empty() ? 0 : 3;
}
