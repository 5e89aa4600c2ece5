#include "ptdoe/doe/commands.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <numeric>
#include <set>
#include <sstream>
#include <string_view>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "command_support.hpp"
#include "ptdoe/doe/analysis_input.hpp"
#include "ptdoe/doe/plan.hpp"
#include "ptdoe/reports/report.hpp"
#include "ptdoe/doe/result_store.hpp"
#include "ptdoe/stats/text.hpp"
#include "registry/registry.hpp"

namespace ptdoe::doe {
namespace {

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// Rows as RFC 4180 CSV: every cell (the header's too) quoted where it holds a comma, a quote or
// a line break, so that a name like `bf,"q" x` stays one column in pandas and R.
void write_csv_rows(std::ostream& out, const std::vector<std::vector<std::string>>& rows) {
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) out << (c ? "," : "") << csv_cell(row[c]);
    out << '\n';
  }
}

std::string number(double value) { return fmt::format("{}", value); }

// A word as a POSIX shell reads it back unchanged, for the commands we suggest: a path with a
// space, a quote or a `$(...)` is single-quoted (a quote inside written '\'').
std::string shell_word(const std::string& text) {
  const bool plain = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || std::string_view("_./=:,+-@%").find(c) != std::string_view::npos;
  });
  if (plain) return text;
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Text from a results file shown on a terminal: control characters (an escape sequence would
// drive the terminal) as '?'; a line break starts an indented line.
std::string printable(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '\n') out += "\n  ";
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) out += '?';
    else out += c;
  }
  return out;
}

// "1-3, 7, 9-12" for a sorted list of trial numbers.
std::string ranges(const std::vector<int>& numbers) {
  std::string out;
  for (std::size_t i = 0; i < numbers.size();) {
    std::size_t j = i;
    while (j + 1 < numbers.size() && numbers[j + 1] == numbers[j] + 1) ++j;
    if (!out.empty()) out += ", ";
    out += j > i ? fmt::format("{}-{}", numbers[i], numbers[j]) : fmt::format("{}", numbers[i]);
    i = j + 1;
  }
  return out;
}

}  // namespace

