// The `doe` command: parses the command line and hands over to the ptdoe::doe library.

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <csignal>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "ptdoe/doe/commands.hpp"
#include "ptdoe/doe/version.hpp"
#include "ptdoe/evaluation/mpi.hpp"
#include "registry/registry.hpp"
#include "ptdoe/sim/schema.hpp"

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) {
  // The store is consistent at every moment, so a second signal may end the process at once.
  if (g_stop.exchange(true)) _exit(ptdoe::doe::kExitInterrupted);
}

void install_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

// Validators whose messages say what is allowed in words (CLI11's PositiveNumber prints the
// whole range of a double, 300 digits long).
CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value)) return "'" + text + "' is not a number";
        return value > 0.0 ? std::string() : "must be above 0, not " + text;
      },
      "NUMBER > 0");
}

CLI::Validator whole_number(long low, long high) {
  return CLI::Validator(
      [low, high](std::string& text) -> std::string {
        long value = 0;
        if (!CLI::detail::lexical_cast(text, value)) return "'" + text + "' is not a whole number";
        if (value < low || value > high) return fmt::format("must be a whole number from {} to {}, not {}", low, high, text);
        return {};
      },
      fmt::format("INT in {}..{}", low, high));
}

// The subcommand named on the command line, if any.
const CLI::App* chosen_subcommand(const CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') continue;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      if (sub->get_name() == word) return sub;
    }
    return nullptr;
  }
  return nullptr;
}

std::vector<std::string> option_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* option : app.get_options()) {
    for (const auto& name : option->get_lnames()) names.push_back("--" + name);
    for (const auto& name : option->get_snames()) names.push_back("-" + name);
  }
  return names;
}

// " (did you mean '--resume'?)" for every option of the command line that the command lacks.
std::string option_hints(const CLI::App& app, const CLI::App* sub, int argc, char** argv) {
  std::vector<std::string> known = option_names(app);
  if (sub != nullptr) {
    const auto more = option_names(*sub);
    known.insert(known.end(), more.begin(), more.end());
  }
  std::string out;
  for (int i = 1; i < argc; ++i) {
    std::string word = argv[i];
    if (word == "--") break;
    if (word.size() < 2 || word[0] != '-' || std::isdigit(static_cast<unsigned char>(word[1])) != 0) continue;
    word = word.substr(0, word.find('='));
    if (std::find(known.begin(), known.end(), word) != known.end()) continue;
    out += fmt::format("\ndoe: unknown option '{}'{}", word, ptdoe::sim::did_you_mean(word, known));
  }
  return out;
}

}  // namespace

