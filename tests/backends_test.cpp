// The same plan run by every backend gives the same store: threads in one process, shards run as
// separate processes at the same time (as a batch scheduler's array tasks would) and merged, a shard
// killed mid-run and resumed. Real engines, real child processes, real files.

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <fcntl.h>

#include <chrono>
#include <iterator>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "process.hpp"
#include "ptdoe/doe/dispatcher.hpp"
#include "ptdoe/doe/plan.hpp"
#include "ptdoe/evaluation/mpi.hpp"
#include "ptdoe/doe/result_store.hpp"
#include "temp_dir.hpp"

namespace ptdoe::doe {
namespace {

using ptdoe::testing::run_doe;
using ptdoe::testing::TempDir;

// A cut of the MC L9 (3 000 walks a trial instead of 20 000: about 0.3 s each).
constexpr const char* kMcPlan = R"(name: mc_cut
simulator: compaction.mc
array: L9
seed: 20261215
factors:
  - {name: wall_friction, levels: [0.05, 0.10, 0.15]}
  - {name: height, unit: mm, levels: [2, 4, 8]}
  - {name: voidage, levels: [0.45, 0.49, 0.53]}
  - {name: particles.d_max, unit: um, levels: [250, 300, 350]}
responses:
  - {name: bottom_fraction, goal: larger}
  - {name: wall_pressure_mid, unit: MPa}
scene:
  diameter: 1 in
  applied_load: 4 tonf
  particles: {d_min: 200 um}
  walks: 3000
)";

// Four tiny spreading trials on a shared heap (a 0.3 x 0.16 mm strip at the quick preset): the shards
// build their heaps in their own processes and must still give the bits of the threads' run.
constexpr const char* kSpreadingPlan = R"(name: spreading_cut
simulator: dem.spreading
array: L4
seed: 5
factors:
  - {name: u_tr, unit: m/s, levels: [0.2, 0.4]}
  - {name: A_vib, unit: um, levels: [0, 5]}
responses:
  - {name: LTD, unit: um}
  - {name: SCR, goal: larger}
  - {name: Sq, unit: um}
scene:
  fidelity: quick
  f_vib: 2000 Hz
  sample: {length: 0.3 mm, width: 0.16 mm}
  blade: {length: 0.15 mm}
  powder: {dose: 0.15 mm}
  relax_time: 0.3 ms
)";

std::filesystem::path write_plan(const TempDir& dir, const char* text, const std::string& name = "plan.yaml") {
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

// What may differ between two runs of one trial: how long it took, and who built a shared heap.
bool timing(const std::string& name) {
  return name.find("wall_time") != std::string::npos || name.find("wall_seconds") != std::string::npos ||
         name.find("per_second") != std::string::npos || name == "heap_reused";
}

// Every trial of `b` is that of `a`: status, seed, responses, diagnostics and notes (timings aside)
// and every artifact, value for value.
void expect_same_store(const std::filesystem::path& a, const std::filesystem::path& b) {
  const ResultStore sa = ResultStore::open(a), sb = ResultStore::open(b);
  EXPECT_EQ(sa.plan().hash, sb.plan().hash);
  const auto ta = sa.trials(), tb = sb.trials();
  ASSERT_EQ(ta.size(), tb.size());
  for (const auto& [number, ra] : ta) {
    const TrialRecord& rb = tb.at(number);
    EXPECT_EQ(ra.status, rb.status) << number;
    EXPECT_EQ(ra.seed, rb.seed) << number;
    EXPECT_EQ(ra.responses, rb.responses) << number;
    for (const auto& [name, text] : ra.notes) {
      if (name != "time_split") {
        EXPECT_EQ(text, rb.notes.at(name)) << number << " " << name;
      }
    }
    for (const auto& [name, value] : ra.diagnostics) {
      if (!timing(name)) {
        EXPECT_EQ(value, rb.diagnostics.at(name)) << number << " " << name;
      }
    }
    EXPECT_EQ(sa.artifact_names(number), sb.artifact_names(number)) << number;
    for (const auto& name : sa.artifact_names(number)) {
      EXPECT_EQ(sa.artifact(number, name)->values, sb.artifact(number, name)->values) << number << " " << name;
    }
  }
}

// The CSV export without its wall-time column.
std::string export_without_times(const std::filesystem::path& dir) {
  const auto out = run_doe({"export", dir.string()});
  EXPECT_EQ(out.status, 0) << out.output;
  std::string kept;
  std::istringstream lines(out.output);
  int wall_column = -1;
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) cells.push_back(cell);
    if (wall_column < 0) wall_column = static_cast<int>(std::find(cells.begin(), cells.end(), "wall_time_s") - cells.begin());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (static_cast<int>(c) != wall_column) kept += cells[c] + ",";
    }
    kept += "\n";
  }
  return kept;
}

