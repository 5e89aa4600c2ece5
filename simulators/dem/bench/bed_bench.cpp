// Speed of the DEM engine on the settled alumina bed of the LIGGGHTS baseline
// (../shared/reference/liggghts_baseline/bed_nocoh.txt): 20 000 spheres, the baseline's time step,
// skin and materials; prints million particle-steps per second and where the time goes.
// Usage: dem_bed_bench [BED_FILE] [STEPS] [THREADS] [COHESION] [SORT_EVERY] [SHUFFLE]
// (COHESION: a number > 0 is JKR's work of adhesion Gamma in J/m2, sjkr=K the simplified JKR of
// LIGGGHTS with cohesion energy density K in J/m3; SORT_EVERY: neighbour builds between spatial
// sorts, 0 none, default 10; SHUFFLE 1: the particles are added in random order). Options
// anywhere after the positional arguments: friction=MU and rolling=MU_R replace the baseline's
// 0.34 and 0.05; rolling_model=NAME picks the rolling model (cdt, the default; epsd2, LIGGGHTS's
// spring, the baseline's own; edem); report=N prints the kinetic energy and the contacts per
// particle every N steps; near=F the near lists' skin as a fraction of the skin (0: the whole
// list each step; EngineSettings::near_skin_fraction).
// The box is periodic in y as in the baseline.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "ptdoe/dem/engine.hpp"
#include "ptdoe/dem/packing.hpp"

using namespace ptdoe::dem;