int run_command(int argc, char** argv) {
  CLI::App app{"doe: design-of-experiments driver for particle-technology simulation"};
  app.name("doe");
  app.set_version_flag("--version", [] { return ptdoe::doe::version_text(); }, "the version, commit, compiler and libraries");
  app.require_subcommand(1);
  app.footer("doe help COMMAND shows a command's options. Exit status: 0 success, 1 an error (printed), 2 a mistake on the "
             "command line, 3 some trials failed, 130 interrupted.");

  std::string plan_path;
  std::string dir;
  std::string simulator;
  bool csv = false;
  ptdoe::doe::RunOptions options;
  bool quiet = false;
  std::string fidelity;
  const std::string fidelity_help = "fidelity preset of the engine (quick, standard, fine, ...), replacing the scene's";
  int replicates = 0;
  const std::string replicates_help = "runs of every array row, each with its own seed, replacing the plan's replicates";

  auto* plan = app.add_subcommand("plan", "print the design matrix: trial, each factor's level and value");
  plan->add_option("PLAN", plan_path, "plan file (YAML)")->required();
  plan->add_flag("--csv", csv, "comma-separated output");
  plan->add_option("--fidelity", fidelity, fidelity_help);
  plan->add_option("--replicates", replicates, replicates_help)->check(whole_number(1, 1000));
  bool estimate = false;
  std::string estimate_from;
  int estimate_jobs = 0;
  plan->add_flag("--estimate", estimate, "each trial's cost estimate and predicted time, the total, and the wall time on --jobs workers");
  plan->add_option("--from", estimate_from, "with --estimate: take the rate from this finished run of the engine")->needs("--estimate");
  plan->add_option("-j,--jobs", estimate_jobs, "with --estimate: workers (default: the cores)")->check(whole_number(1, 100000))->needs("--estimate");

  auto* run = app.add_subcommand("run", "run every trial, writing DIR/results.h5");
  run->add_option("PLAN", plan_path, "plan file (YAML)")->required();
  run->add_option("-o,--output", dir, "output directory")->required();
  run->add_option("-j,--jobs", options.jobs, "trials run at once (default: the number of cores)")->check(whole_number(1, 4096));
  run->add_flag("--resume", options.resume, "finish a stopped run: only trials missing from the store are run");
  run->add_flag("--retry-failed", options.retry_failed, "with --resume: run failed trials again");
  run->add_flag("-q,--quiet", quiet, "no progress line");
  run->add_option("--fidelity", fidelity, fidelity_help);
  run->add_option("--replicates", replicates, replicates_help)->check(whole_number(1, 1000));
  ptdoe::doe::ShardChoice part;
  auto* shard_option = run->add_option("--shard", part.shard, "run only shard K of N (K/N) into DIR/shards/K-of-N, for an array job; then doe merge DIR");
  run->add_option("--trials", part.trials, "run only these trials (1-9,12) into DIR/shards/trials-LIST; then doe merge DIR")->excludes(shard_option);

  auto* merge = app.add_subcommand("merge", "gather the shard stores under DIR/shards into DIR/results.h5");
  merge->add_option("DIR", dir, "run directory the shards were run with (-o)")->required();

  auto* status = app.add_subcommand("status", "done, failed and pending trials of a run");
  status->add_option("DIR", dir, "run directory (or its results.h5)")->required();

  auto* exporter = app.add_subcommand("export", "factors and responses of a run as a table");
  exporter->add_option("DIR", dir, "run directory (or its results.h5)")->required();
  bool table = false;
  auto* csv_flag = exporter->add_flag("--csv", csv, "comma-separated values (the default)");
  exporter->add_flag("--table", table, "an aligned table with units, for reading")->excludes(csv_flag);
  bool units = false;
  exporter->add_flag("--units", units, "CSV: each factor's and response's unit in its header cell (\"height [mm]\")");

  auto* schema = app.add_subcommand("schema", "the documented plan schema with every default");
  schema->add_option("SIMULATOR", simulator, "show only this engine's scene");

  ptdoe::doe::AnalysisSourceOptions source;
  std::string json_path;
  auto* analyze = app.add_subcommand("analyze", "regression ANOVA, Taguchi tables, optimum and weighted-mean fit");
  analyze->add_option("DIR", source.dir, "run directory");
  analyze->add_option("--csv", source.csv, "analyse a CSV table instead (one row per trial)");
  analyze->add_option("--plan", source.plan, "the plan the CSV table follows, or a revised analysis for DIR");
  analyze->add_option("--json", json_path, "also write the results as JSON");
  analyze->add_flag("--coded", source.coded, "regression on coded (-1..1) predictors");

  std::string out_dir;
  auto* report = app.add_subcommand("report", "report.md and a self-contained report.html with plots");
  report->add_option("DIR", source.dir, "run directory");
  report->add_option("--csv", source.csv, "report on a CSV table instead");
  report->add_option("--plan", source.plan, "the plan the CSV table follows, or a revised analysis for DIR");
  report->add_option("-o,--output", out_dir, "output directory")->required();
  report->add_flag("--coded", source.coded, "regression on coded (-1..1) predictors");

  auto* confirm = app.add_subcommand("confirm", "run the engine at the predicted optima and the plan's extra points");
  confirm->add_option("DIR", dir, "run directory")->required();

  std::string scene_path;
  auto* simulate = app.add_subcommand("sim", "run one scene outside a plan and print its responses");
  simulate->add_option("SCENE", scene_path, "scene file (YAML: simulator, scene, seed)")->required();
  simulate->add_option("--json", json_path, "also write the responses as JSON");
  simulate->add_option("--fidelity", fidelity, fidelity_help);
  std::string artifacts_dir;
  simulate->add_option("--artifacts", artifacts_dir, "also write every array the trial made (an angle history, a height map) as DIR/NAME.csv");

  ptdoe::doe::CalibrateOptions calibration;
  auto* calibrate = app.add_subcommand("calibrate", "set scene parameters so that responses reach targets (one, or several by a response surface)");
  calibrate->add_option("SCENE", calibration.scene_paths, "scene file(s) (YAML: simulator, scene, seed); every parameter is set in each")->required();
  // Each of these takes one value and may repeat; the i-th --low and --high go with the i-th
  // --parameter, the i-th --target with the i-th --response.
  auto repeatable = [](CLI::Option* option) { return option->allow_extra_args(false); };
  repeatable(calibrate->add_option("--parameter", calibration.parameters, "numeric scene key, e.g. contact.work_of_adhesion (repeat for several); KEY,KEY2,KEY3*F sets KEY2 to it and KEY3 to F times it"))->required();
  repeatable(calibrate->add_option("--response", calibration.responses, "engine response to match, FILE:NAME where several scenes give NAME (repeat)"))->required();
  repeatable(calibrate->add_option("--target", calibration.targets, "target value, with a unit where it has one (\"25.8 deg\"), one per --response"))->required();
  repeatable(calibrate->add_option("--low", calibration.lows, "lower end of the bracket or box (parameter value, unit allowed), one per --parameter"))->required();
  repeatable(calibrate->add_option("--high", calibration.highs, "upper end of the bracket or box, one per --parameter"))->required();
  repeatable(calibrate->add_option("--tolerance", calibration.tolerances, "stop when the bracket (box) is this narrow (default 1e-3 of it), one per --parameter"));
  calibrate->add_option("--seeds", calibration.seeds, "runs averaged at every point (seeds from the scene's)")->check(whole_number(1, 1000));
  repeatable(calibrate->add_option("--seeds-of", calibration.scene_seeds,
                                   "FILE:N, one scene's runs a point where it scatters more or less than the others (repeat)"));
  calibrate->add_option("--jobs", calibration.jobs, "runs at once (default: one per core; results do not depend on it)")
      ->check(whole_number(1, 1000));
  calibrate->add_option("--max-runs", calibration.max_runs, "most points evaluated (default 20 for one parameter; the rounds bound several)")
      ->check(whole_number(2, 10000));
  calibrate->add_option("--rounds", calibration.rounds, "several parameters: response-surface designs, each in a box half as wide (default 3)")
      ->check(whole_number(1, 20));
  calibrate->add_option("--json", calibration.json_path, "also write the result and every run as JSON");
  calibrate->add_option("--fidelity", calibration.fidelity, fidelity_help);
  calibrate->add_option("--journal", calibration.journal_path,
                        "keep every finished run in FILE (JSON lines); a run already there (same engine, parameters, seed) is not run "
                        "again, so an interrupted calibration resumes");

  // The engines' own commands (the spreading engine's `metrics`), built from their declarations.
  struct RegisteredCommand {
    const ptdoe::sim::EngineCommand* command;
    CLI::App* app;
    std::map<std::string, std::string> given;
  };
  std::vector<RegisteredCommand> engine_commands;
  for (const auto& engine : ptdoe::engines::all()) {
    for (const auto& command : engine.commands) engine_commands.push_back({&command, nullptr, {}});
  }
  for (auto& registered : engine_commands) {
    registered.app = app.add_subcommand(registered.command->name, registered.command->summary);
    for (const auto& option : registered.command->options) {
      const std::string help = option.help + (option.default_value.empty() ? "" : " (default " + option.default_value + ")");
      auto* added = registered.app->add_option(option.name, registered.given[option.name], help);
      if (option.required) added->required();
      if (option.positive_number) added->check(positive_number());
    }
  }

  std::string help_topic;
  auto* help = app.add_subcommand("help", "the commands, or one command's options");
  help->add_option("COMMAND", help_topic, "the command to explain");

  std::vector<std::string> commands;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) commands.push_back(sub->get_name());
  const std::string overview = app.help();  // once a subcommand is parsed, help() shows that one's
  if (argc < 2) {
    std::cerr << overview << "doe: a command is required: " << fmt::format("{}", fmt::join(commands, ", ")) << '\n';
    return ptdoe::doe::kExitUsage;
  }
  // An unknown command gets the nearest one suggested (CLI11 would only say one is required).
  if (argv[1][0] != '-' && std::find(commands.begin(), commands.end(), argv[1]) == commands.end()) {
    std::cerr << fmt::format("doe: unknown command '{}'{}; the commands: {} (doe help COMMAND for one's options)\n", argv[1],
                             ptdoe::sim::did_you_mean(argv[1], commands), fmt::join(commands, ", "));
    return ptdoe::doe::kExitUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    const CLI::App* sub = chosen_subcommand(app, argc, argv);
    std::cout << (sub != nullptr ? sub->help() : overview);
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion&) {
    std::cout << ptdoe::doe::version_text();
    return 0;
  } catch (const CLI::ParseError& error) {
    const CLI::App* sub = chosen_subcommand(app, argc, argv);
    std::cerr << "doe: " << error.what() << option_hints(app, sub, argc, argv) << '\n'
              << fmt::format("doe: see  doe help{}\n", sub != nullptr ? " " + sub->get_name() : std::string());
    return ptdoe::doe::kExitUsage;
  }
  if (*help) {
    if (help_topic.empty()) {
      std::cout << overview;
      return 0;
    }
    if (std::find(commands.begin(), commands.end(), help_topic) == commands.end()) {
      std::cerr << fmt::format("doe: unknown command '{}'{}; the commands: {}\n", help_topic, ptdoe::sim::did_you_mean(help_topic, commands),
                               fmt::join(commands, ", "));
      return ptdoe::doe::kExitUsage;
    }
    std::cout << app.get_subcommand(help_topic)->help();
    return 0;
  }

  try {
    if (*plan) {
      if (estimate) return ptdoe::doe::command_estimate(plan_path, estimate_from, estimate_jobs, csv, std::cout, fidelity, replicates);
      return ptdoe::doe::command_plan(plan_path, csv, std::cout, fidelity, replicates);
    }
    if (*run) {
      if (options.retry_failed && !options.resume) {
        std::cerr << "doe: --retry-failed needs --resume\n";
        return ptdoe::doe::kExitUsage;
      }
      install_signal_handlers();
      if (!quiet) {
        options.progress = &std::cerr;
        options.progress_in_place = isatty(STDERR_FILENO) != 0;
      }
      return ptdoe::doe::command_run(plan_path, dir, options, g_stop, std::cout, fidelity, part, replicates);
    }
    if (*status) return ptdoe::doe::command_status(dir, std::cout);
    if (*merge) return ptdoe::doe::command_merge(dir, std::cout);
    if (*exporter) return ptdoe::doe::command_export(dir, table, units, std::cout);
    if (*schema) return ptdoe::doe::command_schema(simulator, std::cout);
    if (*analyze) return ptdoe::doe::command_analyze(source, json_path, std::cout);
    if (*report) return ptdoe::doe::command_report(source, out_dir, std::cout);
    for (auto& registered : engine_commands) {
      if (!*registered.app) continue;
      std::map<std::string, std::string> values;
      for (const auto& option : registered.command->options) {
        const bool given = registered.app->count(option.name) > 0;
        if (given) values[option.name] = registered.given[option.name];
        else if (!option.default_value.empty()) values[option.name] = option.default_value;
      }
      try {
        return registered.command->run(values, std::cout);
      } catch (const ptdoe::sim::CommandLineError& error) {
        throw ptdoe::doe::UsageError(error.what());
      }
    }
    if (*simulate) {
      install_signal_handlers();
      return ptdoe::doe::command_sim(scene_path, json_path, g_stop, std::cout, fidelity, artifacts_dir);
    }
    if (*calibrate) {
      install_signal_handlers();
      return ptdoe::doe::command_calibrate(calibration, g_stop, std::cout);
    }
    if (*confirm) {
      install_signal_handlers();
      return ptdoe::doe::command_confirm(dir, g_stop, std::cout);
    }
  } catch (const ptdoe::doe::UsageError& error) {
    std::cerr << "doe: " << error.what() << '\n';
    return ptdoe::doe::kExitUsage;
  } catch (const ptdoe::sim::Cancelled&) {
    std::cerr << "doe: interrupted\n";
    return ptdoe::doe::kExitInterrupted;
  } catch (const ptdoe::sim::ValidationError& error) {
    std::cerr << error.what() << '\n';
    return ptdoe::doe::kExitError;
  } catch (const std::bad_alloc&) {
    std::cerr << "doe: error: out of memory\n";
    return ptdoe::doe::kExitError;
  } catch (const std::exception& error) {
    std::cerr << "doe: error: " << error.what() << '\n';
    return ptdoe::doe::kExitError;
  }
  return 0;
}

// Under `mpirun -np N` (N > 1) rank 0 runs the command with the MPI backend and the other ranks serve
// its requests; otherwise the command runs on threads.
int main(int argc, char** argv) {
  std::unique_ptr<ptdoe::evaluation::mpi::Session> mpi;
  if (ptdoe::evaluation::mpi::launched_with_several_ranks()) {
    try {
      mpi = std::make_unique<ptdoe::evaluation::mpi::Session>(argc, argv);
    } catch (const std::exception& error) {
      std::cerr << "doe: error: " << error.what() << '\n';
      return ptdoe::doe::kExitError;
    }
    if (mpi->rank() > 0) {
      install_signal_handlers();
      return mpi->serve([](const std::string& kind) { return ptdoe::engines::find(kind); }, g_stop);
    }
    ptdoe::evaluation::install_backend([&mpi](int) { return mpi->evaluator(); });
  }
  return run_command(argc, argv);
}
