#pragma once
// The interface between the DoE driver and an engine. Engines know nothing of plans or
// statistics: they receive resolved SI parameters and a seed, and return named SI responses.

#include <atomic>
#include <filesystem>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "ptdoe/sim/schema.hpp"
#include "ptdoe/sim/shared_cache.hpp"
#include "ptdoe/sim/units.hpp"

namespace ptdoe::sim {

// A response an engine can return, with its physical dimension (values are SI).
struct ResponseSpec {
  std::string name;
  Dimension dimension = Dimension::Dimensionless;
  std::string doc;
  // The range the response cannot leave (SI), where it has one (a fraction's 0..1): the analysis
  // flags predictions beyond it.
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

// Raised by an engine for a parameter combination it cannot simulate (before or during a trial).
class InvalidParameters : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Raised when a trial stops because the user interrupted the run.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

struct TrialContext {
  int trial = 0;            // 1-based trial number within the plan
  std::uint64_t seed = 0;   // deterministic per trial, independent of scheduling
  const std::atomic<bool>* cancel = nullptr;
  // Shared by every trial of one replicate of a plan, so that what the trials should have in common
  // (the spreading scene's heap: common random numbers) follows the plan's seed and differs between
  // replicates. 0 outside a plan: engines then take `seed`.
  std::uint64_t shared_seed = 0;
  // What the trials of this run share, owned by whoever runs them (the evaluator); nullptr: nothing
  // is shared and every trial builds what it needs itself (the same bits either way).
  SharedCache* cache = nullptr;
  // Where files a trial writes beside the store go (a DEM scene's snapshots): the run's directory
  // in a plan; empty, the current directory (`doe sim`).
  std::filesystem::path output_dir;
  std::uint64_t common_seed() const { return shared_seed != 0 ? shared_seed : seed; }
  // A scene's `seed` key as the scenes read it: N > 0 that seed in every run, 0 the run's (the
  // trials of a replicate share it: common random numbers), -1 the trial's own.
  std::uint64_t seed_from_setting(long setting) const {
    if (setting > 0) return static_cast<std::uint64_t>(setting);
    return setting == 0 ? common_seed() : seed;
  }
  bool cancelled() const { return cancel != nullptr && cancel->load(std::memory_order_relaxed); }
  void throw_if_cancelled() const {
    if (cancelled()) throw Cancelled();
  }
};

// A named array an engine keeps for the result store (a height map, final positions).
struct Artifact {
  std::string name;
  std::vector<std::size_t> shape;
  std::vector<double> values;  // row-major
  std::string unit;            // SI unit of the values
  // A map on a regular grid (shape rows x columns, a height field): the grid's spacing in metres, so
  // that the report draws it as an image; 0 for any other array.
  double grid_step = 0.0;
  // A table (shape rows x columns): each column's name and SI unit, stored as attributes so that
  // the dataset reads without this program; empty for a map or where not given.
  std::vector<std::string> column_names;
  std::vector<std::string> column_units;
};

struct TrialOutcome {
  std::map<std::string, double> responses;    // SI values
  std::map<std::string, double> diagnostics;  // steps, energies, counts
  std::map<std::string, std::string> notes;   // textual diagnostics (method used, warnings)
  // Responses whose value stands in for one the scene could not measure (a heap whose column
  // stood: 90 deg for its flank), the reason in `notes`: a mean over seeds or a fitted surface must
  // not take them for measurements.
  std::set<std::string> stand_ins;
  std::vector<Artifact> artifacts;
};

class Simulator {
 public:
  virtual ~Simulator() = default;
  virtual TrialOutcome run(const ParameterSet& parameters, const TrialContext& context) = 0;
};

// A command an engine adds to `doe` (the spreading engine's `doe metrics`), its options declared as
// data so that the driver builds the command line without knowing the engine.
struct CommandOption {
  std::string name;           // "--grid-um", or a positional argument in capitals ("LAYER")
  std::string help;
  std::string default_value;  // passed when the option is not given; empty: absent
  bool positive_number = false;  // the driver refuses anything but a number above 0
  bool required = false;
};

// Raised by an engine's command for a value its options cannot take: a mistake on the command line.
class CommandLineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct EngineCommand {
  std::string name;
  std::string summary;
  std::vector<CommandOption> options;
  // The values by option name (those given, and the defaults); returns the exit status.
  std::function<int(const std::map<std::string, std::string>& values, std::ostream& out)> run;
};

// What the registry knows of an engine kind.
// A named set of scene values (a fidelity level): chosen by the scene's `fidelity` key, it fills
// the keys the scene does not set itself. `yaml` is a mapping shaped like the scene.
struct ScenePreset {
  std::string name;
  std::string doc;
  std::string yaml;
};

struct EngineInfo {
  std::string kind;     // the plan's `simulator` value, e.g. "compaction.janssen"
  std::string summary;  // one line for `doe schema`
  Field scene;          // every parameter; each numeric one can be a plan factor
  // Fidelity presets; when present the scene declares a choice `fidelity` naming one of them.
  std::vector<ScenePreset> presets;
  std::vector<ResponseSpec> responses;
  // Checks a whole parameter set (combinations the per-key ranges cannot express); throws
  // InvalidParameters with a sentence naming the keys. May be empty.
  std::function<void(const ParameterSet&)> check;
  // Creates an engine instance for one trial; empty for a kind that is declared (its schema can
  // be planned against) but whose engine is not built yet.
  std::function<std::unique_ptr<Simulator>()> make;
  // A trial's cost relative to others of the engine (particles x steps, walks x steps): the
  // evaluator starts the most costly first. May be empty (every trial alike).
  std::function<double(const ParameterSet&)> cost;
  // Seconds of one core per unit of `cost`, as measured on a reference machine (the engine's page
  // says which): `doe plan --estimate` turns costs into times with it. 0: not measured.
  double seconds_per_cost = 0.0;
  // Commands of its own that `doe` offers beside the generic ones.
  std::vector<EngineCommand> commands;
  std::string unavailable_reason;  // why `make` is empty
};

// The scene with the chosen preset's values under it (explicit keys win, nested maps merged):
// `override_name`, when not empty, replaces the scene's own `fidelity`. Without presets the scene
// is returned unchanged, and an `override_name` is reported in `d` (path "--fidelity"). An unknown preset name is reported in `d` at the scene's fidelity key.
YAML::Node with_preset(const EngineInfo& engine, const YAML::Node& scene, const std::string& override_name, Diagnostics& d,
                       const std::string& path);

// The per-trial seed: a SplitMix64 mix of the plan seed and the trial number, so that a trial's
// random stream depends on nothing but these two (not on the thread that runs it).
std::uint64_t trial_seed(std::uint64_t plan_seed, int trial);
// The seed the trials of one replicate (1-based) share: another SplitMix64 stream of the plan seed
// (a different mixing constant from the trials', so it does not repeat one of theirs: a test checks
// thousands), never 0.
std::uint64_t replicate_seed(std::uint64_t plan_seed, int replicate);

}  // namespace ptdoe::sim
