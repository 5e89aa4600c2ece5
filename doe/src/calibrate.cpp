// `doe calibrate`: scene parameters set so that engine responses reach targets. One parameter
// against one response narrows a bracket (regula falsi); several against as many (or more) fit a
// quadratic response surface to a face-centred central composite design in the box and refine it
// where the surfaces predict the answer.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "command_support.hpp"
#include "ptdoe/build_info.hpp"
#include "ptdoe/doe/commands.hpp"
#include "ptdoe/doe/response_surface.hpp"
#include "registry/registry.hpp"
#include "run_journal.hpp"

namespace ptdoe::doe {
namespace {

// A value typed on the command line ("0.05 J/m2", "25.8 deg", "0.2") read as the field reads a
// YAML value: SI, with the unit checked against the field's dimension.
double value_of(const sim::Field& field, const std::string& text, const std::string& option) {
  const sim::NumberOrError number = sim::read_number(field, YAML::Node(text));
  if (!number.value) throw UsageError(fmt::format("{} '{}': {}", option, text, number.error));
  return *number.value;
}

// A parameter of the calibration: its key, set in every scene, and its bounds. Keys tied to it
// ("contact.rolling_friction,wall_contact.rolling_friction": one powder's rolling friction in both
// its contacts; "KEY*0.15": a fixed fraction of the value) move with it.
struct Parameter {
  std::string key;
  std::string label;  // as given on the command line: the key and its ties
  struct Tie {
    std::string key;
    double factor = 1.0;
    sim::Field field;  // the first scene's: the range its values must keep
  };
  std::vector<Tie> ties;
  sim::Field field;  // the first scene's (every scene's has the same dimension), shown in the unit --low was written in
  bool found = false;
  double low = 0.0, high = 0.0, tolerance = 0.0;
  // Sets the parameter and its ties to x.
  void set(sim::ParameterSet& parameters, double x) const {
    parameters.set_number(key, x);
    for (const Tie& tie : ties) parameters.set_number(tie.key, tie.factor * x);
  }
};

// "KEY" or "KEY*FACTOR" (a tied key).
Parameter::Tie read_tie(const std::string& text, const std::string& whole) {
  Parameter::Tie tie;
  const auto star = text.find('*');
  tie.key = text.substr(0, star);
  if (star != std::string::npos) {
    const std::string number = text.substr(star + 1);
    char* end = nullptr;
    tie.factor = std::strtod(number.c_str(), &end);
    if (number.empty() || *end != '\0' || !std::isfinite(tie.factor) || !(tie.factor > 0.0)) {
      throw UsageError(fmt::format("--parameter '{}': '{}' is not a positive factor (KEY*FACTOR, e.g. wall_contact.work_of_adhesion*0.15)",
                                   whole, number));
    }
  }
  if (tie.key.empty()) throw UsageError(fmt::format("--parameter '{}': an empty key", whole));
  return tie;
}

// A response of the calibration: which scene gives it, and its target.
struct Response {
  std::string name;
  std::size_t scene = 0;
  const sim::ResponseSpec* spec = nullptr;
  double target = 0.0;
  std::string unit;  // as printed: the unit the target was written in (" deg"), else SI's (" rad"); "" when dimensionless
  double unit_to_si = 1.0;
  // A value (SI) as printed, in `unit`.
  double shown(double si) const { return si / unit_to_si; }
};

// The unit a value was written in ("25.8 deg": "deg"), where it is a known unit of `dimension`.
std::optional<sim::Unit> written_unit(const std::string& text, sim::Dimension dimension) {
  const char* start = text.c_str();
  char* after = nullptr;
  std::strtod(start, &after);
  if (after == start) return std::nullopt;
  std::string symbol(after);
  const std::size_t first = symbol.find_first_not_of(" \t"), last = symbol.find_last_not_of(" \t");
  if (first == std::string::npos) return std::nullopt;
  const std::optional<sim::Unit> unit = sim::find_unit(symbol.substr(first, last + 1 - first));
  if (!unit || unit->dimension != dimension) return std::nullopt;
  return unit;
}

// What the command line asks for, checked: scenes loaded, parameters found in every scene,
// responses resolved to their scene ("NAME", or "FILE:NAME" where several scenes give NAME).
struct Problem {
  std::vector<LoadedScene> scenes;
  std::vector<std::string> scene_names;  // as given on the command line
  std::vector<Parameter> parameters;
  std::vector<Response> responses;
  std::vector<int> seeds;  // runs a point, per scene (--seeds, or that scene's --seeds-of)
};

bool names_scene(const std::string& given, const std::string& path) {
  const std::filesystem::path p(path);
  return given == path || given == p.filename().string() || given == p.stem().string();
}

Response resolve_response(const Problem& problem, const std::string& text) {
  const auto colon = text.rfind(':');
  const std::string scene_part = colon == std::string::npos ? "" : text.substr(0, colon);
  const std::string name = colon == std::string::npos ? text : text.substr(colon + 1);
  std::vector<std::size_t> having;
  std::vector<std::string> all_names;
  for (std::size_t s = 0; s < problem.scenes.size(); ++s) {
    if (!scene_part.empty() && !names_scene(scene_part, problem.scene_names[s])) continue;
    for (const auto& r : problem.scenes[s].engine->responses) {
      all_names.push_back(r.name);
      if (r.name == name) having.push_back(s);
    }
  }
  if (!scene_part.empty() && all_names.empty()) {
    throw UsageError(fmt::format("--response '{}': no scene '{}' on the command line (scenes: {})", text, scene_part,
                                 fmt::join(problem.scene_names, ", ")));
  }
  if (having.empty()) {
    throw UsageError(fmt::format("--response '{}' is not a response of {}{}; responses: {}", text,
                                 scene_part.empty() ? "any scene given" : scene_part, sim::did_you_mean(name, all_names),
                                 fmt::join(all_names, ", ")));
  }
  if (having.size() > 1) {
    throw UsageError(fmt::format("--response '{}': {} scenes give it; name one as FILE:{} ({})", text, having.size(), name,
                                 fmt::join(problem.scene_names, ", ")));
  }
  Response r;
  r.name = name;
  r.scene = having.front();
  const auto& responses = problem.scenes[r.scene].engine->responses;
  r.spec = &*std::find_if(responses.begin(), responses.end(), [&](const sim::ResponseSpec& spec) { return spec.name == name; });
  r.unit = r.spec->dimension == sim::Dimension::Dimensionless ? std::string() : fmt::format(" {}", sim::si_symbol(r.spec->dimension));
  return r;
}

Problem read_problem(const CalibrateOptions& options) {
  if (options.scene_paths.empty()) throw UsageError("calibrate needs a scene file");
  const std::size_t k = options.parameters.size();
  if (k == 0 || options.lows.size() != k || options.highs.size() != k) {
    throw UsageError(fmt::format("give --low and --high once for each --parameter, in its order ({} parameter(s), {} --low, {} --high)",
                                 k, options.lows.size(), options.highs.size()));
  }
  if (options.responses.empty() || options.targets.size() != options.responses.size()) {
    throw UsageError(fmt::format("give --target once for each --response, in its order ({} response(s), {} --target)",
                                 options.responses.size(), options.targets.size()));
  }
  if (!options.tolerances.empty() && options.tolerances.size() != k) {
    throw UsageError("give --tolerance once for each --parameter, or not at all");
  }
  if (options.responses.size() < k) {
    throw UsageError(fmt::format("{} parameters need at least as many responses to determine them ({} given)", k, options.responses.size()));
  }
  if (k == 1 && options.responses.size() > 1) throw UsageError("one --parameter is calibrated against one --response");
  Problem problem;
  for (const auto& path : options.scene_paths) {
    problem.scenes.push_back(load_scene(path, options.fidelity));
    problem.scene_names.push_back(path);
  }
  std::set<std::string> keys_set;
  for (std::size_t i = 0; i < k; ++i) {
    Parameter p;
    p.label = options.parameters[i];
    std::vector<Parameter::Tie> keys;
    for (std::size_t at = 0;;) {
      const auto comma = p.label.find(',', at);
      keys.push_back(read_tie(p.label.substr(at, comma == std::string::npos ? std::string::npos : comma - at), p.label));
      if (comma == std::string::npos) break;
      at = comma + 1;
    }
    if (keys.front().factor != 1.0) {
      throw UsageError(fmt::format("--parameter '{}': the first key is the parameter itself; a factor goes on a tied key", p.label));
    }
    p.key = keys.front().key;
    for (Parameter::Tie& tie : keys) {
      if (!keys_set.insert(tie.key).second) throw UsageError(fmt::format("--parameter: '{}' is set twice", tie.key));
      for (std::size_t s = 0; s < problem.scenes.size(); ++s) {
        const sim::EngineInfo& engine = *problem.scenes[s].engine;
        const sim::Field* field = sim::find_parameter(engine.scene, tie.key);
        if (field == nullptr || !sim::is_numeric(*field)) {
          throw UsageError(fmt::format("--parameter '{}' is not a numeric parameter of {}{}{}", tie.key, problem.scenes[s].kind,
                                       problem.scenes.size() > 1 ? " (" + problem.scene_names[s] + ")" : std::string(),
                                       sim::did_you_mean(tie.key, sim::numeric_parameter_keys(engine.scene))));
        }
        if (!p.found) p.field = *field, p.found = true;
        if (s == 0) tie.field = *field;
        if (field->type != p.field.type || field->dimension != p.field.dimension) {
          throw UsageError(fmt::format("--parameter '{}': {} is not of {}'s kind (a tied key takes the parameter's unit)", p.label, tie.key, p.key));
        }
      }
    }
    p.ties.assign(keys.begin() + 1, keys.end());
    p.low = value_of(p.field, options.lows[i], "--low");
    p.high = value_of(p.field, options.highs[i], "--high");
    if (p.field.type == sim::FieldType::Quantity) {
      if (const auto unit = written_unit(options.lows[i], p.field.dimension)) p.field.display_unit = unit->symbol;
    }
    if (!(p.high > p.low)) throw UsageError(fmt::format("--high must lie above --low ({})", p.key));
    for (const double v : {p.low, p.high}) {
      const std::string problem_text = sim::range_violation(p.field, v);
      if (!problem_text.empty()) throw UsageError(fmt::format("--low/--high: {} = {}: {}", p.key, sim::show_value(p.field, v), problem_text));
      for (const Parameter::Tie& tie : p.ties) {
        const std::string tied_problem = sim::range_violation(tie.field, tie.factor * v);
        if (!tied_problem.empty()) {
          throw UsageError(fmt::format("--low/--high: the tied {} = {}: {}", tie.key, sim::show_value(p.field, tie.factor * v), tied_problem));
        }
      }
    }
    p.tolerance = options.tolerances.empty() ? 1e-3 * (p.high - p.low) : value_of(p.field, options.tolerances[i], "--tolerance");
    if (!(p.tolerance > 0.0)) throw UsageError("--tolerance must be positive");
    problem.parameters.push_back(p);
  }
  problem.seeds.assign(problem.scenes.size(), std::max(1, options.seeds));
  for (const std::string& text : options.scene_seeds) {
    const auto colon = text.rfind(':');
    const std::string scene_part = colon == std::string::npos ? std::string() : text.substr(0, colon);
    const std::string count = colon == std::string::npos ? text : text.substr(colon + 1);
    char* end = nullptr;
    const long n = std::strtol(count.c_str(), &end, 10);
    if (scene_part.empty() || count.empty() || *end != '\0' || n < 1 || n > 1000) {
      throw UsageError(fmt::format("--seeds-of '{}': write FILE:N, N a whole number 1..1000 (scenes: {})", text, fmt::join(problem.scene_names, ", ")));
    }
    bool matched = false;
    for (std::size_t s = 0; s < problem.scenes.size(); ++s) {
      if (names_scene(scene_part, problem.scene_names[s])) problem.seeds[s] = static_cast<int>(n), matched = true;
    }
    if (!matched) {
      throw UsageError(fmt::format("--seeds-of '{}': no scene '{}' on the command line (scenes: {})", text, scene_part,
                                   fmt::join(problem.scene_names, ", ")));
    }
  }
  for (std::size_t r = 0; r < options.responses.size(); ++r) {
    Response response = resolve_response(problem, options.responses[r]);
    const sim::Field field = response.spec->dimension == sim::Dimension::Dimensionless
                                 ? sim::real_field(response.name, response.spec->doc)
                                 : sim::quantity_field(response.name, response.spec->dimension, sim::si_symbol(response.spec->dimension),
                                                       response.spec->doc);
    response.target = value_of(field, options.targets[r], "--target");
    if (const auto unit = written_unit(options.targets[r], response.spec->dimension)) {
      response.unit = " " + unit->symbol;
      response.unit_to_si = unit->to_si;
    }
    problem.responses.push_back(response);
  }
  return problem;
}

// One evaluated point: each response's mean over the seeds and their standard deviation, and how
// many of those seeds gave a stand-in for it (sim::TrialOutcome::stand_ins) rather than a value.
struct Point {
  std::vector<double> x;
  std::vector<double> mean, spread;
  std::vector<int> stand_ins;
  bool measured(std::size_t r) const { return stand_ins[r] == 0; }
};

// Runs points on the evaluator: every scene that gives a requested response, at its seeds (the
// scene's seed, + 1, ...: the same at every point, common random numbers), all of a batch's
// runs mapped at once. The responses are summed in seed order, so the means do not depend on how
// many run at once; each point is printed as soon as it and those before it are known. With a
// journal, every finished run is appended to it, and a run already there is taken from it.
class PointRunner {
 public:
  PointRunner(const Problem& problem, const CalibrateOptions& options, const std::atomic<bool>& stop, std::ostream& out)
      : problem_(problem), stop_(stop), out_(out), evaluator_(evaluation::make_evaluator(options.jobs)) {
    for (const auto& r : problem.responses) {
      if (std::find(scenes_.begin(), scenes_.end(), r.scene) == scenes_.end()) scenes_.push_back(r.scene);
    }
    std::sort(scenes_.begin(), scenes_.end());
    for (const std::size_t scene : scenes_) {
      for (int seed = 0; seed < problem.seeds[scene]; ++seed) slots_.push_back({scene, static_cast<std::size_t>(seed)});
    }
    if (!options.journal_path.empty()) {
      journal_ = std::make_unique<RunJournal>(options.journal_path);
      journal_->set_commit(kCommit);
      out_ << fmt::format("journal {}: {} run(s) from earlier calls{}\n", journal_->path(), journal_->size(),
                          journal_->dropped_partial_lines() > 0 ? " (a last line cut short was dropped)" : "");
      out_.flush();
    }
  }