// The file appears whole or not at all; text that is not UTF-8 (which validation keeps out of
// plans and tables) would be shown with replacement characters rather than lose the file.
void write_json(const std::string& path, const nlohmann::json& json) {
  stats::write_file_atomically(path, json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

// Prints rows as a table with columns padded to their widest cell.
void print_table(std::ostream& out, const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& row : rows) {
    width.resize(std::max(width.size(), row.size()));
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const bool numeric_column = c == 0;
      const std::string pad(width[c] - row[c].size(), ' ');
      line += numeric_column ? pad + row[c] : row[c] + pad;
      if (c + 1 < row.size()) line += "  ";
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << '\n';
  }
}

int command_plan(const std::string& plan_path, bool csv, std::ostream& out, const std::string& fidelity, int replicates) {
  const Plan plan = load_plan(plan_path, fidelity, replicates);
  const auto trials = plan.trials();
  if (csv) {
    std::vector<std::string> header = {"trial"};
    if (plan.replicates > 1) header.insert(header.end(), {"row", "replicate"});
    for (const auto& f : plan.factors) {
      header.push_back(f.name + "_level");
      header.push_back(f.name);
    }
    std::vector<std::vector<std::string>> rows = {header};
    for (const auto& t : trials) {
      std::vector<std::string> cells = {std::to_string(t.number)};
      if (plan.replicates > 1) cells.insert(cells.end(), {std::to_string(t.row), std::to_string(t.replicate)});
      for (std::size_t i = 0; i < plan.factors.size(); ++i) {
        cells.push_back(std::to_string(t.levels[i] + 1));
        cells.push_back(number(t.values[i]));
      }
      rows.push_back(std::move(cells));
    }
    write_csv_rows(out, rows);
    return 0;
  }
  out << fmt::format("Plan {} ({}): array {}, {} trial(s), seed {}\n", plan.name, plan.simulator, plan.array->name,
                     plan.trial_count(), plan.seed);
  std::vector<std::string> placed;
  std::vector<int> used;
  for (const auto& f : plan.factors) {
    placed.push_back(fmt::format("{} -> {}", f.name, f.column));
    used.push_back(f.column);
  }
  out << "Columns: " << fmt::format("{}", fmt::join(placed, ", ")) << '\n';
  for (const auto& i : plan.interactions) {
    out << fmt::format("Interaction {} x {} -> columns {}\n", i.first, i.second, fmt::join(i.columns, ", "));
    used.insert(used.end(), i.columns.begin(), i.columns.end());
  }
  std::vector<int> free_columns;
  for (int c = 1; c <= plan.array->columns(); ++c) {
    if (std::find(used.begin(), used.end(), c) == used.end()) free_columns.push_back(c);
  }
  if (!free_columns.empty()) out << "Free columns (error estimate): " << ranges(free_columns) << '\n';
  out << '\n';
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header = {"trial"};
  if (plan.replicates > 1) header.insert(header.end(), {"row", "rep"});
  for (const auto& f : plan.factors) header.push_back(fmt::format("{} [{}]", f.name, f.unit));
  rows.push_back(header);
  for (const auto& t : trials) {
    std::vector<std::string> cells = {std::to_string(t.number)};
    if (plan.replicates > 1) cells.insert(cells.end(), {std::to_string(t.row), std::to_string(t.replicate)});
    for (std::size_t i = 0; i < plan.factors.size(); ++i) {
      cells.push_back(fmt::format("{}: {}", t.levels[i] + 1, number(t.values[i])));
    }
    rows.push_back(cells);
  }
  print_table(out, rows);
  return 0;
}

int command_estimate(const std::string& plan_path, const std::string& from_dir, int jobs, bool csv, std::ostream& out,
                     const std::string& fidelity, int replicates) {
  const Plan plan = load_plan(plan_path, fidelity, replicates);
  const auto trials = plan.trials();
  std::vector<double> cost;
  for (const auto& t : trials) cost.push_back(trial_request(plan, t).cost);
  double rate = plan.engine->cost ? plan.engine->seconds_per_cost : 0.0;
  std::string source = rate > 0.0 ? fmt::format("{}'s measured rate, {:.4g} s per unit", plan.simulator, rate) : "";
  if (!from_dir.empty()) {
    const ResultStore store = ResultStore::open(from_dir);
    const Plan ran = stored_plan(store);
    if (ran.simulator != plan.simulator) {
      throw std::runtime_error(fmt::format("{} ran {}, not this plan's {}: its rate says nothing of this engine", store.path().string(),
                                           ran.simulator, plan.simulator));
    }
    double seconds = 0.0, units = 0.0;
    int done = 0;
    const auto ran_trials = ran.trials();
    for (const auto& [number, record] : store.trials()) {
      if (record.status != "done") continue;
      seconds += record.wall_time_s;
      units += ran.engine->cost ? trial_request(ran, ran_trials.at(static_cast<std::size_t>(number - 1))).cost : 1.0;
      ++done;
    }
    if (done == 0 || !(units > 0.0)) throw std::runtime_error(fmt::format("{} has no finished trial to take a rate from", store.path().string()));
    rate = seconds / units;
    source = fmt::format("the {} finished trial(s) of {}, {:.4g} s per unit", done, store.path().string(), rate);
  }
  const bool timed = rate > 0.0;
  if (csv) {
    std::vector<std::vector<std::string>> rows = {{"trial", "cost", "predicted_s"}};
    for (std::size_t i = 0; i < trials.size(); ++i) {
      rows.push_back({std::to_string(trials[i].number), number(cost[i]), timed ? number(rate * cost[i]) : ""});
    }
    write_csv_rows(out, rows);
    return 0;
  }
  out << fmt::format("Plan {} ({}): {} trial(s); cost {}\n", plan.name, plan.simulator, trials.size(),
                     plan.engine->cost ? "the engine's estimate (particles x steps for DEM), relative" : "unknown to the engine: every trial alike");
  out << (timed ? "predicted from " + source : std::string("no rate: give --from DIR, a finished run of this engine, for seconds")) << "\n\n";
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header = {"trial"};
  for (const auto& f : plan.factors) header.push_back(fmt::format("{} [{}]", f.name, f.unit));
  header.push_back("cost");
  if (timed) header.push_back("predicted [s]");
  rows.push_back(header);
  for (std::size_t i = 0; i < trials.size(); ++i) {
    std::vector<std::string> cells = {std::to_string(trials[i].number)};
    for (const double v : trials[i].values) cells.push_back(number(v));
    cells.push_back(fmt::format("{:.4g}", cost[i]));
    if (timed) cells.push_back(fmt::format("{:.3g}", rate * cost[i]));
    rows.push_back(std::move(cells));
  }
  print_table(out, rows);
  if (!timed) return 0;
  // The wall time when `jobs` workers each take the most costly trial left (as doe run does).
  const int workers = evaluation::resolve_jobs(jobs);
  std::vector<double> order = cost;
  std::sort(order.begin(), order.end(), std::greater<>());
  std::vector<double> load(static_cast<std::size_t>(workers), 0.0);
  for (const double c : order) *std::min_element(load.begin(), load.end()) += rate * c;
  const double total = rate * std::accumulate(cost.begin(), cost.end(), 0.0);
  const double wall = *std::max_element(load.begin(), load.end());
  out << fmt::format("\ntotal {:.4g} core-s ({:.3g} h); on {} worker(s), the most costly first: about {:.4g} s wall ({:.3g} h)\n", total,
                     total / 3600.0, workers, wall, wall / 3600.0);
  return 0;
}

int command_run(const std::string& plan_path, const std::string& dir, const RunOptions& options,
                const std::atomic<bool>& stop, std::ostream& out, const std::string& fidelity, const ShardChoice& part,
                int replicates) {
  const Plan plan = load_plan(plan_path, fidelity, replicates);
  RunOptions run_options = options;
  std::string store_dir = dir;
  std::string part_flag;  // as the resume hint repeats it
  if (!part.shard.empty() && !part.trials.empty()) throw UsageError("--shard and --trials do not go together: give one");
  try {
    if (!part.shard.empty()) {
      const auto [k, n] = parse_shard(part.shard);
      run_options.trials = shard_trials(plan, k, n);
      store_dir = shard_directory(dir, fmt::format("{}-of-{}", k, n)).string();
      part_flag = fmt::format(" --shard {}/{}", k, n);
    } else if (!part.trials.empty()) {
      run_options.trials = parse_trial_list(part.trials, plan.trial_count());
      std::string name = part.trials;
      std::erase(name, ' ');
      std::replace(name.begin(), name.end(), ',', '_');
      store_dir = shard_directory(dir, "trials-" + name).string();
      part_flag = " --trials " + shell_word(part.trials);
    }
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  if (!part_flag.empty() && run_options.trials.empty()) {
    out << fmt::format("{}: no trial of the plan's {} falls to this shard; nothing to run\n", part.shard, plan.trial_count());
    return 0;
  }
  const RunSummary summary = run_plan(plan, store_dir, run_options, stop);
  out << fmt::format("{}: {} of {} trial(s) done, {} failed, {} pending; {} run now in {:.2f} s\n",
                     (std::filesystem::path(store_dir) / ResultStore::kFileName).string(), summary.done, summary.total,
                     summary.failed, summary.pending, summary.ran, summary.wall_time_s);
  if (summary.interrupted) {
    out << fmt::format("interrupted: finish with  doe run {} -o {}{} --resume{}{}\n", shell_word(plan_path), shell_word(dir), part_flag,
                       fidelity.empty() ? "" : " --fidelity " + shell_word(fidelity),
                       replicates > 0 ? fmt::format(" --replicates {}", replicates) : "");
    return kExitInterrupted;
  }
  if (summary.failed > 0) {
    out << fmt::format("{} trial(s) failed; see  doe status {}\n", summary.failed, shell_word(store_dir));
    return kExitTrialsFailed;
  }
  if (!part_flag.empty()) out << fmt::format("when every part has run:  doe merge {}\n", shell_word(dir));
  return 0;
}

int command_merge(const std::string& dir, std::ostream& out) {
  namespace fs = std::filesystem;
  const fs::path root(dir);
  const std::vector<fs::path> parts = shard_stores(root);
  if (parts.empty()) {
    throw std::runtime_error(fmt::format("no shard stores under {} (run  doe run PLAN -o {} --shard K/N  first)", (root / "shards").string(),
                                         shell_word(dir)));
  }
  DirectoryLock lock(root);
  // Every shard is read and checked before anything is written.
  std::vector<ResultStore> stores;
  for (const auto& part : parts) stores.push_back(ResultStore::open(part));
  const fs::path main_file = root / ResultStore::kFileName;
  std::optional<ResultStore> existing;
  if (fs::exists(main_file)) existing = ResultStore::open(root);
  const std::string hash = existing ? existing->plan().hash : stores.front().plan().hash;
  for (const auto& store : stores) {
    if (store.plan().hash != hash) {
      throw StoreError(fmt::format("{} was made from another plan (hash {}, {} {}): nothing was merged; remove it or merge it elsewhere",
                                   store.path().string(), store.plan().hash, existing ? main_file.string() : stores.front().path().string(),
                                   hash));
    }
  }
  ResultStore main = existing ? std::move(*existing) : ResultStore::create(root, stored_plan(stores.front()));
  if (main.plan().hash != hash) throw StoreError(fmt::format("{}: the plan rebuilt from the shards has hash {}, not {}", main_file.string(), main.plan().hash, hash));
  // A record already kept stays unless the candidate is done and it is not.
  auto stays = [](const TrialRecord& kept, const TrialRecord& candidate) { return kept.status == "done" || candidate.status != "done"; };
  const std::map<int, TrialRecord> have = main.trials();
  std::vector<TrialRecord> taken;
  std::map<int, std::size_t> taken_at;  // trial -> index in taken
  for (const auto& store : stores) {
    for (const auto& [number, record] : store.trials()) {
      const auto in_main = have.find(number);
      if (in_main != have.end() && stays(in_main->second, record)) continue;
      const auto already = taken_at.find(number);
      if (already != taken_at.end() && stays(taken[already->second], record)) continue;
      TrialRecord full = record;
      for (const auto& name : store.artifact_names(number)) {
        if (auto artifact = store.artifact(number, name)) full.artifacts.push_back(std::move(*artifact));
      }
      if (already != taken_at.end()) {
        taken[already->second] = std::move(full);
      } else {
        taken_at[number] = taken.size();
        taken.push_back(std::move(full));
      }
    }
  }
  main.commit(taken);
  const auto merged = main.trials();
  std::vector<int> failed, missing;
  int done = 0;
  for (int t = 1; t <= main.plan().trial_count; ++t) {
    const auto it = merged.find(t);
    if (it == merged.end()) missing.push_back(t);
    else if (it->second.status == "done") ++done;
    else failed.push_back(t);
  }
  out << fmt::format("{}: {} new trial record(s) from {} shard(s); {} of {} trial(s) done, {} failed, {} missing\n", main_file.string(),
                     taken.size(), stores.size(), done, main.plan().trial_count, failed.size(), missing.size());
  for (int t : failed) out << fmt::format("failed {}: {}\n", t, printable(merged.at(t).message));
  if (!missing.empty()) out << fmt::format("missing: {}\n", ranges(missing));
  if (failed.empty() && missing.empty()) return 0;
  // Which shards hold what is left, for each way the plan was cut.
  const Plan plan = stored_plan(main);
  std::set<int> cuts;
  for (const auto& part : parts) {
    int k = 0, n = 0;
    if (std::sscanf(part.filename().string().c_str(), "%d-of-%d", &k, &n) == 2 && n > 0) cuts.insert(n);
  }
  std::set<int> left(missing.begin(), missing.end());
  left.insert(failed.begin(), failed.end());
  for (const int n : cuts) {
    const std::vector<int> shard_of = shard_assignment(plan, n);
    std::set<int> unfinished;
    for (const int t : left) unfinished.insert(shard_of[static_cast<std::size_t>(t - 1)]);
    for (const int k : unfinished) {
      out << fmt::format("to finish:  doe run PLAN -o {} --shard {}/{} --resume{}   (then doe merge again)\n", shell_word(dir), k, n,
                         failed.empty() ? "" : " --retry-failed");
    }
  }
  if (cuts.empty()) {
    std::string list = ranges(std::vector<int>(left.begin(), left.end()));
    std::erase(list, ' ');
    out << fmt::format("to finish:  doe run PLAN -o {} --trials {}   (then doe merge again)\n", shell_word(dir), list);
  }
  return kExitTrialsFailed;
}

int command_status(const std::string& dir, std::ostream& out) {
  namespace fs = std::filesystem;
  // A run cut into shards and not merged yet: each shard's progress.
  const std::vector<fs::path> parts = fs::exists(fs::path(dir) / ResultStore::kFileName) ? std::vector<fs::path>{} : shard_stores(dir);
  if (!parts.empty()) {
    out << fmt::format("{}: not merged yet ({} shard store(s); doe merge {} gathers them)\n", dir, parts.size(), shell_word(dir));
    for (const auto& part : parts) {
      const ResultStore shard = ResultStore::open(part);
      int done = 0, failed = 0;
      for (const auto& [n, r] : shard.trials()) (r.status == "done" ? done : failed) += 1;
      out << fmt::format("  {}: done {}, failed {}\n", part.filename().string(), done, failed);
    }
    return 0;
  }
  const ResultStore store = ResultStore::open(dir);
  const StoredPlan& plan = store.plan();
  const auto trials = store.trials();
  std::vector<int> failed;
  std::vector<int> pending;
  int done = 0;
  for (int t = 1; t <= plan.trial_count; ++t) {
    const auto it = trials.find(t);
    if (it == trials.end()) pending.push_back(t);
    else if (it->second.status == "done") ++done;
    else failed.push_back(t);
  }
  double wall = 0.0;
  for (const auto& [n, r] : trials) wall += r.wall_time_s;
  out << fmt::format("{}\n", store.path().string());
  out << fmt::format("plan {} ({}, {}), hash {}, created {} by ptdoe {}\n", printable(plan.name), printable(plan.simulator),
                     printable(plan.array), printable(plan.hash), printable(plan.created_at), printable(plan.program_version));
  out << fmt::format("trials: {} in all; done {}, failed {}, pending {}; engine time {:.3f} s\n", plan.trial_count,
                     done, failed.size(), pending.size(), wall);
  for (int t : failed) out << fmt::format("failed {}: {}\n", t, printable(trials.at(t).message));
  if (!pending.empty()) out << fmt::format("pending: {}\n", ranges(pending));
  return 0;
}

int command_export(const std::string& dir, bool table, bool units, std::ostream& out) {
  const ResultStore store = ResultStore::open(dir);
  const Plan plan = stored_plan(store);
  const auto trials = plan.trials();
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header = {"trial", "row", "replicate", "status"};
  // The values are in the plan's units: each column names its own where asked (the table always).
  const bool labelled = table || units;
  for (const auto& f : plan.factors) header.push_back(labelled ? fmt::format("{} [{}]", f.name, f.unit) : f.name);
  for (const auto& r : plan.responses) header.push_back(labelled ? fmt::format("{} [{}]", r.name, r.unit) : r.name);
  header.insert(header.end(), {"wall_time_s", "message"});
  rows.push_back(header);
  for (const auto& [number_, record] : store.trials()) {
    std::vector<std::string> cells = {std::to_string(record.trial), std::to_string(record.row),
                                      std::to_string(record.replicate), record.status};
    const Trial& trial = trials.at(static_cast<std::size_t>(record.trial - 1));
    for (double v : trial.values) cells.push_back(number(v));
    // (a stand-in's cell is left empty, as a missing value, and the message names it)
    const MeasuredResponses measured = measured_responses(plan, record, trial);
    for (const auto& r : plan.responses) {
      const double v = measured.values.at(r.name);
      const bool usable = record.status == "done" && std::isfinite(v);
      cells.push_back(!usable ? "" : table ? fmt::format("{:.6g}", v) : number(v));
    }
    cells.push_back(fmt::format("{:.6f}", record.wall_time_s));
    cells.push_back(measured.stand_ins.empty() ? record.message
                                               : fmt::format("{}{}stand-in, not measured: {}", record.message, record.message.empty() ? "" : "; ",
                                                             fmt::join(measured.stand_ins, ", ")));
    rows.push_back(std::move(cells));
  }
  if (table) {
    print_table(out, rows);
  } else {
    write_csv_rows(out, rows);
  }
  return 0;
}

int command_schema(const std::string& simulator, std::ostream& out) {
  std::vector<const sim::EngineInfo*> engines_shown;
  if (simulator.empty()) {
    for (const auto& info : engines::all()) engines_shown.push_back(&info);
  } else {
    const sim::EngineInfo* info = engines::find(simulator);
    if (info == nullptr) {
      throw UsageError(engines::unknown_kind(simulator));
    }
    engines_shown.push_back(info);
  }
  out << "# ptdoe plan schema: every key with its default and, after '#', its type, range and meaning.\n"
         "# A physical value is a number in SI units or a string with a unit such as \"12 mm\".\n\n";
  sim::print_schema(out, plan_schema());
  for (const auto* info : engines_shown) {
    out << fmt::format("\n# --- simulator: {} ---\n# {}\n", info->kind, info->summary);
    if (!info->make) out << "# (not runnable yet: " << info->unavailable_reason << ")\n";
    out << "# Responses:";
    for (const auto& r : info->responses) out << fmt::format("\n#   {} [{}]: {}", r.name, sim::si_symbol(r.dimension), r.doc);
    if (!info->presets.empty()) {
      out << "\n# Fidelity presets (scene key `fidelity` or --fidelity; they fill the keys a scene does not set):";
      for (const auto& preset : info->presets) out << fmt::format("\n#   {}: {}", preset.name, preset.doc);
    }
    out << "\nscene:\n";
    sim::print_schema(out, info->scene, 2);
  }
  return 0;
}

}  // namespace ptdoe::doe

namespace ptdoe::doe {
namespace {

struct LoadedAnalysis {
  Plan plan;
  stats::Analysis analysis;
  std::string source;
};

LoadedAnalysis load_analysis(const AnalysisSourceOptions& options) {
  if (options.csv.empty() == options.dir.empty()) {
    throw UsageError("give either a run directory (optionally with --plan) or --csv FILE --plan PLAN");
  }
  if (!options.csv.empty()) {
    if (options.plan.empty()) throw UsageError("--csv needs --plan PLAN (the plan the table follows)");
    Plan plan = load_plan(options.plan);
    const stats::CsvTable table = stats::read_csv(options.csv);
    stats::AnalysisInput input = analysis_input(plan, table);
    input.coded = input.coded || options.coded;
    return {std::move(plan), stats::analyse(input), options.csv};
  }
  const ResultStore store = ResultStore::open(options.dir);
  // A plan given with a run directory replaces the stored one for the analysis (new model terms,
  // responses or weights), provided its trials are the ones that ran.
  Plan plan = stored_plan(store);
  if (!options.plan.empty()) {
    // The run's fidelity and replicates carry over to a revised plan (either may have been chosen
    // on the command line).
    const YAML::Node fidelity = plan.scene["fidelity"];
    plan = load_plan(options.plan, fidelity.IsDefined() && fidelity.IsScalar() ? fidelity.Scalar() : "", plan.replicates);
  }
  if (plan.hash != store.plan().hash) {
    throw std::runtime_error(fmt::format("{} describes other trials than those in {} (hash {} against {})", options.plan,
                                         store.path().string(), plan.hash, store.plan().hash));
  }
  stats::AnalysisInput input = analysis_input(plan, store);
  input.coded = input.coded || options.coded;
  return {std::move(plan), stats::analyse(input), store.path().string()};
}

}  // namespace

int command_analyze(const AnalysisSourceOptions& source, const std::string& json_path, std::ostream& out) {
  const LoadedAnalysis loaded = load_analysis(source);
  out << fmt::format("Analysis of {} ({}, {} observations) from {}\n", loaded.plan.name, loaded.plan.array->name,
                     loaded.analysis.input.trial.size(), loaded.source);
  stats::print_analysis(out, loaded.analysis);
  if (!json_path.empty()) {
    nlohmann::json json = stats::to_json(loaded.analysis);
    json["source"] = loaded.source;
    json["plan"] = {{"name", loaded.plan.name}, {"simulator", loaded.plan.simulator}, {"array", loaded.plan.array->name}};
    write_json(json_path, json);
    out << "\nwrote " << json_path << '\n';
  }
  return 0;
}

}  // namespace ptdoe::doe


namespace ptdoe::doe {
namespace {

// One entry per point, in the order stored: a replicated plan's point holds a run per replicate
// (records of the same label), and its responses are the mean of the runs done, what the
// regression on row means predicts.
std::vector<reports::Confirmation> report_confirmations(const Plan& plan, const std::vector<ConfirmationRecord>& records) {
  std::vector<reports::Confirmation> out;
  std::map<std::string, std::size_t> index;
  std::map<std::string, std::map<std::string, double>> sums;
  for (const auto& c : records) {
    const auto [at, fresh] = index.emplace(c.label, out.size());
    if (fresh) {
      reports::Confirmation r;
      r.label = c.label;
      for (const auto& f : plan.factors) r.factor_values.push_back(c.run.factors.at(f.name));
      r.predicted = c.predicted;
      r.status = "failed: " + c.run.message;
      r.runs = 0;
      out.push_back(std::move(r));
    }
    reports::Confirmation& r = out[at->second];
    if (c.run.status != "done") continue;
    r.status = "done";
    ++r.runs;
    for (const auto& [name, value] : plan.response_values(c.run.responses, r.factor_values)) sums[c.label][name] += value;
  }
  for (auto& r : out) {
    for (const auto& [name, sum] : sums[r.label]) r.simulated[name] = sum / r.runs;
  }
  return out;
}

// The best and the worst trial by the first response with a goal, labelled ("trial 9 (best
// absLTD)"); none without such a response.
std::vector<std::pair<int, std::string>> best_and_worst_trials(const Plan& plan, const ResultStore& store) {
  const Response* criterion = nullptr;
  for (const auto& r : plan.responses) {
    if (r.goal == "smaller" || r.goal == "larger") {
      criterion = &r;
      break;
    }
  }
  if (criterion == nullptr) return {};
  std::vector<std::pair<double, int>> ranked;
  for (const auto& [trial, record] : store.trials()) {
    if (record.status != "done") continue;
    std::vector<double> factors;
    for (const auto& f : plan.factors) factors.push_back(record.factors.at(f.name));
    const double value = plan.response_values(record.responses, factors).at(criterion->name);
    if (std::isfinite(value)) ranked.emplace_back(criterion->goal == "smaller" ? value : -value, trial);
  }
  if (ranked.empty()) return {};
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::pair<int, std::string>> chosen = {{ranked.front().second, fmt::format("trial {} (best {})", ranked.front().second, criterion->name)}};
  if (ranked.size() > 1) chosen.emplace_back(ranked.back().second, fmt::format("trial {} (worst {})", ranked.back().second, criterion->name));
  return chosen;
}

// Every map an engine stored (an artifact with a grid step: the spreading layer's height map, as
// the paper's Figure 6 shows one) of the best and the worst trial, whichever engine stored it.
std::vector<reports::HeightMapFigure> report_height_maps(const Plan& plan, const ResultStore& store) {
  std::vector<reports::HeightMapFigure> out;
  for (const auto& [trial, label] : best_and_worst_trials(plan, store)) {
    const auto names = store.artifact_names(trial);
    for (const auto& name : names) {
      const auto map = store.artifact(trial, name);
      if (!map || map->shape.size() != 2 || !(map->grid_step > 0.0)) continue;
      reports::HeightMapFigure figure;
      figure.label = label;
      figure.rows = map->shape[0];
      figure.columns = map->shape[1];
      figure.step = map->grid_step;
      figure.values = map->values;
      out.push_back(std::move(figure));
    }
  }
  return out;
}

// Every point field (an artifact named field_<quantity> of shape [n, 3]: x, y, value) of the best
// and the worst trial, whichever engine stored it.
std::vector<reports::PointFieldFigure> report_point_fields(const Plan& plan, const ResultStore& store) {
  std::vector<reports::PointFieldFigure> out;
  for (const auto& [trial, label] : best_and_worst_trials(plan, store)) {
    for (const auto& name : store.artifact_names(trial)) {
      if (name.rfind("field_", 0) != 0) continue;
      const auto field = store.artifact(trial, name);
      if (!field || field->shape.size() != 2 || field->shape[1] != 3) continue;
      out.push_back({label + ": " + name.substr(6), name.substr(6), field->values});
    }
  }
  return out;
}

}  // namespace

int command_report(const AnalysisSourceOptions& source, const std::string& out_dir, std::ostream& out) {
  const LoadedAnalysis loaded = load_analysis(source);
  reports::ReportInput input;
  input.title = loaded.plan.name;
  input.simulator = loaded.plan.simulator;
  input.array = loaded.plan.array->name;
  input.source = loaded.source;
  input.analysis = &loaded.analysis;
  if (!source.dir.empty()) {
    const ResultStore store = ResultStore::open(source.dir);
    input.confirmations = report_confirmations(loaded.plan, store.confirmations());
    input.run_dir = source.dir;
    input.height_maps = report_height_maps(loaded.plan, store);
    input.point_fields = report_point_fields(loaded.plan, store);
  }
  const reports::ReportFiles files = reports::write_report(input, out_dir);
  out << fmt::format("wrote {} and {} ({} plots)\n", files.markdown.string(), files.html.string(), files.figures);
  return 0;
}

int command_confirm(const std::string& dir, const std::atomic<bool>& stop, std::ostream& out) {
  ResultStore store = ResultStore::open(dir);
  const Plan plan = stored_plan(store);
  if (!plan.engine->make) {
    throw std::runtime_error(fmt::format("simulator '{}' cannot run: {}", plan.simulator, plan.engine->unavailable_reason));
  }
  const stats::Analysis analysis = stats::analyse(analysis_input(plan, store));
  // The points: each distinct predicted optimum (named after the responses it serves), then the plan's own.
  std::vector<std::pair<std::string, std::vector<double>>> points;
  auto add_point = [&](const std::string& label, const std::vector<double>& values) {
    for (auto& [existing, v] : points) {
      if (v == values) {
        existing += ", " + label;
        return;
      }
    }
    points.emplace_back(label, values);
  };
  // An optimum that leaves a factor undecided (not estimable from the runs) is no point to run.
  for (const auto& r : analysis.responses) {
    if (r.optimum.complete()) add_point("optimum for " + r.name, r.optimum.values);
    else if (r.optimum.available) out << fmt::format("not confirmed: the optimum for {} leaves factors undecided (not estimable)\n", r.name);
  }
  for (const auto& w : analysis.weighted_means) {
    if (w.optimum.complete()) add_point("weighted-mean optimum (" + w.against + ")", w.optimum.values);
  }
  for (const auto& c : plan.analysis.confirm) add_point(c.name, c.values);
  if (points.empty()) {
    out << "nothing to confirm: no response has a goal and the plan lists no confirmation points\n";
    return 0;
  }
  // Every point at once on the evaluator (threads), each with the seed of the trial number it takes;
  // a replicated plan's point once per replicate (the replicate's own shared seed: its heap), so that
  // the mean of its runs meets what the regression on row means predicts.
  std::vector<Trial> trials;
  std::vector<evaluation::Request> requests;
  const int replicates = std::max(1, plan.replicates);
  for (std::size_t j = 0; j < points.size() * static_cast<std::size_t>(replicates); ++j) {
    const std::size_t k = j / static_cast<std::size_t>(replicates);
    Trial trial;
    trial.number = plan.trial_count() + static_cast<int>(j) + 1;
    trial.row = 0;
    trial.replicate = static_cast<int>(j % static_cast<std::size_t>(replicates)) + 1;
    trial.values = points[k].second;
    trial.seed = sim::trial_seed(plan.seed, trial.number);
    for (std::size_t f = 0; f < plan.factors.size(); ++f) {
      const auto& levels = plan.factors[f].levels;
      const auto it = std::find(levels.begin(), levels.end(), trial.values[f]);
      trial.levels.push_back(it == levels.end() ? -1 : static_cast<int>(it - levels.begin()));
    }
    // Files a confirmation run writes (DEM snapshots) go beside the run's, numbered after its trials.
    evaluation::Request request = trial_request(plan, trial, dir);
    request.id = j;
    requests.push_back(std::move(request));
    trials.push_back(std::move(trial));
  }
  auto evaluator = evaluation::make_evaluator(std::min<int>(evaluation::resolve_jobs(0), static_cast<int>(trials.size())));
  evaluator->map(std::move(requests));
  std::vector<ConfirmationRecord> records;
  for (auto& result : evaluator->synchronize(&stop)) {
    if (result.status == "cancelled") continue;
    const std::size_t j = result.id;
    ConfirmationRecord record;
    record.label = points[j / static_cast<std::size_t>(replicates)].first;
    record.run = trial_record(plan, trials[j], std::move(result));
    for (const auto& r : analysis.responses) {
      if (r.regression) record.predicted[r.name] = r.regression->predict(trials[j].values);
    }
    records.push_back(std::move(record));
  }
  // Stored in trial order (the evaluator returns them as they finish).
  std::sort(records.begin(), records.end(), [](const ConfirmationRecord& a, const ConfirmationRecord& b) { return a.run.trial < b.run.trial; });
  store.replace_confirmations(records);
  std::vector<std::vector<std::string>> rows = {
      {"point", "response", "predicted", replicates > 1 ? fmt::format("simulated (mean of {})", replicates) : "simulated", "deviation"}};
  for (const auto& c : report_confirmations(plan, records)) {
    if (c.simulated.empty()) rows.push_back({c.label, "", "", c.status, ""});
    for (const auto& [name, value] : c.simulated) {
      const auto p = c.predicted.find(name);
      const bool has = p != c.predicted.end() && p->second != 0.0;
      rows.push_back({c.label, name, has ? fmt::format("{:.5g}", p->second) : "", fmt::format("{:.5g}", value),
                      has ? fmt::format("{:+.2f}%", 100.0 * (value - p->second) / p->second) : ""});
    }
  }
  print_table(out, rows);
  out << fmt::format("stored {} confirmation run(s) in {}\n", records.size(), store.path().string());
  return stop.load() ? kExitInterrupted : 0;
}

}  // namespace ptdoe::doe

namespace ptdoe::doe {

namespace {

LoadedScene parse_scene_checked(const std::string& text, const std::string& scene_path, const std::string& fidelity);

}  // namespace

LoadedScene parse_scene(const std::string& text, const std::string& scene_path, const std::string& fidelity) {
  return sim::locating_yaml_errors(scene_path, "scene", [&] { return parse_scene_checked(text, scene_path, fidelity); });
}

namespace {

LoadedScene parse_scene_checked(const std::string& text, const std::string& scene_path, const std::string& fidelity) {
  static const sim::Field schema = sim::object_field("scene file", {
      sim::string_field("simulator", "registered engine kind").req(),
      sim::integer_field("seed", "random seed of the run").at_least(0).at_most(9007199254740992.0).def(1.0),
      sim::any_field("scene", "engine settings (see doe schema SIMULATOR)"),
  }, "a single scene");
  sim::Diagnostics d;
  if (const auto bad = stats::first_invalid_utf8(text)) {
    d.add(sim::SourceMark{bad->line, bad->column}, "", stats::describe_invalid_utf8(text, *bad));
    throw sim::ValidationError(scene_path, d);
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    d.add(sim::SourceMark{error.mark.line + 1, error.mark.column + 1}, "", "not valid YAML: " + error.msg);
    throw sim::ValidationError(scene_path, d);
  }
  sim::check_object(schema, root, "", d);
  if (!d.empty()) throw sim::ValidationError(scene_path, d);
  const std::string kind = root["simulator"].Scalar();
  const sim::EngineInfo* engine = engines::find(kind);
  if (engine == nullptr) {
    d.add(root["simulator"], "simulator", engines::unknown_kind(kind));
    throw sim::ValidationError(scene_path, d);
  }
  YAML::Node scene = root["scene"].IsDefined() ? root["scene"] : YAML::Node(YAML::NodeType::Map);
  scene = sim::with_preset(*engine, scene, fidelity, d, "scene");
  if (!d.empty()) throw sim::ValidationError(scene_path, d);
  sim::check_object(engine->scene, scene, "scene", d);
  if (!d.empty()) throw sim::ValidationError(scene_path, d);
  const sim::ParameterSet parameters = sim::resolve_parameters(engine->scene, scene);
  if (engine->check) {
    try {
      engine->check(parameters);
    } catch (const sim::InvalidParameters& error) {
      d.add(scene, "scene", error.what());
      throw sim::ValidationError(scene_path, d);
    }
  }
  if (!engine->make) throw std::runtime_error(fmt::format("simulator '{}' cannot run: {}", kind, engine->unavailable_reason));
  const std::uint64_t seed = root["seed"].IsDefined() ? static_cast<std::uint64_t>(std::strtod(root["seed"].Scalar().c_str(), nullptr)) : 1;
  return {kind, engine, scene, parameters, seed};
}


}  // namespace

LoadedScene load_scene(const std::string& scene_path, const std::string& fidelity) {
  std::ifstream in(scene_path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + scene_path);
  std::stringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), scene_path, fidelity);
}

