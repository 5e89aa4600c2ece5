#pragma once
// The `compaction.mc` engine: scene schema, parameter checks and one trial.

#include "ptdoe/compaction_mc/profiles.hpp"
#include "ptdoe/sim/simulator.hpp"

namespace ptdoe::compaction_mc {

sim::EngineInfo engine_info();

// The walk settings and contact statistics a resolved scene describes (throws InvalidParameters
// naming the key for an impossible combination).
struct Scene {
  WalkSettings settings;
  CumulativeCurve feret;
  CumulativeCurve filament;
  double applied_load = 0.0;  // N
  double voidage = 0.0;
  double internal_friction = 0.0;
  long walks = 0;
  double target_error = 0.0;
  long max_walks = 0;
  long particle_pool = 0;  // pre-drawn particle responses (0: draw at every particle)
  int threads = 1;
};
Scene scene_from(const sim::ParameterSet& parameters);

// Runs walks until `scene.walks` are done or, with a target error, until the bottom fraction's
// standard error is at most the target (doubling the walks, up to max_walks).
struct RunResult {
  Tally tally;
  Summary summary;
  double seconds = 0.0;       // wall time, drawing the pool included
  double pool_seconds = 0.0;  // of which drawing the pool
};
RunResult run_scene(const Scene& scene, std::uint64_t seed, const sim::TrialContext* context = nullptr);

}  // namespace ptdoe::compaction_mc
