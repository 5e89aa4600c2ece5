#pragma once
// The `doe` subcommands as library functions (the executable only parses the command line).
// Each returns the process exit status and throws on errors, which the caller prints.

#include <atomic>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ptdoe/doe/dispatcher.hpp"
#include "ptdoe/stats/csv.hpp"

namespace ptdoe::doe {

// Exit statuses (the README's table): 0 success.
inline constexpr int kExitError = 1;         // an error, printed: bad plan or file, unreadable store, ...
inline constexpr int kExitUsage = 2;         // a mistake on the command line: unknown command or option, bad value
inline constexpr int kExitTrialsFailed = 3;  // the run finished but some trials failed
inline constexpr int kExitInterrupted = 130;

// A mistake in how a command was called (options that do not go together, a value an option
// cannot take); the caller exits with kExitUsage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `fidelity` (empty: the plan's own) selects an engine's fidelity preset in plan, run, sim and calibrate;
// `replicates` (0: the plan's own) the number of replicates in plan and run.
int command_plan(const std::string& plan_path, bool csv, std::ostream& out, const std::string& fidelity = "", int replicates = 0);
// A part of a plan run on its own (an array task of a batch scheduler): `shard` "K/N" or `trials`
// "1-9,12" (at most one), written to its own store under DIR/shards/ that `doe merge DIR` gathers.
struct ShardChoice {
  std::string shard;
  std::string trials;
};
// The plan's trials with the engine's cost estimate and the predicted seconds of each (the
// engine's measured rate, or with `from_dir` the rate of that run's finished trials: wall time over
// cost), their total, and the wall time on `jobs` workers handed the most costly trial first.
int command_estimate(const std::string& plan_path, const std::string& from_dir, int jobs, bool csv, std::ostream& out,
                     const std::string& fidelity = "", int replicates = 0);
int command_run(const std::string& plan_path, const std::string& dir, const RunOptions& options,
                const std::atomic<bool>& stop, std::ostream& out, const std::string& fidelity = "", const ShardChoice& part = {},
                int replicates = 0);
// Gathers the shard stores under DIR/shards/ into DIR/results.h5: refuses shards of another plan
// (hash) before writing anything, takes every trial not yet done in the store (a done record over a
// failed one), reports what is failed or missing with the commands that finish it; running it
// again adds nothing. Exit status 0 when every trial is done, kExitTrialsFailed otherwise.
int command_merge(const std::string& dir, std::ostream& out);
int command_status(const std::string& dir, std::ostream& out);
// CSV (responses in the plan's units), or with `table` an aligned table for reading.
// `units`: the CSV header names each factor's and response's unit ("height [mm]"), as the table does.
int command_export(const std::string& dir, bool table, bool units, std::ostream& out);
int command_schema(const std::string& simulator, std::ostream& out);

// Where an analysis reads its data: a run directory, or a CSV table with the plan it follows.
struct AnalysisSourceOptions {
  std::string dir;
  std::string csv;
  std::string plan;
  bool coded = false;  // regression on coded predictors whatever the plan says
};
int command_analyze(const AnalysisSourceOptions& source, const std::string& json_path, std::ostream& out);
int command_report(const AnalysisSourceOptions& source, const std::string& out_dir, std::ostream& out);
// A scene file (`simulator:`, `scene:` as a plan's scene: follows, optionally `seed:`) checked
// against its engine's schema; throws sim::ValidationError naming file, line and key.
struct LoadedScene {
  std::string kind;
  const sim::EngineInfo* engine = nullptr;
  YAML::Node scene;
  sim::ParameterSet parameters;
  std::uint64_t seed = 1;
};
LoadedScene parse_scene(const std::string& text, const std::string& file, const std::string& fidelity = "");

// Runs one scene outside a plan: a YAML file with `simulator:`, `scene:` (the schema a plan's
// scene: follows) and optionally `seed:`; prints the responses and diagnostics. With
// `artifacts_dir`, every array the trial made (the drum's angle history, a layer's height map) is
// written there as NAME.csv, what a plan's store would keep, so that a long run's record can be
// read again without running it again.
int command_sim(const std::string& scene_path, const std::string& json_path, const std::atomic<bool>& stop, std::ostream& out,
                const std::string& fidelity = "", const std::string& artifacts_dir = "");
// One artifact as CSV: a table (with column names) under a header of names and units; a map on a
// grid as a matrix whose first row holds the columns' x and first column the rows' y (metres); any
// other array as rows of its first dimension (header value_1 ...).
void write_artifact_csv(const sim::Artifact& artifact, std::ostream& out);
int command_confirm(const std::string& dir, const std::atomic<bool>& stop, std::ostream& out);
// Sets scene parameters so that engine responses reach targets (the work of adhesion that
// reproduces a measured angle of repose; two surface energies against a repose and an avalanche
// angle). One parameter against one response: regula falsi (Illinois) on a bracket whose ends give
// responses on either side of the target. Several parameters against as many responses or more:
// a quadratic surface per response fitted to a face-centred central composite design in the box
// --low .. --high, refined `rounds` times in a box half as wide about the point the surfaces
// predict, and a run there to check it. Every point is the mean of `seeds` runs. A parameter is set
// in every scene; a response comes from the scene that gives it ("FILE:NAME" where several do).
// Values are typed with units ("0.05 J/m2", "25.8 deg"); plain numbers are SI.
struct CalibrateOptions {
  std::vector<std::string> scene_paths;
  std::vector<std::string> parameters;  // numeric scene keys, dotted ("contact.work_of_adhesion")
  std::vector<std::string> lows, highs;  // one each per parameter, in its order
  std::vector<std::string> responses;    // "NAME" or "FILE:NAME"
  std::vector<std::string> targets;      // one per response
  std::vector<std::string> tolerances;   // per parameter: the bracket (box) width at which to stop; default 1e-3 of --low .. --high
  int seeds = 1;
  std::vector<std::string> scene_seeds;  // "FILE:N": that scene's runs a point (overrides seeds)
  int jobs = 0;  // runs at once (0: one per processor core); the answer does not depend on it
  int max_runs = 0;  // most points evaluated (0: 20 for one parameter, no limit but the rounds for several)
  int rounds = 3;    // designs of the response surface, each in a box half as wide as the last
  std::string json_path;
  std::string fidelity;  // empty: the scene's own
  std::string journal_path;  // every finished run appended; runs already there taken from it (empty: none)
};
int command_calibrate(const CalibrateOptions& options, const std::atomic<bool>& stop, std::ostream& out);

}  // namespace ptdoe::doe