void write_artifact_csv(const sim::Artifact& artifact, std::ostream& out) {
  const std::size_t rows = artifact.shape.empty() ? 0 : artifact.shape.front();
  const std::size_t columns = rows == 0 ? 0 : artifact.values.size() / rows;
  auto number = [](double v) { return fmt::format("{}", v); };  // the shortest text that reads back to the same double
  const bool map = artifact.grid_step > 0.0 && artifact.column_names.empty();  // rows and columns carry coordinates
  if (map) {
    out << "y/x [m]";
    for (std::size_t j = 0; j < columns; ++j) out << ',' << number(static_cast<double>(j) * artifact.grid_step);
    out << '\n';
  } else {
    for (std::size_t j = 0; j < columns; ++j) {
      if (j > 0) out << ',';
      if (j < artifact.column_names.size()) {
        out << artifact.column_names[j];
        const std::string unit = j < artifact.column_units.size() ? artifact.column_units[j] : artifact.unit;
        if (!unit.empty()) out << " [" << unit << ']';
      } else {
        out << "value_" << j + 1;
        if (!artifact.unit.empty()) out << " [" << artifact.unit << ']';
      }
    }
    out << '\n';
  }
  for (std::size_t i = 0; i < rows; ++i) {
    if (map) out << number(static_cast<double>(i) * artifact.grid_step) << ',';
    for (std::size_t j = 0; j < columns; ++j) {
      if (j > 0) out << ',';
      out << number(artifact.values[i * columns + j]);
    }
    out << '\n';
  }
}

