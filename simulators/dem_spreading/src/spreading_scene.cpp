// The scene `dem.spreading`: the doctor-blade spreading of seed 002 on the DEM engine.
//
// Layout (SI, substrate z = 0, sample rectangle centred at the origin, spreading along +x): end
// plates as high as the blade gap h_th just outside the rectangle's two x ends, side plates along
// its y sides (or a period in y), the blade resting with its front face over the start end. The
// powder is generated above the rectangle and settles into a heap (by a fall from the paper's
// factory cube, or compactly from just above the substrate), then the blade moves along x while its
// bottom vibrates between h_th and h_th + A_vib. When its rear has passed the far end and the
// layer has relaxed, the particles whose centres lie in the rectangle are measured.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>
#include <utility>

#include <fmt/format.h>

#include "ptdoe/dem/engine.hpp"
#include "ptdoe/dem/packing.hpp"
#include "ptdoe/dem/scene_parts.hpp"
#include "ptdoe/dem/size_distribution.hpp"
#include "ptdoe/dem_spreading/metrics_command.hpp"
#include "ptdoe/dem_spreading/spreading.hpp"
#include "ptdoe/dem_spreading/surface_metrics.hpp"

namespace ptdoe::dem_spreading {

using dem::Vec3;
using dem::Wall;
using sim::Dimension;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

std::vector<std::pair<double, double>> blade_profile(double length, double height, double flat, double relief) {
  if (!(length > 0.0 && height > 0.0 && flat > 0.0 && flat <= length)) {
    throw std::invalid_argument("the blade needs a positive length and height and a flat strip no longer than the blade");
  }
  if (relief < 0.0 || relief >= 0.5 * kPi) throw std::invalid_argument("the relief angle must lie in [0, 90) degrees");
  const double rise = (length - flat) * std::tan(relief);
  if (rise >= height) throw std::invalid_argument("the relief face would cut through the blade's top");
  // Counter-clockwise in (x, z): front bottom, front top, rear top, rear bottom, end of the strip.
  std::vector<std::pair<double, double>> corners = {{0.0, 0.0}, {0.0, height}, {-length, height}};
  if (relief > 0.0 && flat < length) {
    corners.emplace_back(-length, rise);
    corners.emplace_back(-flat, 0.0);
  } else {
    corners.emplace_back(-length, 0.0);
  }
  return corners;
}

namespace {

// Keys that only the blade's run depends on: a heap built for one trial serves every trial that
// differs in these alone.
bool blade_only(const std::string& key) {
  static const char* const prefixes[] = {"u_tr",       "f_vib",      "A_vib",       "theta_rel",           "blade.flat", "blade.ramp",
                                         "relax_time", "skip.freeze", "skip.check_interval", "measure.", "fidelity"};
  for (const char* p : prefixes) {
    if (key.rfind(p, 0) == 0) return true;
  }
  return false;
}

struct Geometry {
  double length, width, h_th, plate, side_height;
  bool periodic;
  double blade_length, blade_height;
  double x_start() const { return -0.5 * length; }  // the blade's front face before it moves
  bool over_sample(double x, double y) const { return std::abs(x) <= 0.5 * length && std::abs(y) <= 0.5 * width; }
};

Geometry geometry_of(const sim::ParameterSet& p) {
  return {p.number("sample.length"), p.number("sample.width"), p.number("h_th"), p.number("plates.thickness"),
          p.number("plates.side_height"), p.flag("sample.periodic_y"), p.number("blade.length"), p.number("blade.height")};
}

Wall box_plate(double x0, double x1, double y0, double y1, double top) {
  // A rectangle in (x, z) extruded along w = x cross z = -y over [-y1, -y0].
  return Wall::prism({0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {{x0, 0.0}, {x1, 0.0}, {x1, top}, {x0, top}}, -y1, -y0);
}

Wall blade_wall(const Geometry& g, double flat, double relief, double amplitude) {
  const double y_half = g.periodic ? g.width : 0.5 * g.width;  // across the period, or between the side plates
  Wall blade = Wall::prism({g.x_start(), 0.0, g.h_th + 0.5 * amplitude}, {1, 0, 0}, {0, 0, 1},
                           blade_profile(g.blade_length, g.blade_height, flat, relief), -y_half, y_half);
  blade.motion().amplitude = {0.0, 0.0, 0.5 * amplitude};
  blade.motion().phase = -0.5 * kPi;  // the bottom starts at h_th
  return blade;
}

}  // namespace

Wall trial_blade(const sim::ParameterSet& p, double start) {
  Wall blade = blade_wall(geometry_of(p), p.number("blade.flat"), p.number("theta_rel"), p.number("A_vib"));
  blade.motion().velocity = {p.number("u_tr"), 0.0, 0.0};
  blade.motion().frequency = p.number("f_vib");
  blade.motion().start = start;
  blade.motion().ramp = 2.0 * p.number("blade.ramp") / p.number("u_tr");  // the time to cover the ramp's distance from rest
  return blade;
}

namespace {

// The settled heap: an engine ready for the blade (which rests, a flat-bottomed blade in place).
struct Heap {
  dem::Engine engine;
  std::size_t generated = 0;
  double settle_time = 0.0;
  double max_speed = 0.0;  // the 99th percentile of the particle speeds at the end
  long steps = 0;
  double seconds = 0.0;
};

constexpr std::size_t kBladeWall = 0;

Heap build_heap(const sim::ParameterSet& p, std::uint64_t seed, const sim::TrialContext& context) {
  const auto start = std::chrono::steady_clock::now();
  const Geometry g = geometry_of(p);
  std::mt19937_64 random(seed);
  // Radii: a given count, or as many as make up the dose (solid volume per sample area).
  std::vector<double> radii;
  if (p.integer("powder.count") > 0) {
    radii = dem::sample_radii(p, "powder", random);
  } else {
    sim::ParameterSet one = p;
    one.set_number("powder.count", 1.0);
    const double target = p.number("powder.dose") * g.length * g.width;
    double volume = 0.0;
    while (volume < target) {
      const double r = dem::sample_radii(one, "powder", random).front();
      radii.push_back(r);
      volume += 4.0 / 3.0 * kPi * r * r * r;
    }
  }
  double solid = 0.0;
  for (double r : radii) solid += 4.0 / 3.0 * kPi * r * r * r;
  const GenerationBox box = generation_box(p, solid);
  std::vector<dem::Placement> placed;
  try {
    placed = dem::insert_without_overlap(radii, box.low, box.high, random, 2000, g.periodic);
  } catch (const std::runtime_error& error) {
    throw sim::InvalidParameters(fmt::format("the powder does not fit its generation region ({}); lower powder.dose, raise "
                                             "heap.factory_height or lower heap.fill_fraction",
                                             error.what()));
  }
  const dem::Material particle = dem::material_of(p, "material");
  const dem::Material steel = dem::material_of(p, "wall_material");
  dem::EngineSettings settings;
  settings.time_step = p.number("time_step_fraction") * dem::rayleigh_time(0.5 * p.number("powder.d_min"), particle);
  settings.skin = p.number("skin");
  settings.wall_skin = p.number("wall_skin");
  settings.air_drag = p.flag("air_drag");
  settings.threads = static_cast<int>(p.integer("threads"));
  settings.sort_every = 10;  // keeps contact partners close in memory as the powder flows
  settings.periodic_y = g.periodic;
  settings.period_low_y = -0.5 * g.width;
  settings.period_high_y = 0.5 * g.width;
  settings.remove_outside = true;  // the spill over the far plate (or, without remove_spilled, only strays)
  // The blade slides over the far plate with no clearance (both at h_th): what it traps on the
  // plate's edge is crushed; it is removed and counted rather than ending the trial, and early
  // (pressed 10 % of its radius deep), before the squeeze stores enough energy to fling its
  // neighbours out of the layer.
  settings.remove_crushed = true;
  settings.crush_overlap_ratio = 0.1;
  const double d_max = p.number("powder.d_max");
  settings.domain_low = {-0.5 * g.length - g.blade_length - 1e-3, g.periodic ? -1.0 : -0.5 * g.width - g.plate - 1e-3, -1e-3};
  // Particles pushed over the far plate are removed once clear of it (or kept on the substrate
  // beyond it, as far as the blade goes, without skip.remove_spilled).
  const double far_end = p.flag("skip.remove_spilled") ? 0.5 * g.length + g.plate + d_max : 0.5 * g.length + g.plate + g.blade_length + 2e-3;
  settings.domain_high = {far_end, g.periodic ? 1.0 : 0.5 * g.width + g.plate + 1e-3,
                          box.high.z + g.blade_height + 1e-3};
  const dem::Interaction pp = dem::interaction_of(p, "contact"), pw = dem::interaction_of(p, "wall_contact");
  Heap heap{dem::Engine({particle, steel}, {{pp, pw}, {pw, pw}}, settings)};
  dem::Engine& engine = heap.engine;
  engine.add_wall(blade_wall(g, g.blade_length, 0.0, 0.0));  // kBladeWall: flat-bottomed while the heap forms
  Wall substrate = Wall::plane({0, 0, 0}, {0, 0, 1});
  engine.add_wall(substrate);
  const double y_extent = g.periodic ? g.width : 0.5 * g.width + g.plate;
  engine.add_wall(box_plate(-0.5 * g.length - g.plate, -0.5 * g.length, -y_extent, y_extent, g.h_th));
  engine.add_wall(box_plate(0.5 * g.length, 0.5 * g.length + g.plate, -y_extent, y_extent, g.h_th));
  if (!g.periodic) {
    const double x0 = -0.5 * g.length - g.blade_length - g.plate, x1 = 0.5 * g.length + g.blade_length + g.plate;
    engine.add_wall(box_plate(x0, x1, -0.5 * g.width - g.plate, -0.5 * g.width, g.side_height));
    engine.add_wall(box_plate(x0, x1, 0.5 * g.width, 0.5 * g.width + g.plate, g.side_height));
  }
  for (const auto& q : placed) engine.add_particle(q.centre, q.radius, 0);
  heap.generated = placed.size();
  // Settle until 99 % of the particles are slower than the rest speed (checked every 10 us; a few
  // rattlers or particles rolling off beyond the far plate need not hold the blade), or the cap.
  const double dt = settings.time_step;
  const long check = std::max(1L, std::lround(1e-5 / dt));
  const long most = std::lround(p.number("heap.settle_time") / dt);
  const long least = std::lround(p.number("heap.min_settle_time") / dt);
  const double rest = p.number("heap.rest_speed");
  for (long s = 1; s <= most; ++s) {
    engine.step();
    if (s % check != 0) continue;
    context.throw_if_cancelled();
    const auto& q = engine.particles();
    std::vector<double> speed2(q.size());
    for (std::size_t i = 0; i < q.size(); ++i) speed2[i] = q.vx[i] * q.vx[i] + q.vy[i] * q.vy[i] + q.vz[i] * q.vz[i];
    if (speed2.empty()) break;
    const auto percentile = speed2.begin() + static_cast<long>(0.99 * static_cast<double>(speed2.size() - 1));
    std::nth_element(speed2.begin(), percentile, speed2.end());
    heap.max_speed = std::sqrt(*percentile);
    if (s >= least && heap.max_speed < rest) break;
  }
  heap.settle_time = engine.time();
  heap.steps = engine.steps();
  heap.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return heap;
}

std::string heap_key(const sim::ParameterSet& p, std::uint64_t seed) {
  std::ostringstream key;
  key.precision(17);
  key << "seed=" << seed << ';';
  for (const auto& [name, value] : p.numbers()) {
    if (!blade_only(name)) key << name << '=' << value << ';';
  }
  for (const auto& [name, value] : p.texts()) {
    if (!blade_only(name)) key << name << '=' << value << ';';
  }
  return key.str();
}

// The blade's pass: `steps` steps of the engine; where skip.freeze is on, every check interval the
// settled particles far from the blade (ahead of its front or behind its rear) rest until touched.
// Returns the mean share of particles resting at the checks.
double spread(dem::Engine& engine, const sim::ParameterSet& p, const Geometry& g, long steps, const sim::TrialContext& context) {
  const double dt = engine.settings().time_step;
  const bool freeze = p.flag("skip.freeze");
  const double freeze_distance = p.number("skip.freeze_distance"), freeze_speed = p.number("skip.freeze_speed");
  const long check = std::max(1L, std::lround(p.number("skip.check_interval") / dt));
  double frozen_sum = 0.0;
  long frozen_checks = 0;
  std::vector<unsigned char> frozen;
  for (long s = 0; s < steps; ++s) {
    if (s % check == 0) {
      context.throw_if_cancelled();
      if (freeze) {
        const auto& q = engine.particles();
        // The blade's front where its motion (ramped or not) has taken it.
        const double front = g.x_start() + engine.walls()[kBladeWall].motion().offset(engine.time()).x;
        const double rear = front - g.blade_length;
        frozen.assign(q.size(), 0);
        for (std::size_t i = 0; i < q.size(); ++i) {
          const double away = q.x[i] > front ? q.x[i] - front : (q.x[i] < rear ? rear - q.x[i] : 0.0);
          const double v2 = q.vx[i] * q.vx[i] + q.vy[i] * q.vy[i] + q.vz[i] * q.vz[i];
          frozen[i] = away > freeze_distance && v2 < freeze_speed * freeze_speed;
        }
        engine.set_frozen(frozen);
        frozen_sum += static_cast<double>(engine.frozen_count()) / static_cast<double>(std::max<std::size_t>(1, q.size()));
        ++frozen_checks;
      }
    }
    engine.step();
  }
  return frozen_checks ? frozen_sum / static_cast<double>(frozen_checks) : 0.0;
}

class SpreadingScene final : public sim::Simulator {
 public:
  sim::TrialOutcome run(const sim::ParameterSet& p, const sim::TrialContext& context) override {
    const auto start = std::chrono::steady_clock::now();
    const Geometry g = geometry_of(p);
    const std::uint64_t heap_seed = context.seed_from_setting(p.integer("heap.seed"));
    bool reused = false;
    std::shared_ptr<const Heap> heap;
    // Trials of one run that share the powder, the heap seed and the geometry spread copies of one
    // heap, kept in the run's cache (a few heaps at a time).
    if (p.flag("heap.share") && context.cache != nullptr) {
      heap = context.cache->get<Heap>(heap_key(p, heap_seed), [&] { return build_heap(p, heap_seed, context); }, reused);
    } else {
      heap = std::make_shared<const Heap>(build_heap(p, heap_seed, context));
    }
    const auto blade_start = std::chrono::steady_clock::now();  // a trial that waited for its heap counts from here
    dem::Engine engine = heap->engine;  // this trial's copy
    // Snapshots of the spreading (the heap's build is shared between trials and has none).
    dem::attach_snapshots(engine, p, context);
    const std::size_t in_heap = engine.particles().size();
    // The resting rule is the trial's own (the heap may have been built for another trial).
    engine.set_wake_speed(p.flag("skip.freeze") ? p.number("skip.freeze_speed") : 0.0);

    // The blade of this trial: its relief, its vibration, its start now.
    const double u = p.number("u_tr");
    engine.replace_wall(kBladeWall, trial_blade(p, engine.time()));
    const double dt = engine.settings().time_step;
    const double travel = g.length + g.blade_length;  // until the rear has passed the far end
    // A ramp from rest costs the time of half its distance at u_tr.
    const double duration = (travel + p.number("blade.ramp")) / u + p.number("relax_time");
    const long steps = std::lround(duration / dt);
    // The grains resting on the substrate over the sample as the blade starts (within 5 % of their
    // radius of it), to say afterwards how far the bed's bottom slid.
    std::vector<SubstrateGrain> on_substrate;
    {
      const auto& q = engine.particles();
      for (std::size_t i = 0; i < q.size(); ++i) {
        if (g.over_sample(q.x[i], q.y[i]) && q.z[i] < 1.05 * q.radius[i]) on_substrate.push_back({static_cast<std::int64_t>(q.id[i]), q.x[i]});
      }
    }
    const double frozen_fraction = spread(engine, p, g, steps, context);

    // The layer: every particle whose centre lies over the sample rectangle.
    const auto& q = engine.particles();
    std::vector<LayerParticle> layer;
    std::vector<double> table;
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (!g.over_sample(q.x[i], q.y[i])) continue;
      layer.push_back({2.0 * q.radius[i], q.x[i], q.y[i], q.z[i]});
      table.insert(table.end(), {static_cast<double>(q.id[i]), 2.0 * q.radius[i], q.x[i], q.y[i], q.z[i]});
    }
    MetricSettings ms;
    ms.square = g.length;
    ms.width = g.width;
    ms.grid = p.number("measure.grid");
    ms.nominal_thickness = g.h_th;
    ms.density = p.number("material.density");
    const SurfaceMetrics m = surface_metrics(layer, ms);