int main(int argc, char** argv_in) {
  // key=value options out of the way of the positional arguments.
  std::vector<char*> positional{argv_in[0]};
  double friction = 0.34, rolling = 0.05;
  Rolling rolling_model = Rolling::cdt;
  long report = 0;
  double near_fraction = EngineSettings{}.near_skin_fraction;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv_in[a];
    if (arg.rfind("friction=", 0) == 0) friction = std::stod(arg.substr(9));
    else if (arg.rfind("rolling=", 0) == 0) rolling = std::stod(arg.substr(8));
    else if (arg.rfind("report=", 0) == 0) report = std::stol(arg.substr(7));
    else if (arg.rfind("near=", 0) == 0) near_fraction = std::stod(arg.substr(5));
    else if (arg.rfind("rolling_model=", 0) == 0) {
      const std::string name = arg.substr(14);
      if (name == "cdt") rolling_model = Rolling::cdt;
      else if (name == "epsd2") rolling_model = Rolling::epsd2;
      else if (name == "edem") rolling_model = Rolling::edem;
      else {
        std::fprintf(stderr, "rolling_model is cdt, epsd2 or edem, not '%s'\n", name.c_str());
        return 2;
      }
    }
    else positional.push_back(argv_in[a]);
  }
  argc = static_cast<int>(positional.size());
  char** argv = positional.data();
  const std::string file = argc > 1 && argv[1][0] != '\0' ? argv[1] : std::string(PTDOE_SHARED_DIR) + "/reference/liggghts_baseline/bed_nocoh.txt";
  const long steps = argc > 2 ? std::stol(argv[2]) : 2000;
  const int threads = argc > 3 ? std::stoi(argv[3]) : 1;
  const std::string cohesion = argc > 4 ? argv[4] : "0";
  const bool simplified = cohesion.rfind("sjkr=", 0) == 0;
  const double gamma = simplified ? 0.0 : std::stod(cohesion);
  const double energy_density = simplified ? std::stod(cohesion.substr(5)) : 0.0;
  const int sort_every = argc > 5 ? std::stoi(argv[5]) : 10;
  const bool shuffle = argc > 6 && std::stoi(argv[6]) != 0;
  EngineSettings settings;
  settings.sort_every = sort_every;
  settings.threads = threads;
  settings.time_step = 3.317e-8;
  settings.skin = 2e-6;
  settings.near_skin_fraction = near_fraction;
  settings.diagnostics_every = 0;
  settings.periodic_y = true;
  settings.period_low_y = 0.0;
  settings.period_high_y = 0.001;
  const Material alumina{3820.0, 2.6e7, 0.3};
  Interaction pair = gamma > 0.0            ? jkr_interaction(0.5, friction, rolling, gamma)
                     : energy_density > 0.0 ? sjkr_interaction(0.5, friction, rolling, energy_density)
                                            : hertz_interaction(0.5, friction, rolling);
  pair.rolling = rolling == 0.0 ? Rolling::none : rolling_model;
  Engine engine({alumina}, {{pair}}, settings);
  for (const auto& [point, normal] : std::vector<std::pair<Vec3, Vec3>>{{{0, 0, 0}, {0, 0, 1}}, {{0, 0, 0.0012}, {0, 0, -1}},
                                                                         {{0, 0, 0}, {1, 0, 0}}, {{0.001, 0, 0}, {-1, 0, 0}}}) {
    Wall wall = Wall::plane(point, normal);
    wall.material = 0;
    engine.add_wall(wall);
  }
  DumpState bed = read_liggghts_dump(file);
  if (shuffle) {
    // In random order, as a scene's own insertion leaves them (LIGGGHTS's dump comes sorted in space).
    std::mt19937_64 random(1);
    for (std::size_t i = bed.placements.size() - 1; i > 0; --i) {
      const std::size_t j = std::uniform_int_distribution<std::size_t>(0, i)(random);
      std::swap(bed.placements[i], bed.placements[j]);
      std::swap(bed.velocities[i], bed.velocities[j]);
    }
  }
  for (std::size_t i = 0; i < bed.placements.size(); ++i) engine.add_particle(bed.placements[i].centre, bed.placements[i].radius, 0, bed.velocities[i]);
  engine.step();  // first neighbour build outside the timing
  const auto start = std::chrono::steady_clock::now();
  for (long done = 0; done < steps;) {
    const long chunk = report > 0 ? std::min(report, steps - done) : steps - done;
    engine.run(chunk);
    done += chunk;
    if (report > 0) {
      const auto now = engine.diagnostics();
      std::printf("step %ld: kinetic energy %.4e J, contacts %.4f per particle\n", done, now.kinetic_energy,
                  2.0 * static_cast<double>(now.contacts) / static_cast<double>(now.particles));
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto d = engine.diagnostics();
  const auto& t = engine.timings();
  const double total = t.neighbour_s + t.contacts_s + t.walls_s + t.integration_s;
  std::printf("particles %zu, steps %ld, contacts %zu (%.2f per particle), listed pairs %zu, neighbour builds %ld, near lists taken %ld "
              "(%zu pairs at the last)\n",
              d.particles, steps, d.contacts, 2.0 * static_cast<double>(d.contacts) / static_cast<double>(d.particles), engine.neighbour_pairs(),
              d.neighbour_builds, d.near_takes, d.near_pairs);
  std::printf("wall time %.3f s: %.3f million particle-steps per second (%d thread%s, spatial sort every %d builds)\n", seconds,
              static_cast<double>(d.particles) * static_cast<double>(steps) / seconds / 1e6, threads, threads > 1 ? "s" : "", sort_every);
  std::printf("split: neighbour %.1f%%, contacts %.1f%%, walls %.1f%%, integration %.1f%%\n", 100 * t.neighbour_s / total,
              100 * t.contacts_s / total, 100 * t.walls_s / total, 100 * t.integration_s / total);
  // FNV-1a over the final positions and velocities by particle id: a kernel change that should not
  // alter any arithmetic must leave it unchanged (with the same thread count and build flags).
  const auto& q = engine.particles();
  std::vector<std::size_t> by_id(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) by_id[i] = i;
  std::sort(by_id.begin(), by_id.end(), [&](std::size_t a, std::size_t b) { return q.id[a] < q.id[b]; });
  std::uint64_t hash = 1469598103934665603ull;
  for (const std::size_t i : by_id) {
    for (const double v : {q.x[i], q.y[i], q.z[i], q.vx[i], q.vy[i], q.vz[i], q.wx[i], q.wy[i], q.wz[i]}) {
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      for (int b = 0; b < 8; ++b) hash = (hash ^ ((bits >> (8 * b)) & 0xffu)) * 1099511628211ull;
    }
  }
  std::printf("state hash %016llx\n", static_cast<unsigned long long>(hash));
  return 0;
}