// Starts doe without waiting for it (output to a file).
pid_t start_doe(const std::vector<std::string>& arguments, const std::filesystem::path& log) {
  std::vector<std::string> args = arguments;
  args.insert(args.begin(), PTDOE_DOE_EXE);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void expect_shards_equal_threads(const char* plan_text, int shards) {
  TempDir dir("ptdoe_backends");
  const auto plan = write_plan(dir, plan_text);
  const auto threads = run_doe({"run", plan.string(), "-o", (dir / "threads").string(), "-q", "-j", "2"});
  ASSERT_EQ(threads.status, 0) << threads.output;
  std::vector<pid_t> tasks;
  for (int k = 1; k <= shards; ++k) {
    tasks.push_back(start_doe({"run", plan.string(), "-o", (dir / "sharded").string(), "-q", "-j", "1", "--shard",
                               std::to_string(k) + "/" + std::to_string(shards)},
                              dir / ("shard" + std::to_string(k) + ".log")));
  }
  for (const pid_t pid : tasks) EXPECT_EQ(wait_for(pid), 0);
  const auto merged = run_doe({"merge", (dir / "sharded").string()});
  ASSERT_EQ(merged.status, 0) << merged.output;
  expect_same_store(dir / "threads", dir / "sharded");
  EXPECT_EQ(export_without_times(dir / "threads"), export_without_times(dir / "sharded"));
  // Merging again adds nothing and changes nothing.
  const auto again = run_doe({"merge", (dir / "sharded").string()});
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("0 new trial record(s) from " + std::to_string(shards) + " shard(s)"), std::string::npos) << again.output;
  expect_same_store(dir / "threads", dir / "sharded");
}

TEST(Backends, McShardsRunConcurrentlyAndMergedEqualThreads) { expect_shards_equal_threads(kMcPlan, 3); }

TEST(Backends, SpreadingShardsBuildTheirOwnHeapAndEqualThreads) { expect_shards_equal_threads(kSpreadingPlan, 2); }

