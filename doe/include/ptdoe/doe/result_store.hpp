#pragma once
// The result store: one HDF5 file, DIR/results.h5.
//
//   /                  attrs format = "ptdoe-results", format_version
//   /plan              attrs name, simulator, array, hash, resolved_yaml, source_yaml,
//                      program_version, created_at, trial_count, replicates, seed, and the
//                      newline-separated factor_names, factor_units, response_names,
//                      response_units (plan units), response_si_units
//   /plan/design_levels, /plan/design_values   trial x factor (levels 1-based, values in plan units)
//   /confirmations/NN  as a trial, plus attrs label and a predicted/ group (`doe confirm`)
//   /trials/NNN        attrs trial, row, replicate, seed, status (done | failed), message,
//                      wall_time_s, finished_at
//     factors/ levels/ responses/ diagnostics/ notes/   one attribute per name (responses SI)
//     artifacts/<name>  chunked, compressed datasets with a `unit` attribute
//
// Every change is made on a copy that then replaces the file by an atomic rename, so an
// interrupted or killed run always leaves the last committed state, never a half-written file.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "ptdoe/doe/plan.hpp"
#include "ptdoe/sim/h5.hpp"
#include "ptdoe/sim/simulator.hpp"

namespace ptdoe::doe {

// A results file that is missing, truncated, foreign or of another plan (HDF5 failures included).
using StoreError = h5::Error;

struct TrialRecord {
  int trial = 0;
  int row = 0;
  int replicate = 0;
  std::uint64_t seed = 0;
  std::string status;  // done | failed
  std::string message;
  double wall_time_s = 0.0;
  std::string finished_at;
  std::map<std::string, double> factors;  // plan units
  std::map<std::string, int> levels;      // 1-based
  std::map<std::string, double> responses;  // SI
  std::map<std::string, double> diagnostics;
  std::map<std::string, std::string> notes;
  std::set<std::string> stand_ins;  // responses whose value stands in for a measurement (sim::TrialOutcome)
  std::vector<sim::Artifact> artifacts;
};

// A run of the engine outside the design (`doe confirm`): at a predicted optimum or a point the
// plan lists, with the regression's predictions there (plan units).
struct ConfirmationRecord {
  std::string label;
  TrialRecord run;  // factors, responses (SI), status as for a trial
  std::map<std::string, double> predicted;
};

struct StoredPlan {
  std::string name;
  std::string simulator;
  std::string array;
  std::string hash;
  std::string resolved_yaml;
  std::string source_yaml;
  std::string program_version;
  std::string created_at;
  int trial_count = 0;
  int replicates = 1;
  std::vector<std::string> factor_names;
  std::vector<std::string> factor_units;
  std::vector<std::string> response_names;
  std::vector<std::string> response_units;     // plan units
  std::vector<std::string> response_si_units;  // as stored
};

class ResultStore {
 public:
  static constexpr const char* kFileName = "results.h5";

  // Creates DIR/results.h5 for `plan`; fails when the file already exists.
  static ResultStore create(const std::filesystem::path& dir, const Plan& plan);
  // Opens an existing store after checking that it is a complete ptdoe results file.
  static ResultStore open(const std::filesystem::path& dir);

  const std::filesystem::path& path() const { return path_; }
  const StoredPlan& plan() const { return plan_; }

  // Every trial recorded so far, by trial number (artifacts are not loaded).
  std::map<int, TrialRecord> trials() const;
  // One artifact of a trial (shape, values, unit); nullopt when the trial or the artifact is absent.
  std::optional<sim::Artifact> artifact(int trial, const std::string& name) const;
  // The names of a trial's artifacts (empty when it has none).
  std::vector<std::string> artifact_names(int trial) const;

  // Adds (or replaces) the records in one atomic step.
  void commit(const std::vector<TrialRecord>& records);

  // The confirmation runs, in order; replace_confirmations swaps the whole set atomically.
  std::vector<ConfirmationRecord> confirmations() const;
  void replace_confirmations(const std::vector<ConfirmationRecord>& records);

 private:
  explicit ResultStore(std::filesystem::path path) : path_(std::move(path)) {}
  std::map<int, TrialRecord> read_trials() const;
  std::optional<sim::Artifact> read_artifact(int trial, const std::string& name) const;
  std::vector<std::string> read_artifact_names(int trial) const;
  std::vector<ConfirmationRecord> read_confirmations() const;
  template <typename F>
  auto naming_file(F&& read) const;
  std::filesystem::path path_;
  StoredPlan plan_;
};

// The current time as an ISO 8601 UTC timestamp ("2026-12-14T05:01:48Z").
std::string utc_timestamp();

// The group name of a trial ("007" for a plan of up to 999 trials).
std::string trial_group_name(int trial, int trial_count);

}  // namespace ptdoe::doe