    sim::TrialOutcome out;
    out.responses["LTD"] = m.ltd;
    out.responses["SCR"] = m.scr;
    out.responses["Sq"] = m.sq;
    out.responses["Sa"] = m.sa;
    out.responses["Ssk"] = m.ssk;
    out.responses["Sku"] = m.sku;
    out.responses["PD_tr"] = m.pd_tr;
    out.responses["PD_th"] = m.layer_mass / (ms.density * g.length * g.width * g.h_th);
    out.responses["mean_height"] = m.mean_height;
    const dem::Diagnostics d = engine.diagnostics();
    out.diagnostics["particles_generated"] = static_cast<double>(heap->generated);
    out.diagnostics["particles_in_heap"] = static_cast<double>(in_heap);
    out.diagnostics["particles_in_layer"] = static_cast<double>(layer.size());
    out.diagnostics["particles_left"] = static_cast<double>(q.size());
    double top = 0.0;
    long above = 0;
    for (const auto& l : layer) {
      top = std::max(top, l.z + 0.5 * l.diameter);
      above += l.z + 0.5 * l.diameter > g.h_th + 1e-6;
    }
    out.diagnostics["layer_top"] = top;  // the blade leaves nothing above h_th + A_vib but what rebounds
    out.diagnostics["particles_above_gap"] = static_cast<double>(above);
    out.diagnostics["heap_settle_time"] = heap->settle_time;
    out.diagnostics["heap_speed_p99"] = heap->max_speed;
    out.diagnostics["heap_steps"] = static_cast<double>(heap->steps);
    out.diagnostics["heap_reused"] = reused ? 1.0 : 0.0;
    out.diagnostics["heap_wall_time_s"] = reused ? 0.0 : heap->seconds;
    out.diagnostics["blade_steps"] = static_cast<double>(steps);
    out.diagnostics["time_step"] = dt;
    {
      // The step against the engine's conservative bound for cohesive contacts (contact.hpp): the
      // quick preset runs at 1.05 times it (1.5 at the earlier Gamma, checked then by halving its step; README).
      const double r_min = 0.5 * p.number("powder.d_min");
      const dem::Material particle = dem::material_of(p, "material"), steel = dem::material_of(p, "wall_material");
      out.diagnostics["cohesive_step_ratio"] =
          dt / std::min(dem::cohesive_time_step(r_min, particle, particle, dem::interaction_of(p, "contact")),
                        dem::cohesive_time_step(r_min, particle, steel, dem::interaction_of(p, "wall_contact")));
    }
    out.diagnostics["frozen_fraction"] = frozen_fraction;
    {
      std::vector<SubstrateGrain> end;
      end.reserve(q.size());
      for (std::size_t i = 0; i < q.size(); ++i) end.push_back({static_cast<std::int64_t>(q.id[i]), q.x[i]});
      // A grain counts as slid once it has moved a median diameter along the spreading direction.
      const SubstrateSlide slide = substrate_slide(on_substrate, std::move(end), 0.5 * g.length, p.number("powder.d50"));
      out.diagnostics["substrate_slide"] = slide.median;
      out.diagnostics["substrate_slid_fraction"] = slide.slid_fraction;
    }
    out.diagnostics["max_overlap_ratio"] = d.max_overlap_ratio;
    out.diagnostics["neighbour_builds"] = static_cast<double>(d.neighbour_builds);
    out.diagnostics["particles_crushed"] = static_cast<double>(d.crushed);
    const double wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.diagnostics["wall_time_s"] = wall_time;
    out.diagnostics["blade_wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - blade_start).count();
    const auto& t = engine.timings();
    out.notes["time_split"] = fmt::format("blade phase: neighbour {:.2f} s, contacts {:.2f} s, walls {:.2f} s, integration {:.2f} s",
                                          t.neighbour_s - heap->engine.timings().neighbour_s, t.contacts_s - heap->engine.timings().contacts_s,
                                          t.walls_s - heap->engine.timings().walls_s, t.integration_s - heap->engine.timings().integration_s);
    if (heap->max_speed >= p.number("heap.rest_speed")) {
      out.notes["heap"] = fmt::format("the heap had not come to rest after {:.3g} s (99 % of the particles slower than {:.3g} m/s)",
                                      heap->settle_time, heap->max_speed);
    }
    // The height map on a coarser grid for the store (the metrics used the fine one).
    MetricSettings coarse = ms;
    coarse.grid = p.number("measure.map_step");
    try {
      const GridShape shape = grid_shape(coarse);
      std::vector<double> map = height_map(layer, coarse);
      for (double& h : map) h = std::max(h, 0.0);
      out.artifacts.push_back(
          {"height_map", {static_cast<std::size_t>(shape.ny), static_cast<std::size_t>(shape.nx)}, std::move(map), "m", coarse.grid, {}, {}});
    } catch (const std::invalid_argument&) {
      out.notes["height_map"] = "measure.map_step does not divide the sample's sides; no height map stored";
    }
    dem::report_snapshots(engine, p, context, out);
    out.artifacts.push_back({"layer", {layer.size(), 5}, std::move(table), "m", 0.0, {"id", "diameter", "x", "y", "z"}, {"1", "m", "m", "m", "m"}});
    return out;
  }
};

// Presets: `standard` is the paper's scene; `quick` a smaller periodic strip of softer powder for
// a whole L27 in minutes; `fine` the paper's stiffer G (its Table 7) with a smaller step.
const std::vector<sim::ScenePreset>& presets() {
  static const std::vector<sim::ScenePreset> list = {
      {"quick",
       "0.4 mm x 0.2 mm strip periodic in y, 0.25 mm blade, dose 0.25 mm, heap dropped from a 0.6 mm box, G = 1 MPa, step 0.3 Rayleigh",
       "sample: {length: 0.4e-3, width: 0.2e-3, periodic_y: true}\n"
       "blade: {length: 0.25e-3}\n"
       "powder: {dose: 0.25e-3}\n"
       "heap: {build: fall, factory_height: 0.6e-3}\n"
       "material: {shear_modulus: 1.0e6}\n"
       "time_step_fraction: 0.3\n"
       "measure: {map_step: 2.0e-6}\n"},
      {"standard", "the paper's scene: 1 mm square, side plates, 1 mm blade, heap from the factory cube, G = 10 MPa", ""},
      {"fine", "the paper's scene at G = 150 MPa (its Table 7's middle value) and 0.15 of the Rayleigh time",
       "material: {shear_modulus: 1.5e8}\n"
       "time_step_fraction: 0.15\n"},
  };
  return list;
}

}  // namespace

GenerationBox generation_box(const sim::ParameterSet& p, double solid_volume) {
  const Geometry g = geometry_of(p);
  GenerationBox box{{-0.5 * g.length, -0.5 * g.width, 0.0}, {0.5 * g.length, 0.5 * g.width, 0.0}};
  // The box covers `heap.footprint` of the sample's length from its start end (the blade's side);
  // all of it by default, as the paper's factory cube does.
  const double footprint = p.number("heap.footprint");
  if (footprint < 1.0) box.high.x = box.low.x + footprint * g.length;
  if (p.text("heap.build") == "fall") {
    // The paper's factory: a box above the sample from the plates' top, `factory_height` tall.
    box.low.z = g.h_th;
    box.high.z = g.h_th + p.number("heap.factory_height");
  } else {
    // Compact: from the substrate, as tall as the fill fraction asks, so the fall is short.
    box.high.z = solid_volume / (p.number("heap.fill_fraction") * (box.high.x - box.low.x) * g.width);
  }
  return box;
}

SubstrateSlide substrate_slide(const std::vector<SubstrateGrain>& before, std::vector<SubstrateGrain> end, double far_end,
                               double threshold) {
  std::sort(end.begin(), end.end(), [](const SubstrateGrain& a, const SubstrateGrain& b) { return a.id < b.id; });
  std::vector<double> moved;
  moved.reserve(before.size());
  std::size_t slid = 0;
  for (const SubstrateGrain& g : before) {
    const auto at = std::lower_bound(end.begin(), end.end(), g.id, [](const SubstrateGrain& a, std::int64_t id) { return a.id < id; });
    const bool kept = at != end.end() && at->id == g.id;
    const double dx = (kept ? at->x : std::max(far_end, g.x)) - g.x;
    slid += !kept || dx > threshold;
    moved.push_back(dx);
  }
  SubstrateSlide out;
  out.grains = before.size();
  if (moved.empty()) return out;
  // The median of an even count: the mean of the middle two.
  const std::size_t half = moved.size() / 2;
  std::nth_element(moved.begin(), moved.begin() + static_cast<std::ptrdiff_t>(half), moved.end());
  double median = moved[half];
  if (moved.size() % 2 == 0) median = 0.5 * (median + *std::max_element(moved.begin(), moved.begin() + static_cast<std::ptrdiff_t>(half)));
  out.median = median;
  out.slid_fraction = static_cast<double>(slid) / static_cast<double>(moved.size());
  return out;
}

double spreading_cost(const sim::ParameterSet& p) {
  double particles = static_cast<double>(p.integer("powder.count"));
  if (particles <= 0.0) {
    // As many as the dose asks: its volume over the mean particle volume of the size distribution
    // (a fixed sample of it, so the estimate depends on the parameters alone).
    sim::ParameterSet sample = p;
    sample.set_number("powder.count", 4000.0);
    std::mt19937_64 random(1);
    double volume = 0.0;
    for (const double r : dem::sample_radii(sample, "powder", random)) volume += 4.0 / 3.0 * kPi * r * r * r;
    particles = p.number("sample.length") * p.number("sample.width") * p.number("powder.dose") / (volume / 4000.0);
  }
  const double travel_time =
      (p.number("sample.length") + p.number("blade.length") + p.number("blade.ramp")) / p.number("u_tr") + p.number("relax_time");
  const double time_step = p.number("time_step_fraction") * dem::rayleigh_time(0.5 * p.number("powder.d_min"), dem::material_of(p, "material"));
  return particles * travel_time / time_step;
}

sim::EngineInfo engine_info() {
  sim::EngineInfo info;
  info.kind = "dem.spreading";
  info.summary = "DEM powder spreading with a vibrating doctor blade (seed 002): layer thickness, coverage, roughness, packing";
  info.presets = presets();
  info.scene = sim::object_field("scene", {
      dem::output_fields(),
      sim::choice_field("fidelity", {"quick", "standard", "fine"},
                        "preset filling the keys not given: quick (a strip, minutes for an L27), standard (the paper), fine (stiffer, smaller step)")
          .def(std::string("standard")),
      sim::quantity_field("u_tr", Dimension::Velocity, "m/s", "blade translational speed").above(0.0).at_most(10.0).def(0.05),
      sim::quantity_field("f_vib", Dimension::Frequency, "Hz", "blade vertical vibration frequency (0: none)").at_least(0.0).at_most(1e6).def(0.0),
      sim::quantity_field("A_vib", Dimension::Length, "um",
                          "vibration amplitude, peak to peak: the blade bottom moves between h_th and h_th + A_vib")
          .at_least(0.0).at_most(1e-3).def(0.0),
      sim::quantity_field("theta_rel", Dimension::Angle, "deg", "blade relief angle").at_least(0.0).below(60.0 * kDeg).def(0.0),
      sim::quantity_field("h_th", Dimension::Length, "um", "blade gap above the substrate (nominal layer thickness); the end plates are as high")
          .above(0.0).at_most(1e-2).def(100e-6),
      sim::object_field("sample", {
          sim::quantity_field("length", Dimension::Length, "mm", "sample length along the spreading direction x").above(0.0).at_most(0.1).def(1e-3),
          sim::quantity_field("width", Dimension::Length, "mm", "sample width along y").above(0.0).at_most(0.1).def(1e-3),
          sim::boolean_field("periodic_y", "periodic in y instead of side plates (a strip of a wider bed)").def(0.0),
      }, "the sample rectangle, centred at the origin"),
      sim::object_field("plates", {
          sim::quantity_field("thickness", Dimension::Length, "um", "thickness of the border plates").above(0.0).def(50e-6),
          sim::quantity_field("side_height", Dimension::Length, "mm", "height of the side plates (the end plates are h_th high)").above(0.0).def(1e-3),
      }, "the four border plates (steel)"),
      sim::object_field("blade", {
          sim::quantity_field("length", Dimension::Length, "mm", "blade length along x").above(0.0).def(1e-3),
          sim::quantity_field("height", Dimension::Length, "mm", "blade height").above(0.0).def(1e-3),
          sim::quantity_field("flat", Dimension::Length, "um", "flat strip behind the front before the relief face").above(0.0).def(100e-6),
          sim::quantity_field("ramp", Dimension::Length, "mm",
                              "distance over which the blade speeds up from rest to u_tr at a constant acceleration (0: at u_tr from the start, the paper's)")
              .at_least(0.0).def(0.0),
      }, "the doctor blade (steel), front face over the start end of the sample"),
      dem::powder_fields("powder", 0.0, 0.0, "particles generated (0: as many as the dose asks)",
                         {sim::quantity_field("dose", Dimension::Length, "um",
                                              "solid volume generated per sample area (20 000 particles of the default powder on 1 mm2 are 375 um)")
                              .above(0.0).at_most(0.1).def(300e-6)},
                         "the alumina powder (seed 002: lognormal fitted to D10 8.2, D50 21, D90 47.5 um, truncated to 5-75 um)"),
      sim::object_field("heap", {
          sim::choice_field("build", {"fall", "compact"},
                            "fall: generated in a box above the plates (the paper's factory cube) and dropped; compact: generated "
                            "from the substrate up at the fill fraction, so the fall is short")
              .def(std::string("fall")),
          sim::quantity_field("factory_height", Dimension::Length, "mm", "height of the generation box for fall").above(0.0).def(1e-3),
          sim::real_field("footprint", "share of the sample's length, from its start end, over which the powder is generated (1: all of it, "
                                       "the paper's factory cube; less: a heap in front of the blade on a bare far part)")
              .above(0.0)
              .at_most(1.0)
              .def(1.0),
          sim::real_field("fill_fraction", "solid fraction of the generation box for compact").above(0.0).at_most(0.45).def(0.3),
          sim::quantity_field("rest_speed", Dimension::Velocity, "mm/s", "the heap is settled when 99 % of the particles are slower").above(0.0).def(5e-3),
          sim::quantity_field("min_settle_time", Dimension::Time, "ms", "settle at least this long").at_least(0.0).def(1e-3),
          sim::quantity_field("settle_time", Dimension::Time, "ms", "settle at most this long").above(0.0).def(40e-3),
          sim::integer_field("seed", "random seed of the powder: 0 the run's (from the plan's seed; the trials of a replicate share one heap, "
                                     "replicates spread independent ones), -1 a new heap every trial, N > 0 this heap in every run")
              .at_least(-1)
              .def(0.0),
          sim::boolean_field("share", "build a heap once and copy it for every trial that shares powder, seed and geometry").def(1.0),
      }, "how the heap in front of the blade is made"),
      dem::material_fields("material", 3820.0, 1e7, 0.3, "particle material (alumina at the paper's reduced G; E = 2 G (1 + nu))"),
      dem::material_fields("wall_material", 8000.0, 193e9 / (2.0 * 1.275), 0.275, "substrate, plates and blade (steel 304: E = 193 GPa)"),
      dem::interaction_fields("contact", 0.5, 0.34, 0.05,
                              "particle-particle contact (Gamma 2e-4 J/m2: calibrated against the measured 25.8 deg angle of repose, scenes/repose_large.yaml)", 2e-4),
      dem::interaction_fields("wall_contact", 0.52, 0.2, 0.05, "particle-steel contact (Gamma 5e-5 J/m2, as held in the repose calibration)", 5e-5),
      sim::real_field("time_step_fraction", "time step as a fraction of the Rayleigh time of the smallest particle (d_min)").above(0.0).at_most(1.0).def(0.2),
      sim::quantity_field("skin", Dimension::Length, "um", "Verlet skin of the neighbour list").above(0.0).def(2e-6),
      sim::quantity_field("wall_skin", Dimension::Length, "um",
                          "how far a wall moves before its contact candidates are found again (the vibrating blade)")
          .above(0.0).def(5e-6),
      sim::boolean_field("air_drag", "Schiller-Naumann drag in still air (off: no drag term is evaluated)").def(0.0),
      sim::integer_field("threads", "threads for the engine (a plan runs trials in parallel already)").at_least(1).at_most(256).def(1.0).neutral(),
      sim::quantity_field("relax_time", Dimension::Time, "ms", "simulated time after the blade's rear has passed the far end").at_least(0.0).def(1e-3),
      sim::object_field("skip", {
          sim::boolean_field("freeze",
                             "rest settled particles far from the blade (not integrated, no pair of two resting ones evaluated); a moving "
                             "particle that touches one, or one pressed into it, wakes it. Off: on the quick strip it saved nothing and moved "
                             "SCR by a point (README)")
              .def(0.0),
          sim::quantity_field("freeze_distance", Dimension::Length, "um", "distance along x from the blade beyond which particles may rest").above(0.0).def(200e-6),
          sim::quantity_field("freeze_speed", Dimension::Velocity, "mm/s", "particles slower than this may rest").above(0.0).def(1e-3),
          sim::quantity_field("check_interval", Dimension::Time, "ms", "how often resting particles are chosen").above(0.0).def(0.1e-3),
          sim::boolean_field("remove_spilled", "remove particles pushed over the far plate once clear of it (off: they stay on the substrate beyond)").def(1.0),
      }, "work the scene does not need"),
      sim::object_field("measure", {
          sim::quantity_field("grid", Dimension::Length, "um", "grid step of the surface metrics").above(0.0).def(1e-6),
          sim::quantity_field("map_step", Dimension::Length, "um", "grid step of the height map kept in the store").above(0.0).def(4e-6),
      }, "the layer's metrics"),
  }, "settings of dem.spreading");
  info.responses = {
      {"LTD", Dimension::Length, "layer thickness deviation: mean surface height minus h_th"},
      {"SCR", Dimension::Dimensionless, "surface coverage ratio (covered grid nodes / all nodes)", 0.0, 1.0},
      {"Sq", Dimension::Length, "root-mean-square areal roughness"},
      {"PD_tr", Dimension::Dimensionless, "true packing density of the layer (particle volume / area x mean height)", 0.0, 1.0},
      {"Sa", Dimension::Length, "arithmetic mean areal height deviation"},
      {"Ssk", Dimension::Dimensionless, "areal skewness"},
      {"Sku", Dimension::Dimensionless, "areal kurtosis"},
      {"PD_th", Dimension::Dimensionless, "theoretical packing density (particle volume / area x h_th)", 0.0, 1.0},
      {"mean_height", Dimension::Length, "mean surface height of the layer"},
  };
  info.check = [](const sim::ParameterSet& p) {
    dem::check_powder(p, "powder");
    dem::check_rest_speed_in_air(p, "powder", "material", "heap.rest_speed");
    dem::check_interaction(p, "contact");
    dem::check_interaction(p, "wall_contact");
    const double d_max = p.number("powder.d_max");
    if (p.flag("sample.periodic_y") && p.number("sample.width") < 2.0 * d_max) {
      throw sim::InvalidParameters("a periodic sample.width must be at least twice powder.d_max");
    }
    if (p.number("blade.flat") > p.number("blade.length")) throw sim::InvalidParameters("blade.flat is longer than blade.length");
    const double rise = (p.number("blade.length") - p.number("blade.flat")) * std::tan(p.number("theta_rel"));
    if (rise >= p.number("blade.height")) throw sim::InvalidParameters("theta_rel: the relief face would cut through the blade's top");
    if (p.number("h_th") < p.number("powder.d_min")) throw sim::InvalidParameters("h_th is below the smallest particle: no layer can form");
    if (p.number("measure.grid") > 0.1 * p.number("sample.width")) throw sim::InvalidParameters("measure.grid is coarser than a tenth of the sample");
  };
  info.make = [] { return std::make_unique<SpreadingScene>(); };
  info.cost = spreading_cost;
  // Measured 2026-12-18 on the 2-core machine of this project's runs: the quick L27's 27 trials took
  // 513 s of trial time for 5.17e9 particle-steps (doe plan --estimate --from DIR gives a run's own).
  info.seconds_per_cost = 1.0e-7;
  info.commands = {metrics_command()};
  return info;
}

}  // namespace ptdoe::dem_spreading