// The report draws the maps the engine declared (the height map's artifact carries its grid step),
// for the best and the worst layer, without knowing the spreading engine.
TEST(Backends, ReportDrawsTheMapsAnEngineDeclares) {
  TempDir dir("ptdoe_backends");
  const auto plan = write_plan(dir, kSpreadingPlan);
  ASSERT_EQ(run_doe({"run", plan.string(), "-o", (dir / "run").string(), "-q"}).status, 0);
  const ResultStore store = ResultStore::open(dir / "run");
  EXPECT_GT(store.artifact(1, "height_map")->grid_step, 0.0);
  EXPECT_EQ(store.artifact(1, "layer")->grid_step, 0.0);
  const auto report = run_doe({"report", (dir / "run").string(), "-o", (dir / "report").string()});
  ASSERT_EQ(report.status, 0) << report.output;
  std::ifstream md(dir / "report" / "report.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("## Layer height maps"), std::string::npos) << text.substr(0, 2000);
  EXPECT_NE(text.find("best SCR"), std::string::npos);
}

// Shard K of N: every trial in exactly one shard, the costliest dealt out first. In the spreading
// cut the slow blade (0.2 m/s, trials 1 and 2) travels the 0.45 mm of sample and blade in 2.25 ms, the
// fast one in 1.125 ms, each then relaxes 0.3 ms: 2.55 / 1.425 the cost. One slow trial to each of two shards,
// where plain order (1-2 | 3-4) would give one shard both.
TEST(Backends, ShardsPartitionThePlanAndSpreadTheCostlyTrials) {
  const Plan plan = parse_plan(kSpreadingPlan, "cut.yaml");
  EXPECT_EQ(plan.trials()[0].values[0], 0.2);
  EXPECT_EQ(plan.trials()[1].values[0], 0.2);
  EXPECT_NEAR(trial_request(plan, plan.trials()[0]).cost / trial_request(plan, plan.trials()[2]).cost, 2.55 / 1.425, 1e-9);
  const auto one = shard_trials(plan, 1, 2), two = shard_trials(plan, 2, 2);
  EXPECT_EQ(one, (std::vector<int>{1, 3}));
  EXPECT_EQ(two, (std::vector<int>{2, 4}));
  // Janssen has no cost estimate: every trial alike, dealt in plan order.
  const Plan janssen = load_plan(std::string(PTDOE_SOURCE_DIR) + "/plans/compaction_janssen_l9.yaml");
  std::set<int> all;
  for (int k = 1; k <= 4; ++k) {
    for (const int t : shard_trials(janssen, k, 4)) EXPECT_TRUE(all.insert(t).second) << t;
  }
  EXPECT_EQ(all.size(), 9u);
  EXPECT_EQ(shard_trials(janssen, 1, 4), (std::vector<int>{1, 5, 9}));
  EXPECT_TRUE(shard_trials(janssen, 3, 12).size() == 1 && shard_trials(janssen, 12, 12).empty());
  // The MC engine's cost is walks x layers (height over the mean diameter): its 8 mm compacts of
  // 200-250 um particles cost 4 x 250 / 225 times its 2 mm compacts of 200-300 um ones.
  const Plan mc = parse_plan(kMcPlan, "mc.yaml");
  double cost_2mm_300um = 0.0, cost_8mm_250um = 0.0;
  for (const auto& t : mc.trials()) {
    const double cost = trial_request(mc, t).cost;
    if (t.values[1] == 2.0 && t.values[3] == 300.0) cost_2mm_300um = cost;
    if (t.values[1] == 8.0 && t.values[3] == 250.0) cost_8mm_250um = cost;
  }
  ASSERT_GT(cost_2mm_300um, 0.0);
  EXPECT_NEAR(cost_8mm_250um / cost_2mm_300um, 4.0 * (200.0 + 300.0) / (200.0 + 250.0), 1e-9);
}

// A shard killed mid-run (SIGKILL, as a scheduler's time limit or a dead node would) keeps the
// trials it had committed; --resume runs only the rest, and the merged store is the threads' run.
TEST(Backends, AKilledShardResumesAndMergesToTheSameStore) {
  TempDir dir("ptdoe_backends");
  const auto plan = write_plan(dir, kMcPlan);
  ASSERT_EQ(run_doe({"run", plan.string(), "-o", (dir / "threads").string(), "-q"}).status, 0);
  const auto shard_store = dir / "sharded" / "shards" / "1-of-1" / "results.h5";
  const pid_t pid = start_doe({"run", plan.string(), "-o", (dir / "sharded").string(), "-q", "-j", "1", "--shard", "1/1"}, dir / "killed.log");
  // Kill it once a trial is committed and before the last (trials take about 0.3 s each).
  std::size_t committed = 0;
  for (int i = 0; i < 600 && committed == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (std::filesystem::exists(shard_store)) {
      try {
        committed = ResultStore::open(shard_store.parent_path()).trials().size();
      } catch (const std::exception&) {
      }
    }
  }
  ::kill(pid, SIGKILL);
  EXPECT_EQ(wait_for(pid), 128 + SIGKILL);
  ASSERT_GT(committed, 0u);
  const std::size_t kept = ResultStore::open(shard_store.parent_path()).trials().size();
  ASSERT_LT(kept, 9u) << "the shard finished before it was killed";
  const auto merged_early = run_doe({"merge", (dir / "sharded").string()});
  EXPECT_EQ(merged_early.status, 3) << merged_early.output;
  EXPECT_NE(merged_early.output.find("missing: "), std::string::npos) << merged_early.output;
  EXPECT_NE(merged_early.output.find("--shard 1/1 --resume"), std::string::npos) << merged_early.output;
  const auto resumed = run_doe({"run", plan.string(), "-o", (dir / "sharded").string(), "-q", "--shard", "1/1", "--resume"});
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find(fmt::format("{} run now", 9 - kept)), std::string::npos) << resumed.output;
  ASSERT_EQ(run_doe({"merge", (dir / "sharded").string()}).status, 0);
  expect_same_store(dir / "threads", dir / "sharded");
}