int command_sim(const std::string& scene_path, const std::string& json_path, const std::atomic<bool>& stop, std::ostream& out,
                const std::string& fidelity, const std::string& artifacts_dir) {
  const LoadedScene loaded = load_scene(scene_path, fidelity);
  const std::string& kind = loaded.kind;
  const sim::EngineInfo* engine = loaded.engine;
  const sim::ParameterSet& parameters = loaded.parameters;
  const std::uint64_t seed = loaded.seed;
  auto evaluator = evaluation::make_evaluator(1);
  evaluation::Request request;
  request.engine = engine;
  request.parameters = parameters;
  request.seed = seed;
  evaluator->map(std::move(request));
  evaluation::Result result = std::move(evaluator->synchronize(&stop).at(0));
  if (result.status == "cancelled") throw sim::Cancelled();
  if (result.status != "done") throw std::runtime_error(result.message);
  const sim::TrialOutcome& outcome = result.outcome;
  std::vector<std::vector<std::string>> rows = {{"response", "value", "unit"}};
  for (const auto& r : engine->responses) {
    const auto it = outcome.responses.find(r.name);
    if (it != outcome.responses.end()) rows.push_back({r.name, fmt::format("{:.6g}", it->second), sim::si_symbol(r.dimension)});
  }
  print_table(out, rows);
  for (const auto& [name, value] : outcome.diagnostics) out << fmt::format("  {} = {:.6g}\n", name, value);
  for (const auto& [name, value] : outcome.notes) out << fmt::format("  {}: {}\n", name, value);
  if (!json_path.empty()) {
    nlohmann::json artifacts = nlohmann::json::array();  // what a plan's store would keep: each name, shape and columns
    for (const auto& a : outcome.artifacts) artifacts.push_back({{"name", a.name}, {"shape", a.shape}, {"column_names", a.column_names}});
    nlohmann::json json = {{"simulator", kind}, {"seed", seed}, {"responses", outcome.responses},
                           {"diagnostics", outcome.diagnostics}, {"notes", outcome.notes}, {"stand_ins", outcome.stand_ins},
                           {"artifacts", artifacts}};
    write_json(json_path, json);
  }
  if (!artifacts_dir.empty()) {
    std::filesystem::create_directories(artifacts_dir);
    for (const auto& a : outcome.artifacts) {
      const std::filesystem::path file = std::filesystem::path(artifacts_dir) / (a.name + ".csv");
      std::ofstream csv(file, std::ios::binary);
      write_artifact_csv(a, csv);
      csv.close();
      if (!csv) throw std::runtime_error("cannot write " + file.string());
      out << fmt::format("  artifact {} ({}) -> {}\n", a.name, fmt::join(a.shape, " x "), file.string());
    }
  }
  return 0;
}


}  // namespace ptdoe::doe