  // Runs a point of the scene that gives response r.
  int seeds(std::size_t r) const { return problem_.seeds[problem_.responses[r].scene]; }
  // "2 seeds", or "seeds: repose_large.yaml 9, drum.yaml 2" where the scenes differ.
  std::string seeds_text() const {
    if (seeds_uniform()) return fmt::format("{} seed{}", problem_.seeds[scenes_.front()], problem_.seeds[scenes_.front()] > 1 ? "s" : "");
    std::vector<std::string> each;
    for (const std::size_t scene : scenes_) each.push_back(fmt::format("{} {}", problem_.scene_names[scene], problem_.seeds[scene]));
    return fmt::format("seeds: {}", fmt::join(each, ", "));
  }
  // For the JSON: the seeds a point, one number where every scene has the same.
  nlohmann::json seeds_json() const {
    if (seeds_uniform()) return problem_.seeds[scenes_.front()];
    nlohmann::json each = nlohmann::json::object();
    for (const std::size_t scene : scenes_) each[problem_.scene_names[scene]] = problem_.seeds[scene];
    return each;
  }
  bool seeds_uniform() const {
    return std::all_of(scenes_.begin(), scenes_.end(), [&](std::size_t s) { return problem_.seeds[s] == problem_.seeds[scenes_.front()]; });
  }
  const std::vector<Point>& points() const { return points_; }