// The documented Slurm scripts, run as the array's tasks would be (scripts/slurm/run_locally.sh
// starts every task of shard.sbatch at once, then merge.sbatch): the store is the threads' run. Then
// one shard lost: resubmit.sh asks the scheduler (a stand-in sbatch that records its arguments, as no
// cluster is here) for that shard alone, and a merge after it.
TEST(Backends, SlurmScriptsRunTheShardsAndResubmitTheMissingOne) {
  TempDir dir("ptdoe_backends");
  const auto plan = write_plan(dir, kMcPlan);
  ASSERT_EQ(run_doe({"run", plan.string(), "-o", (dir / "threads").string(), "-q"}).status, 0);
  const std::string scripts = std::string(PTDOE_SOURCE_DIR) + "/scripts/slurm/";
  const std::string env = std::string("DOE=") + PTDOE_DOE_EXE;
  const auto local = ptdoe::testing::run_program({"env", env, "bash", scripts + "run_locally.sh", "3", plan.string(), (dir / "slurm").string()});
  ASSERT_EQ(local.status, 0) << local.output;
  expect_same_store(dir / "threads", dir / "slurm");
  std::filesystem::remove_all(dir / "slurm" / "shards" / "2-of-3");
  std::filesystem::remove(dir / "slurm" / "results.h5");
  const auto bin = dir / "bin";
  std::filesystem::create_directories(bin);
  std::ofstream(bin / "sbatch") << "#!/bin/sh\necho \"$@\" >> " << (dir / "sbatch.log").string() << "\necho 4242\n";
  std::filesystem::permissions(bin / "sbatch", std::filesystem::perms::owner_all);
  const std::string path = "PATH=" + bin.string() + ":" + std::getenv("PATH");
  const auto again = ptdoe::testing::run_program({"env", env, path, "bash", scripts + "resubmit.sh", "3", plan.string(), (dir / "slurm").string()});
  ASSERT_EQ(again.status, 0) << again.output;
  std::ifstream log(dir / "sbatch.log");
  std::string array_line, merge_line;
  std::getline(log, array_line);
  std::getline(log, merge_line);
  EXPECT_NE(array_line.find("--array=2 "), std::string::npos) << array_line;
  EXPECT_NE(array_line.find("shard.sbatch 3 "), std::string::npos) << array_line;
  EXPECT_NE(merge_line.find("--dependency=afterany:4242"), std::string::npos) << merge_line;
  EXPECT_NE(merge_line.find("merge.sbatch"), std::string::npos) << merge_line;
}

// mpirun's command line: root needs --allow-run-as-root; --oversubscribe lets 3 ranks share 2 cores.
std::vector<std::string> mpirun(int ranks, std::vector<std::string> doe_arguments) {
  std::vector<std::string> args = {"mpirun", "--oversubscribe", "-np", std::to_string(ranks)};
  if (::geteuid() == 0) args.insert(args.begin() + 1, "--allow-run-as-root");
  args.push_back(PTDOE_DOE_EXE);
  args.insert(args.end(), doe_arguments.begin(), doe_arguments.end());
  return args;
}

// Whether this machine can run an MPI job at all (a container without shared memory or process
// tracing cannot): the backend's tests need that, not more. Asked once.
const std::string& mpi_unusable() {
  static const std::string reason = [] {
    if (!evaluation::mpi::available()) return std::string("built without MPI");
    std::vector<std::string> args = {"mpirun", "--oversubscribe", "-np", "2", "true"};
    if (::geteuid() == 0) args.insert(args.begin() + 1, "--allow-run-as-root");
    const auto probe = ptdoe::testing::run_program(args);
    return probe.status == 0 ? std::string() : "mpirun cannot start a job here: " + probe.output;
  }();
  return reason;
}

#define SKIP_WITHOUT_MPI() \
  if (!mpi_unusable().empty()) GTEST_SKIP() << mpi_unusable()

void expect_mpi_equals_threads(const char* plan_text) {
  SKIP_WITHOUT_MPI();
  TempDir dir("ptdoe_backends");
  const auto plan = write_plan(dir, plan_text);
  ASSERT_EQ(run_doe({"run", plan.string(), "-o", (dir / "threads").string(), "-q"}).status, 0);
  const auto mpi = ptdoe::testing::run_program(mpirun(3, {"run", plan.string(), "-o", (dir / "mpi").string(), "-q"}));
  ASSERT_EQ(mpi.status, 0) << mpi.output;
  expect_same_store(dir / "threads", dir / "mpi");
  EXPECT_EQ(export_without_times(dir / "threads"), export_without_times(dir / "mpi"));
}

// Rank 0 writes the store, ranks 1 and 2 run the trials (each spreading rank builds the heap itself).
TEST(Backends, McUnderMpirunEqualsThreads) { expect_mpi_equals_threads(kMcPlan); }
TEST(Backends, SpreadingUnderMpirunEqualsThreads) { expect_mpi_equals_threads(kSpreadingPlan); }

// The pid of a rank of the job mpirun `parent` started (its children carry OMPI_COMM_WORLD_RANK).
pid_t rank_pid(pid_t parent, int rank) {
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream status(entry.path() / "status");
    bool child = false;
    for (std::string line; std::getline(status, line);) {
      if (line.rfind("PPid:", 0) == 0) child = std::stol(line.substr(5)) == parent;
    }
    if (!child) continue;
    std::ifstream environ_file(entry.path() / "environ");
    std::string environment((std::istreambuf_iterator<char>(environ_file)), std::istreambuf_iterator<char>());
    if (environment.find(std::string("OMPI_COMM_WORLD_RANK=") + std::to_string(rank) + '\0') != std::string::npos) {
      return static_cast<pid_t>(std::stol(name));
    }
  }
  return -1;
}