  // Evaluates xs (in order) and returns their indices in points().
  std::vector<std::size_t> run(const std::vector<std::vector<double>>& xs) {
    const std::size_t first = points_.size();
    const std::size_t per_point = slots_.size();
    const std::size_t tasks = xs.size() * per_point;
    // values[point][response][seed]; stand_ins[point][response] counts the seeds that gave none
    std::vector<std::vector<std::vector<double>>> values(xs.size());
    for (auto& v : values) {
      for (std::size_t r = 0; r < problem_.responses.size(); ++r) v.emplace_back(static_cast<std::size_t>(seeds(r)));
    }
    std::vector<std::vector<int>> stand_ins(xs.size(), std::vector<int>(problem_.responses.size(), 0));
    // Task t is point t / per_point, in the scene and at the seed of the slot its remainder names.
    auto scene_of = [&](std::size_t t) { return slots_[t % per_point].scene; };
    auto seed_of = [&](std::size_t t) { return slots_[t % per_point].seed; };
    std::vector<evaluation::Request> requests;
    std::vector<std::string> keys(tasks);
    std::vector<const RunJournal::Run*> journaled(tasks, nullptr);
    for (std::size_t t = 0; t < tasks; ++t) {
      const std::size_t point = t / per_point, scene = scene_of(t);
      const std::size_t seed = seed_of(t);
      const LoadedScene& loaded = problem_.scenes[scene];
      evaluation::Request request;
      request.id = t;
      request.engine = loaded.engine;
      request.parameters = loaded.parameters;
      for (std::size_t i = 0; i < xs[point].size(); ++i) problem_.parameters[i].set(request.parameters, xs[point][i]);
      if (loaded.engine->check) loaded.engine->check(request.parameters);
      request.trial = static_cast<int>(first + point) + 1;
      request.seed = loaded.seed + seed;
      if (loaded.engine->cost) request.cost = loaded.engine->cost(request.parameters);
      if (journal_) {
        keys[t] = RunJournal::key_of(loaded.kind, request.parameters, request.seed, &loaded.engine->scene);
        journaled[t] = journal_->find(keys[t]);
        // (a run of a journal from before threads left the key: found where its threads are these)
        if (journaled[t] == nullptr) {
          journaled[t] = journal_->find(RunJournal::key_of(loaded.kind, request.parameters, request.seed, &loaded.engine->scene, true));
        }
        // (a run kept without a response asked for now, e.g. one an engine added since, runs again)
        if (journaled[t] != nullptr && !gives_all(scene, journaled[t]->responses)) journaled[t] = nullptr;
        if (journaled[t] != nullptr) continue;
      }
      requests.push_back(std::move(request));
    }
    std::vector<int> remaining(xs.size(), static_cast<int>(per_point)), reused(xs.size(), 0);
    std::vector<Point> done(xs.size());
    std::vector<evaluation::Result> failures;
    std::size_t printed = 0;
    auto finished = [&](std::size_t point) {
      if (--remaining[point] > 0) return;
      done[point] = summarise(xs[point], values[point], stand_ins[point]);
      while (printed < xs.size() && remaining[printed] == 0) {
        print(first + printed, done[printed], reused[printed] == static_cast<int>(per_point));
        ++printed;
      }
    };
    // The journal's runs first (a point wholly there printed at once), then the rest run.
    for (std::size_t t = 0; t < tasks; ++t) {
      if (journaled[t] == nullptr) continue;
      sim::TrialOutcome outcome;
      outcome.responses = journaled[t]->responses;
      outcome.stand_ins = journaled[t]->stand_ins;
      if (journaled[t]->commit != kCommit) other_commits_.insert(journaled[t]->commit.empty() ? "(not said)" : journaled[t]->commit);
      record(outcome, xs[t / per_point], scene_of(t), seed_of(t), values[t / per_point], stand_ins[t / per_point]);
      ++reused[t / per_point];
      finished(t / per_point);
    }
    if (!other_commits_.empty() && !warned_commits_) {
      out_ << fmt::format("note: runs taken from the journal were made by commit {}, this program is {}: if an engine changed "
                          "between them, start a new journal\n",
                          fmt::join(other_commits_, ", "), kCommit);
      warned_commits_ = true;
    }
    const std::size_t to_run = requests.size();
    std::size_t ran = 0;
    const auto batch_start = std::chrono::steady_clock::now();
    evaluator_->map(std::move(requests));
    while (evaluator_->outstanding() > 0) {
      if (stop_.load()) evaluator_->cancel();
      for (auto& result : evaluator_->synchronize_some(std::chrono::milliseconds(100))) {
        const std::size_t t = result.id, point = t / per_point;
        if (result.status != "done") {
          failures.push_back(std::move(result));
          continue;
        }
        try {
          if (journal_) {
            journal_->append(keys[t], about(xs[point], scene_of(t), seed_of(t), result.outcome), result.outcome.responses,
                             result.outcome.stand_ins);
          }
          record(result.outcome, xs[point], scene_of(t), seed_of(t), values[point], stand_ins[point]);
        } catch (const std::exception& error) {
          result.status = "failed";
          result.message = error.what();
          failures.push_back(std::move(result));
          continue;
        }
        ++ran;
        // Where runs take a while (a DEM scene: minutes), each one as it finishes, since a point
        // waits for all its runs and the costliest run first.
        if (std::chrono::steady_clock::now() - batch_start > kProgressAfter) progress(ran, to_run, t, first + point, result.outcome);
        finished(point);
      }
    }
    if (!failures.empty()) {
      const auto first_failure = std::min_element(failures.begin(), failures.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
      if (std::any_of(failures.begin(), failures.end(), [](const auto& f) { return f.status == "cancelled"; })) throw sim::Cancelled();
      const std::size_t point = first_failure->id / per_point;
      throw std::runtime_error(fmt::format("{} at {}: {}", problem_.scene_names[scene_of(first_failure->id)], describe(xs[point]), first_failure->message));
    }
    std::vector<std::size_t> indices;
    for (auto& p : done) {
      indices.push_back(points_.size());
      points_.push_back(std::move(p));
    }
    return indices;
  }

 private:
  static constexpr std::chrono::seconds kProgressAfter{5};

  // Whether `responses` hold a finite value of every response asked of `scene`.
  bool gives_all(std::size_t scene, const std::map<std::string, double>& responses) const {
    for (const auto& r : problem_.responses) {
      if (r.scene != scene) continue;
      const auto it = responses.find(r.name);
      if (it == responses.end() || !std::isfinite(it->second)) return false;
    }
    return true;
  }

  void progress(std::size_t ran, std::size_t to_run, std::size_t task, std::size_t point, const sim::TrialOutcome& outcome) const {
    const std::size_t scene = slots_[task % slots_.size()].scene;
    std::string line = fmt::format("    (run {}: {} seed {} done", point + 1, problem_.scene_names[scene],
                                   problem_.scenes[scene].seed + slots_[task % slots_.size()].seed);
    for (const auto& response : problem_.responses) {
      if (response.scene != scene) continue;
      const auto it = outcome.responses.find(response.name);
      if (it == outcome.responses.end()) continue;
      line += fmt::format(", {} = {:.6g}{}", response.name, response.shown(it->second), response.unit);
      if (outcome.stand_ins.contains(response.name)) {
        const auto why = outcome.notes.find(response.name);
        line += why != outcome.notes.end() ? fmt::format(" (a stand-in: {})", why->second) : std::string(" (a stand-in, not a measurement)");
      }
    }
    const auto wall = outcome.diagnostics.find("wall_time_s");
    if (wall != outcome.diagnostics.end()) line += fmt::format(" in {:.0f} s", wall->second);
    out_ << line << fmt::format("; {} of {} runs of this batch)\n", ran, to_run);
    out_.flush();
  }

  // What a journal line says of its run for a reader.
  nlohmann::json about(const std::vector<double>& x, std::size_t scene, std::size_t seed, const sim::TrialOutcome& outcome) const {
    nlohmann::json values = nlohmann::json::object();
    for (std::size_t i = 0; i < x.size(); ++i) {
      values[problem_.parameters[i].key] = x[i];
      for (const Parameter::Tie& tie : problem_.parameters[i].ties) values[tie.key] = tie.factor * x[i];
    }
    nlohmann::json json = {{"scene", problem_.scene_names[scene]}, {"simulator", problem_.scenes[scene].kind}, {"values", values},
                           {"seed", problem_.scenes[scene].seed + seed}};
    nlohmann::json diagnostics = nlohmann::json::object();  // (finite ones: JSON has no NaN)
    for (const auto& [name, value] : outcome.diagnostics) {
      if (std::isfinite(value)) diagnostics[name] = value;
    }
    json["diagnostics"] = diagnostics;
    return json;
  }

  void record(const sim::TrialOutcome& outcome, const std::vector<double>& x, std::size_t scene, std::uint64_t seed,
              std::vector<std::vector<double>>& values, std::vector<int>& stand_ins) const {
    for (std::size_t r = 0; r < problem_.responses.size(); ++r) {
      if (problem_.responses[r].scene != scene) continue;
      const auto it = outcome.responses.find(problem_.responses[r].name);
      if (it == outcome.responses.end() || !std::isfinite(it->second)) {
        throw std::runtime_error(fmt::format("{} gave no finite {} (seed {}) at {}", problem_.scene_names[scene], problem_.responses[r].name,
                                             problem_.scenes[scene].seed + seed, describe(x)));
      }
      values[r][seed] = it->second;
      if (outcome.stand_ins.contains(problem_.responses[r].name)) ++stand_ins[r];
    }
  }

  Point summarise(const std::vector<double>& x, const std::vector<std::vector<double>>& values, const std::vector<int>& stand_ins) const {
    Point p{x, {}, {}, stand_ins};
    for (const auto& per_seed : values) {
      double sum = 0.0, sum_sq = 0.0;
      for (const double v : per_seed) {
        sum += v;
        sum_sq += v * v;
      }
      const double n = static_cast<double>(per_seed.size());
      const double mean = sum / n;
      p.mean.push_back(mean);
      p.spread.push_back(n > 1 ? std::sqrt(std::max(0.0, (sum_sq - n * mean * mean) / (n - 1))) : 0.0);
    }
    return p;
  }

  void print(std::size_t index, const Point& p, bool journaled) const {
    std::string line = fmt::format("  run {:>2}: {}", index + 1, describe(p.x));
    for (std::size_t r = 0; r < problem_.responses.size(); ++r) {
      const Response& response = problem_.responses[r];
      line += fmt::format("  {} = {:.6g}{}", response.name, response.shown(p.mean[r]), response.unit);
      if (seeds(r) > 1) line += fmt::format(" (sd {:.3g})", response.shown(p.spread[r]));
      if (!p.measured(r)) line += fmt::format(" [{} of {} a stand-in]", p.stand_ins[r], seeds(r));
    }
    if (slots_.size() > scenes_.size()) line += fmt::format("  [{}]", seeds_text());
    if (journaled) line += "  (from the journal)";
    out_ << line << '\n';
    out_.flush();  // each point as soon as it is known (a DEM point takes minutes)
  }

 public:
  std::string describe(const std::vector<double>& x) const {
    std::string text;
    for (std::size_t i = 0; i < x.size(); ++i) {
      text += fmt::format("{}{} = {}", i ? ", " : "", problem_.parameters[i].label, sim::show_value(problem_.parameters[i].field, x[i]));
    }
    return text;
  }

 private:
  const Problem& problem_;
  const std::atomic<bool>& stop_;
  std::ostream& out_;
  struct Slot {
    std::size_t scene, seed;
  };
  std::vector<Slot> slots_;  // the runs of one point: each scene's seeds in turn
  std::unique_ptr<evaluation::Evaluator> evaluator_;
  std::vector<std::size_t> scenes_;
  std::vector<Point> points_;
  std::unique_ptr<RunJournal> journal_;
  std::set<std::string> other_commits_;  // of the runs taken from the journal, where not this program's
  bool warned_commits_ = false;
};

std::string simulators_of(const Problem& problem) {
  std::vector<std::string> kinds;
  for (const auto& s : problem.scenes) {
    if (std::find(kinds.begin(), kinds.end(), s.kind) == kinds.end()) kinds.push_back(s.kind);
  }
  return fmt::format("{}", fmt::join(kinds, ", "));
}

// One parameter, one response: regula falsi with the Illinois modification (the retained end's
// value is halved when the same end survives twice), which keeps bisection's guarantee and
// converges fast on smooth responses. A point where a seed gave a stand-in (a heap's column that
// stood, reported as 90 deg) says on which side of the target it lies, not by how much: the
// bracket keeps its sign, but bisects where an end holds one, and neither the answer's
// interpolation nor its uncertainty uses such a point's value.
int calibrate_bracket(const Problem& problem, const CalibrateOptions& options, PointRunner& evaluator, std::ostream& out) {
  const Parameter& parameter = problem.parameters.front();
  const Response& response = problem.responses.front();
  const double target = response.target;
  const int max_runs = options.max_runs > 0 ? options.max_runs : 20;
  struct End {
    double f = 0.0;  // the point's mean less the target
    bool measured = true;
  };
  auto evaluate = [&](double x) {
    const Point& p = evaluator.points()[evaluator.run({{x}}).front()];
    return End{p.mean.front() - target, p.measured(0)};
  };
  out << fmt::format("calibrating {} of {} so that {} = {:.6g}{}\n", parameter.label, simulators_of(problem), response.name,
                     response.shown(target), response.unit);
  double low = parameter.low, high = parameter.high;
  End at_low = evaluate(low);
  End at_high = evaluate(high);
  if (at_low.f * at_high.f > 0.0) {
    throw std::runtime_error(fmt::format("the target is not bracketed: {} is {:.6g}{} at {} and {:.6g}{} at {}; widen --low/--high",
                                         response.name, response.shown(at_low.f + target), response.unit, sim::show_value(parameter.field, low),
                                         response.shown(at_high.f + target), response.unit, sim::show_value(parameter.field, high)));
  }
  int side = 0;
  auto interpolated = [&] { return (low * at_high.f - high * at_low.f) / (at_high.f - at_low.f); };
  while (high - low > parameter.tolerance && static_cast<int>(evaluator.points().size()) < max_runs && at_low.f != 0.0 && at_high.f != 0.0) {
    double x = at_low.measured && at_high.measured ? interpolated() : 0.5 * (low + high);
    if (!(x > low && x < high)) x = 0.5 * (low + high);
    const End at_x = evaluate(x);
    if (at_x.f * at_high.f > 0.0) {
      high = x;
      at_high = at_x;
      if (side == -1) at_low.f *= 0.5;
      side = -1;
    } else {
      low = x;
      at_low = at_x;
      if (side == 1) at_high.f *= 0.5;
      side = 1;
    }
    if (at_x.f == 0.0 && at_x.measured) low = high = x;
  }
  const bool ends_measured = at_low.measured && at_high.measured;
  const double estimate = at_low.f == at_high.f || !ends_measured ? 0.5 * (low + high) : interpolated();
  const double result = std::clamp(estimate, low, high);
  // How far the response's own scatter leaves the answer uncertain: the standard error of the
  // mean at the nearest points on either side, over the local slope between them.
  double uncertainty = std::numeric_limits<double>::quiet_NaN();
  const Point* below = nullptr;
  const Point* above = nullptr;
  for (const auto& e : evaluator.points()) {
    if (e.x[0] <= result && (below == nullptr || e.x[0] > below->x[0])) below = &e;
    if (e.x[0] >= result && (above == nullptr || e.x[0] < above->x[0])) above = &e;
  }
  const int seeds = evaluator.seeds(0);
  const bool neighbours_measured = below != nullptr && above != nullptr && below->measured(0) && above->measured(0);
  if (seeds > 1 && neighbours_measured && above->x[0] > below->x[0]) {
    const double slope = (above->mean[0] - below->mean[0]) / (above->x[0] - below->x[0]);
    const double noise = 0.5 * (below->spread[0] + above->spread[0]) / std::sqrt(static_cast<double>(seeds));
    if (slope != 0.0) uncertainty = noise / std::abs(slope);
  }
  if (!ends_measured) {
    out << fmt::format("  (an end of the bracket holds a stand-in for {}: the answer is the bracket's middle, and {})\n", response.name,
                       neighbours_measured ? "the uncertainty the scatter of its measured neighbours"
                                           : "no uncertainty from the scatter is given; narrow --low/--high or add seeds");
  }
  const sim::Field& field = parameter.field;
  out << fmt::format("{} = {}{}  (bracket {} .. {}, {} runs of {})\n", parameter.label, sim::show_value(field, result),
                     std::isfinite(uncertainty) ? " +- " + sim::show_value(field, uncertainty) + " from the response's scatter" : std::string(),
                     sim::show_value(field, low), sim::show_value(field, high), evaluator.points().size(), evaluator.seeds_text());
  if (!options.json_path.empty()) {
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& e : evaluator.points()) {
      runs.push_back({{"value", e.x[0]}, {"response", e.mean[0]}, {"spread", e.spread[0]}, {"stand_ins", e.stand_ins[0]}});
    }
    nlohmann::json json = {{"simulator", simulators_of(problem)}, {"parameter", parameter.label}, {"response", response.name},
                           {"target", target}, {"value", result}, {"bracket", {low, high}}, {"runs", runs}};
    if (std::isfinite(uncertainty)) json["uncertainty"] = uncertainty;
    json["estimate"] = ends_measured ? "interpolated" : "bracket middle";
    write_json(options.json_path, json);
  }
  return 0;
}

int check_surface_answer(const Problem& problem, const CalibrateOptions& options, PointRunner& evaluator, const TargetSolution& solution,
                         const std::vector<double>& scales, const nlohmann::json& rounds_json, std::ostream& out);

// Several parameters: a face-centred central composite design in the box, a full quadratic per
// response on the points inside the box, the point where the surfaces come nearest the targets;
// then a box half as wide about that point (kept inside the bounds), `rounds` times; finally a run
// at the answer checks it.
int calibrate_surface(const Problem& problem, const CalibrateOptions& options, PointRunner& evaluator, std::ostream& out) {
  const std::size_t k = problem.parameters.size(), m = problem.responses.size();
  const int rounds = std::max(1, options.rounds);
  constexpr double kShrink = 0.5;
  std::vector<double> low, high, targets;
  for (const auto& p : problem.parameters) low.push_back(p.low), high.push_back(p.high);
  for (const auto& r : problem.responses) targets.push_back(r.target);
  std::vector<std::string> goal;
  for (const auto& r : problem.responses) goal.push_back(fmt::format("{} = {:.6g}{}", r.name, r.shown(r.target), r.unit));
  std::vector<std::string> keys;
  for (const auto& p : problem.parameters) keys.push_back(p.label);
  out << fmt::format("calibrating {} of {} so that {}\n", fmt::join(keys, ", "), simulators_of(problem), fmt::join(goal, ", "));

  std::vector<double> box_low = low, box_high = high;
  TargetSolution solution;
  std::vector<double> scales(m, 1.0);
  nlohmann::json rounds_json = nlohmann::json::array();
  for (int round = 1; round <= rounds; ++round) {
    std::vector<std::vector<double>> fresh;
    for (const auto& coded : face_centred_design(static_cast<int>(k))) {
      const std::vector<double> x = design_point(coded, box_low, box_high);
      const bool known = std::any_of(evaluator.points().begin(), evaluator.points().end(), [&](const Point& p) { return p.x == x; });
      if (!known) fresh.push_back(x);
    }
    if (options.max_runs > 0 && evaluator.points().size() + fresh.size() + 1 > static_cast<std::size_t>(options.max_runs)) {
      if (round == 1) throw UsageError(fmt::format("--max-runs {} is less than one design and its check ({} runs)", options.max_runs, fresh.size() + 1));
      out << fmt::format("  (--max-runs {} reached: no round {})\n", options.max_runs, round);
      break;
    }
    out << fmt::format("round {}: {} .. {}\n", round, evaluator.describe(box_low), evaluator.describe(box_high));
    out.flush();  // (its first point may take hours)
    evaluator.run(fresh);
    auto inside = [&](const std::vector<double>& x) {
      for (std::size_t i = 0; i < k; ++i) {
        const double slack = 1e-12 * (high[i] - low[i]);
        if (x[i] < box_low[i] - slack || x[i] > box_high[i] + slack) return false;
      }
      return true;
    };
    // Each response's surface on the points inside the box where every seed measured it: a
    // stand-in (a heap's column that stood, reported as 90 deg) is no value of the response, and
    // one among four seeds would move the mean, the surface and the seeds' pooled scatter.
    const std::size_t coefficients = (k + 1) * (k + 2) / 2;
    std::vector<QuadraticSurface> surfaces;
    std::size_t points_inside = 0;
    for (const auto& p : evaluator.points()) points_inside += inside(p.x) ? 1 : 0;
    nlohmann::json r2 = nlohmann::json::array(), left_out = nlohmann::json::object();
    for (std::size_t r = 0; r < m; ++r) {
      const Response& response = problem.responses[r];
      std::vector<std::vector<double>> xs;
      std::vector<double> ys;
      std::vector<std::size_t> without;  // run numbers, as printed
      for (std::size_t i = 0; i < evaluator.points().size(); ++i) {
        const Point& p = evaluator.points()[i];
        if (!inside(p.x)) continue;
        if (!p.measured(r)) {
          without.push_back(i + 1);
          continue;
        }
        xs.push_back(p.x);
        ys.push_back(p.mean[r]);
      }
      if (!without.empty()) {
        out << fmt::format("  {}'s surface leaves out run{} {} (a seed's value there a stand-in, not a measurement)\n", response.name,
                           without.size() > 1 ? "s" : "", fmt::join(without, ", "));
        left_out[response.name] = without;
      }
      if (xs.size() < coefficients) {
        throw std::runtime_error(fmt::format("{} was measured at {} of the box's {} points, and its quadratic surface in {} parameters has {} "
                                             "coefficients; a box clear of the stand-ins (other --low/--high) gives one",
                                             response.name, xs.size(), points_inside, k, coefficients));
      }
      try {
        surfaces.emplace_back(xs, ys);
      } catch (const stats::SingularModel& error) {
        throw std::runtime_error(fmt::format("{}'s surface on the {} points where it was measured: {}; a box clear of the stand-ins "
                                             "(other --low/--high) gives one",
                                             response.name, xs.size(), error.what()));
      }
      r2.push_back(surfaces.back().r2());
      // The scale of a response's misfit: the spread of its values over the first box.
      if (round == 1) {
        const auto [lo, hi] = std::minmax_element(ys.begin(), ys.end());
        scales[r] = std::max({*hi - *lo, 1e-12 * std::abs(targets[r]), std::numeric_limits<double>::min()});
      }
    }
    solution = solve_targets(surfaces, targets, scales, box_low, box_high);
    std::string predicted;
    for (std::size_t r = 0; r < m; ++r) {
      const Response& response = problem.responses[r];
      predicted += fmt::format("{}{} {:.6g}{} (surface R2 {:.4f})", r ? ", " : "", response.name, response.shown(solution.predicted[r]), response.unit,
                               surfaces[r].r2());
    }
    out << fmt::format("  the surfaces predict {} at {}{}\n", predicted, evaluator.describe(solution.x), solution.on_bound ? " (at the box's edge)" : "");
    rounds_json.push_back({{"low", box_low}, {"high", box_high}, {"points", points_inside}, {"surface_r2", r2},
                           {"predicted_at", solution.x}, {"predicted", solution.predicted}, {"misfit", solution.misfit}});
    if (!left_out.empty()) rounds_json.back()["left_out"] = left_out;
    bool narrow = true;
    for (std::size_t i = 0; i < k; ++i) narrow = narrow && box_high[i] - box_low[i] <= problem.parameters[i].tolerance;
    if (narrow) break;
    for (std::size_t i = 0; i < k; ++i) {
      const double half = 0.5 * kShrink * (box_high[i] - box_low[i]);
      const double centre = std::clamp(solution.x[i], low[i] + half, high[i] - half);
      box_low[i] = centre - half;
      box_high[i] = centre + half;
    }
  }
  return check_surface_answer(problem, options, evaluator, solution, scales, rounds_json, out);
}

// The surface calibration's end: a run at the answer checks it; the answer with its uncertainty
// from the responses' scatter, whether the targets are met, and the JSON.
int check_surface_answer(const Problem& problem, const CalibrateOptions& options, PointRunner& evaluator, const TargetSolution& solution,
                         const std::vector<double>& scales, const nlohmann::json& rounds_json, std::ostream& out) {
  const std::size_t k = problem.parameters.size(), m = problem.responses.size();
  std::vector<double> targets;
  for (const auto& r : problem.responses) targets.push_back(r.target);
  const auto known = std::find_if(evaluator.points().begin(), evaluator.points().end(), [&](const Point& p) { return p.x == solution.x; });
  out << "check at the answer:";
  if (known != evaluator.points().end()) out << fmt::format(" run {} above", known - evaluator.points().begin() + 1);
  out << '\n';
  const Point check = known != evaluator.points().end() ? *known : evaluator.points()[evaluator.run({solution.x}).front()];
  // Reached: every response measured at the answer and within three standard errors of its target
  // (with one seed, within 1 % of the spread its values had over the first box); the seeds' scatter
  // pooled over the points where every seed measured the response.
  bool reached = true;
  std::vector<double> noise(m, 0.0);
  for (std::size_t r = 0; r < m; ++r) {
    double pooled = 0.0;
    std::size_t pooled_points = 0;
    for (const auto& p : evaluator.points()) {
      if (!p.measured(r)) continue;
      pooled += p.spread[r] * p.spread[r];
      ++pooled_points;
    }
    const int seeds = evaluator.seeds(r);
    noise[r] = seeds > 1 && pooled_points > 0 ? std::sqrt(pooled / static_cast<double>(pooled_points)) / std::sqrt(static_cast<double>(seeds)) : 0.0;
    const double allowed = seeds > 1 ? 3.0 * noise[r] : 0.01 * scales[r];
    reached = reached && check.measured(r) && std::abs(check.mean[r] - targets[r]) <= allowed;
  }
  // The answer's uncertainty from the responses' scatter: cov x = (J' S^-1 J)^-1, S the squared
  // standard errors, J the surfaces' slopes at the answer.
  std::vector<double> uncertainty(k, std::numeric_limits<double>::quiet_NaN());
  bool scattered = true;  // every response's mean over several seeds
  for (std::size_t r = 0; r < m; ++r) scattered = scattered && evaluator.seeds(r) > 1;
  if (scattered) {
    Eigen::MatrixXd weighted = solution.jacobian;
    for (std::size_t r = 0; r < m; ++r) weighted.row(static_cast<Eigen::Index>(r)) /= std::max(noise[r], std::numeric_limits<double>::min());
    const Eigen::MatrixXd information = weighted.transpose() * weighted;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(information);
    if (lu.isInvertible()) {
      const Eigen::MatrixXd covariance = lu.inverse();
      for (std::size_t i = 0; i < k; ++i) uncertainty[i] = std::sqrt(std::max(0.0, covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i))));
    }
  }
  std::vector<std::string> answer;
  for (std::size_t i = 0; i < k; ++i) {
    const sim::Field& field = problem.parameters[i].field;
    answer.push_back(sim::show_value(field, solution.x[i]) +
                     (std::isfinite(uncertainty[i]) ? " +- " + sim::show_value(field, uncertainty[i]) : std::string()));
  }
  std::vector<std::string> rows;
  for (std::size_t r = 0; r < m; ++r) {
    const Response& response = problem.responses[r];
    rows.push_back(fmt::format("{} {:.6g} against {:.6g}{}{}", response.name, response.shown(check.mean[r]), response.shown(targets[r]), response.unit,
                               check.measured(r) ? "" : fmt::format(" ({} of the seeds a stand-in)", check.stand_ins[r])));
  }
  for (std::size_t i = 0; i < k; ++i) out << fmt::format("{} = {}\n", problem.parameters[i].label, answer[i]);
  out << fmt::format("  {}; {} runs of {}{}\n", fmt::join(rows, ", "), evaluator.points().size(), evaluator.seeds_text(),
                     scattered ? " (+- from the responses' scatter)" : "");
  if (!reached) {
    out << fmt::format("the targets are NOT met together within --low/--high: this is the nearest point{}; the runs above map the responses "
                       "over the box\n",
                       solution.on_bound ? " (at the box's edge: the answer may lie beyond it)" : "");
  }
  if (!options.json_path.empty()) {
    nlohmann::json parameters = nlohmann::json::array(), responses = nlohmann::json::array(), runs = nlohmann::json::array();
    for (const auto& p : problem.parameters) {
      nlohmann::json parameter = {{"key", p.key}, {"low", p.low}, {"high", p.high}};
      for (const Parameter::Tie& tie : p.ties) parameter["tied"].push_back({{"key", tie.key}, {"factor", tie.factor}});
      parameters.push_back(parameter);
    }
    for (std::size_t r = 0; r < m; ++r) {
      responses.push_back({{"name", problem.responses[r].name}, {"scene", problem.scene_names[problem.responses[r].scene]},
                           {"target", targets[r]}, {"check", check.mean[r]}, {"standard_error", noise[r]}});
    }
    for (const auto& p : evaluator.points()) runs.push_back({{"values", p.x}, {"responses", p.mean}, {"spreads", p.spread}, {"stand_ins", p.stand_ins}});
    nlohmann::json json = {{"simulator", simulators_of(problem)}, {"parameters", parameters}, {"responses", responses},
                           {"value", solution.x}, {"reached", reached}, {"seeds", evaluator.seeds_json()}, {"rounds", rounds_json}, {"runs", runs}};
    nlohmann::json sd = nlohmann::json::array();
    for (const double u : uncertainty) sd.push_back(std::isfinite(u) ? nlohmann::json(u) : nlohmann::json());
    json["uncertainty"] = sd;
    write_json(options.json_path, json);
  }
  return 0;
}

}  // namespace

int command_calibrate(const CalibrateOptions& options, const std::atomic<bool>& stop, std::ostream& out) {
  const Problem problem = read_problem(options);
  PointRunner evaluator(problem, options, stop, out);
  return problem.parameters.size() == 1 ? calibrate_bracket(problem, options, evaluator, out)
                                         : calibrate_surface(problem, options, evaluator, out);
}

}  // namespace ptdoe::doe