// A worker rank killed mid-run (SIGKILL: a dead node) ends the job, as Open MPI does; the trials the
// store had committed stay, and `doe run --resume` without mpirun finishes the rest: the store is
// the threads' run.
TEST(Backends, AWorkerKilledUnderMpirunLeavesTheStoreToResume) {
  SKIP_WITHOUT_MPI();
  TempDir dir("ptdoe_backends");
  const auto plan = write_plan(dir, kMcPlan);
  ASSERT_EQ(run_doe({"run", plan.string(), "-o", (dir / "threads").string(), "-q"}).status, 0);
  auto args = mpirun(3, {"run", plan.string(), "-o", (dir / "mpi").string(), "-q"});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = (dir / "mpirun.log").string();
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t job = -1;
  ASSERT_EQ(posix_spawnp(&job, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  std::size_t committed = 0;
  for (int i = 0; i < 600 && committed == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    try {
      if (std::filesystem::exists(dir / "mpi" / "results.h5")) committed = ResultStore::open(dir / "mpi").trials().size();
    } catch (const std::exception&) {
    }
  }
  const pid_t worker = rank_pid(job, 1);
  ASSERT_GT(worker, 0);
  ::kill(worker, SIGKILL);
  EXPECT_NE(wait_for(job), 0);  // the job ends with its worker
  const std::size_t kept = ResultStore::open(dir / "mpi").trials().size();
  ASSERT_GT(kept, 0u);
  ASSERT_LT(kept, 9u) << "the job finished before its worker was killed";
  const auto resumed = run_doe({"run", plan.string(), "-o", (dir / "mpi").string(), "-q", "--resume"});
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  expect_same_store(dir / "threads", dir / "mpi");
}

// Calibration and confirmation farm their runs to the ranks the same way, with the same answers.
TEST(Backends, CalibrateAndConfirmUnderMpirunEqualThreads) {
  SKIP_WITHOUT_MPI();
  TempDir dir("ptdoe_backends");
  std::ofstream(dir / "janssen.yaml") << "simulator: compaction.janssen\nscene:\n  height: 10 mm\n  diameter: 20 mm\n  internal_friction: 0.45\n";
  const std::vector<std::string> calibrate = {"calibrate", (dir / "janssen.yaml").string(), "--parameter", "wall_friction", "--low", "0.05",
                                              "--high", "0.15", "--parameter", "height", "--low", "5 mm", "--high", "15 mm",
                                              "--response", "bottom_fraction", "--target", "0.8", "--response", "wall_pressure_mid",
                                              "--target", "20 MPa", "--rounds", "2"};
  const auto threads = run_doe(calibrate);
  ASSERT_EQ(threads.status, 0) << threads.output;
  const auto mpi = ptdoe::testing::run_program(mpirun(3, calibrate));
  ASSERT_EQ(mpi.status, 0) << mpi.output;
  EXPECT_EQ(threads.output, mpi.output);

  const auto plan = write_plan(dir, kMcPlan);
  ASSERT_EQ(run_doe({"run", plan.string(), "-o", (dir / "a").string(), "-q"}).status, 0);
  std::filesystem::copy(dir / "a", dir / "b", std::filesystem::copy_options::recursive);
  const auto confirm_threads = run_doe({"confirm", (dir / "a").string()});
  ASSERT_EQ(confirm_threads.status, 0) << confirm_threads.output;
  const auto confirm_mpi = ptdoe::testing::run_program(mpirun(3, {"confirm", (dir / "b").string()}));
  ASSERT_EQ(confirm_mpi.status, 0) << confirm_mpi.output;
  const auto ca = ResultStore::open(dir / "a").confirmations(), cb = ResultStore::open(dir / "b").confirmations();
  ASSERT_EQ(ca.size(), cb.size());
  ASSERT_GT(ca.size(), 0u);
  for (std::size_t i = 0; i < ca.size(); ++i) {
    EXPECT_EQ(ca[i].label, cb[i].label);
    EXPECT_EQ(ca[i].run.responses, cb[i].run.responses);
    EXPECT_EQ(ca[i].predicted, cb[i].predicted);
  }
}

// doe plan --estimate: Janssen has no cost model, every trial is alike, so with the rate of a
// finished run (--from) each is predicted at that run's mean wall time, and 9 trials on 2 workers
// take 5 of them; a run of another engine is refused; the spreading cut's slow trials cost
// 2.55 / 1.425 the fast ones (the cost test above) at the engine's own rate.
TEST(Backends, EstimateUsesTheRateOfAFinishedRun) {
  TempDir dir("ptdoe_backends");
  const std::filesystem::path plan = std::string(PTDOE_SOURCE_DIR) + "/plans/compaction_janssen_l9.yaml";
  ASSERT_EQ(run_doe({"run", plan.string(), "-o", (dir / "run").string(), "-q"}).status, 0);
  double wall = 0.0;
  for (const auto& [n, r] : ResultStore::open(dir / "run").trials()) wall += r.wall_time_s;
  const auto none = run_doe({"plan", plan.string(), "--estimate"});
  ASSERT_EQ(none.status, 0) << none.output;
  EXPECT_NE(none.output.find("no rate: give --from DIR"), std::string::npos) << none.output;
  const auto from = run_doe({"plan", plan.string(), "--estimate", "--from", (dir / "run").string(), "-j", "2", "--csv"});
  ASSERT_EQ(from.status, 0) << from.output;
  std::istringstream rows(from.output);
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line, "trial,cost,predicted_s");
  int count = 0;
  while (std::getline(rows, line)) {
    const double predicted = std::stod(line.substr(line.rfind(',') + 1));
    EXPECT_NEAR(predicted, wall / 9.0, 1e-9 * wall) << line;
    ++count;
  }
  EXPECT_EQ(count, 9);
  const auto text = run_doe({"plan", plan.string(), "--estimate", "--from", (dir / "run").string(), "-j", "2"});
  EXPECT_NE(text.output.find(fmt::format("on 2 worker(s), the most costly first: about {:.4g} s wall", 5.0 * wall / 9.0)), std::string::npos)
      << text.output;
  const auto spreading = write_plan(dir, kSpreadingPlan, "spreading.yaml");
  const auto other = run_doe({"plan", spreading.string(), "--estimate", "--from", (dir / "run").string()});
  EXPECT_EQ(other.status, 1);
  EXPECT_NE(other.output.find("ran compaction.janssen, not this plan's dem.spreading"), std::string::npos) << other.output;
  const auto own = run_doe({"plan", spreading.string(), "--estimate", "--csv"});
  ASSERT_EQ(own.status, 0) << own.output;
  std::istringstream s_rows(own.output);
  std::getline(s_rows, line);
  std::vector<double> seconds;
  while (std::getline(s_rows, line)) seconds.push_back(std::stod(line.substr(line.rfind(',') + 1)));
  ASSERT_EQ(seconds.size(), 4u);
  EXPECT_NEAR(seconds[0] / seconds[2], 2.55 / 1.425, 1e-9);
  EXPECT_GT(seconds[0], 0.0);
}

// A shard of another plan (another seed) is refused, naming its file, before anything is written.
TEST(Backends, MergeRefusesAShardOfAnotherPlan) {
  TempDir dir("ptdoe_backends");
  const auto plan = write_plan(dir, kMcPlan);
  std::string other_text = kMcPlan;
  other_text.replace(other_text.find("seed: 20261215"), 14, "seed: 7");
  const auto other = write_plan(dir, other_text.c_str(), "other.yaml");
  ASSERT_EQ(run_doe({"run", plan.string(), "-o", (dir / "p").string(), "-q", "--trials", "1-2"}).status, 0);
  ASSERT_EQ(run_doe({"run", other.string(), "-o", (dir / "p").string(), "-q", "--trials", "3"}).status, 0);
  const auto merged = run_doe({"merge", (dir / "p").string()});
  EXPECT_EQ(merged.status, 1) << merged.output;
  EXPECT_NE(merged.output.find("trials-3"), std::string::npos) << merged.output;
  EXPECT_NE(merged.output.find("another plan"), std::string::npos) << merged.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "p" / "results.h5"));
}

// Mistaken shard arguments are usage errors (exit 2) that say what is allowed.
TEST(Backends, BadShardArgumentsAreUsageErrors) {
  TempDir dir("ptdoe_backends");
  const auto plan = write_plan(dir, kMcPlan);
  for (const std::vector<std::string>& extra : {std::vector<std::string>{"--shard", "0/3"}, {"--shard", "4/3"}, {"--shard", "x"},
                                               {"--trials", "2-12"}, {"--trials", "3,,4"}, {"--shard", "1/2", "--trials", "1"}}) {
    std::vector<std::string> args = {"run", plan.string(), "-o", (dir / "p").string(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto out = run_doe(args);
    EXPECT_EQ(out.status, 2) << extra[1] << ": " << out.output;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "p" / "shards"));
  const auto none = run_doe({"merge", (dir / "nothing").string()});
  EXPECT_EQ(none.status, 1);
  EXPECT_NE(none.output.find("no shard stores"), std::string::npos) << none.output;
}

}  // namespace
}  // namespace ptdoe::doe
