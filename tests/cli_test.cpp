// End-to-end tests of the doe executable, run as child processes on real plans and files.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <tuple>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <vector>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "ptdoe/doe/result_store.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"

extern char** environ;

namespace {
namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr together
};

Result doe(const std::string& arguments) {
  const std::string command = std::string(PTDOE_DOE_EXE) + " " + arguments + " 2>&1";
  Result result;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) result.output += buffer;
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

pid_t spawn_doe(const std::vector<std::string>& arguments, const fs::path& log) {
  std::vector<std::string> args = {PTDOE_DOE_EXE};
  args.insert(args.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

std::string source(const std::string& relative) { return std::string(PTDOE_SOURCE_DIR) + "/" + relative; }

using ptdoe::testing::read_text;

// The documentation's pages: the README, the changelog, the module pages and each engine's.
std::vector<fs::path> documentation_pages() {
  std::vector<fs::path> pages = {source("README.md"), source("CHANGELOG.md"), source("doe/README.md"), source("stats/README.md"),
                                source("tests/README.md")};
  for (const auto& entry : fs::directory_iterator(source("simulators"))) {
    if (fs::exists(entry.path() / "README.md")) pages.push_back(entry.path() / "README.md");
  }
  return pages;
}

class Cli : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  // What scripts/SCRIPT printed run with ARGUMENTS (shell words; its errors too unless
  // `keep_errors` is false); a non-zero exit fails the test.
  std::string run_script(const std::string& script, const std::string& arguments, bool keep_errors = true) {
    const fs::path output = dir_ / (script + ".txt");
    const std::string command =
        "'" + source("scripts/" + script) + "' " + arguments + " > '" + output.string() + "' " + (keep_errors ? "2>&1" : "2>/dev/null");
    EXPECT_EQ(std::system(command.c_str()), 0) << command << "\n" << read_text(output);
    return read_text(output);
  }
  const ptdoe::testing::TempDir temp_{"ptdoe_cli"};
  const fs::path dir_ = temp_.path();
};

// Column `name` of a CSV text, by header.
std::vector<std::string> column(const std::string& csv, const std::string& name) {
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  const auto index = std::find(header.begin(), header.end(), name) - header.begin();
  std::vector<std::string> out;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (long i = 0; i <= index && std::getline(row, cell, ','); ++i) {
    }
    out.push_back(cell);
  }
  return out;
}

TEST_F(Cli, PlanCsvReproducesTable6FactorColumns) {
  const Result plan = doe("plan " + source("plans/spreading_l27.yaml") + " --csv");
  ASSERT_EQ(plan.status, 0) << plan.output;
  const std::string table = read_text(std::string(PTDOE_SHARED_DIR) + "/reference/spreading_l27_table6.csv");
  for (const std::string factor : {"u_tr", "f_vib", "A_vib", "theta_rel"}) {
    const auto ours = column(plan.output, factor);
    const auto paper = column(table, factor);
    ASSERT_EQ(ours.size(), 27u);
    ASSERT_EQ(paper.size(), 27u);
    for (std::size_t i = 0; i < 27; ++i) EXPECT_EQ(std::stod(ours[i]), std::stod(paper[i])) << factor << " trial " << i + 1;
  }
}

TEST_F(Cli, PlanTableShowsColumnsAndInteractions) {
  const Result plan = doe("plan " + source("plans/spreading_l27.yaml"));
  ASSERT_EQ(plan.status, 0) << plan.output;
  EXPECT_NE(plan.output.find("u_tr -> 1, f_vib -> 2, A_vib -> 5, theta_rel -> 9"), std::string::npos) << plan.output;
  EXPECT_NE(plan.output.find("Interaction u_tr x f_vib -> columns 3, 4"), std::string::npos);
}

// Every ready plan the repository ships expands into trials (its keys, levels, array and scene are
// valid for its engine), so that no plan the pages point to fails at its first command.
TEST_F(Cli, EveryShippedPlanIsValid) {
  int plans = 0;
  for (const auto& entry : fs::directory_iterator(source("plans"))) {
    if (entry.path().extension() != ".yaml") continue;
    const Result plan = doe("plan " + entry.path().string());
    EXPECT_EQ(plan.status, 0) << entry.path() << "\n" << plan.output;
    ++plans;
  }
  EXPECT_GE(plans, 5);
}

// Where NODE (and what it holds) has a mapping with a key twice, "LINE: KEY" for each repeat: yaml-cpp
// keeps both entries and a reader takes either, so a record read twice says two things.
void repeated_keys(const YAML::Node& node, std::vector<std::string>& out) {
  if (node.IsSequence()) {
    for (const auto& item : node) repeated_keys(item, out);
  } else if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "?";
      if (!seen.insert(key).second) out.push_back(std::to_string(entry.first.Mark().line + 1) + ": " + key);
      repeated_keys(entry.second, out);
    }
  }
}

// The kept runs (plans/reference-runs) and the shipped scenes parse as YAML and name no key twice
// in one mapping (one map's block once stood in a reference file twice).
TEST_F(Cli, ReferenceRunsAndScenesNameEachKeyOnce) {
  int files = 0;
  for (const std::string folder : {"plans/reference-runs", "scenes"}) {
    for (const auto& entry : fs::directory_iterator(source(folder))) {
      if (entry.path().extension() != ".yaml") continue;
      std::vector<std::string> repeats;
      try {
        repeated_keys(YAML::LoadFile(entry.path().string()), repeats);
      } catch (const YAML::Exception& error) {
        ADD_FAILURE() << entry.path() << ": " << error.what();
      }
      for (const auto& repeat : repeats) ADD_FAILURE() << entry.path() << ":" << repeat << " is a repeated key";
      ++files;
    }
  }
  EXPECT_GE(files, 10);
}

TEST_F(Cli, BadPlanFailsWithFileLineAndKey) {
  const fs::path bad = write("bad.yaml", "simulator: compaction.janssen\nfactors:\n  - name: height\n    unit: mm\n    levels: [5, 10, 10]\n");
  const Result result = doe("plan " + bad.string());
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.output.find(bad.string() + ":5:"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("factors[0].levels[2]"), std::string::npos) << result.output;
  EXPECT_EQ(doe("plan " + (dir_ / "missing.yaml").string()).status, 1);
  EXPECT_NE(doe("frobnicate").status, 0);
}

// The README's tutorial, run as written: its plan block saved as my_study.yaml and every line of
// its command block run in a fresh folder (the program's path for build/doe/doe, a redirect
// written to its file); each must succeed, the report must exist and the exported table must have
// the nine trials.
TEST_F(Cli, ReadmeTutorialRunsAsWritten) {
  const std::string readme = read_text(source("README.md"));
  const auto section = readme.find("## A study of your own in five minutes");
  ASSERT_NE(section, std::string::npos);
  const auto plan_start = readme.find("```yaml\n", section), plan_end = readme.find("```", plan_start + 8);
  const auto sh_start = readme.find("```sh\n", plan_end), sh_end = readme.find("```", sh_start + 6);
  ASSERT_NE(sh_start, std::string::npos);
  const fs::path folder = dir_ / "tutorial";
  fs::create_directories(folder);
  {
    std::ofstream plan(folder / "my_study.yaml");
    plan << readme.substr(plan_start + 8, plan_end - plan_start - 8);
  }
  std::istringstream commands(readme.substr(sh_start + 6, sh_end - sh_start - 6));
  int ran = 0;
  for (std::string line; std::getline(commands, line);) {
    line = line.substr(0, line.find(" #"));
    const std::string program = "build/doe/doe ";
    ASSERT_EQ(line.rfind(program, 0), 0u) << line;
    std::string arguments = line.substr(program.size()), redirect;
    if (const auto at = arguments.find(" > "); at != std::string::npos) {
      redirect = arguments.substr(at + 3);
      arguments = arguments.substr(0, at);
    }
    // Paths relative to the tutorial's folder.
    std::string absolute;
    std::istringstream words(arguments);
    for (std::string word; words >> word;) {
      if (word == "my_study.yaml" || word.rfind("runs/", 0) == 0) word = (folder / word).string();
      absolute += (absolute.empty() ? "" : " ") + word;
    }
    const Result r = doe(absolute);
    ASSERT_EQ(r.status, 0) << line << "\n" << r.output;
    if (!redirect.empty()) {
      redirect.erase(redirect.find_last_not_of(' ') + 1);
      std::ofstream out(folder / redirect);
      out << r.output;
    }
    ++ran;
  }
  EXPECT_EQ(ran, 6);
  EXPECT_TRUE(fs::exists(folder / "runs/my_study/report/report.html"));
  std::ifstream csv(folder / "runs/my_study/results.csv");
  int rows = 0;
  for (std::string row; std::getline(csv, row);) ++rows;
  EXPECT_EQ(rows, 10);  // the header and nine trials
}

// The plan reference's Python (h5py) and R (hdf5r) blocks, run as written on the tutorial's run:
// each lists the plan's names and every trial's responses. Skipped where the interpreter or its
// HDF5 package is missing (scripts/dependencies.sh installs python3-h5py; R is optional).
TEST_F(Cli, StoreReadsInPythonAndR) {
  const std::string page = read_text(source("doe/README.md"));
  const auto block = [&](const std::string& fence) {
    const auto start = page.find("```" + fence + "\n");
    if (start == std::string::npos) return std::string();
    const auto body = start + fence.size() + 4;
    return page.substr(body, page.find("```", body) - body);
  };
  const fs::path folder = dir_ / "reading";
  ASSERT_EQ(doe("run " + source("plans/compaction_janssen_l9.yaml") + " -o " + (folder / "runs/my_study").string()).status, 0);
  int ran = 0;
  for (const auto& [fence, probe, interpreter, expected] :
       {std::tuple<std::string, std::string, std::string, std::string>{"python", "/usr/bin/python3 -c 'import h5py'", "/usr/bin/python3",
                                                                      "factors: ['wall_friction [-]', 'internal_friction [-]', 'height [mm]'"},
        {"r", "Rscript -e 'library(hdf5r)'", "Rscript", "\"bottom_fraction\""}}) {
    SCOPED_TRACE(fence);
    const std::string code = block(fence);
    ASSERT_FALSE(code.empty());
    if (std::system((probe + " > /dev/null 2>&1").c_str()) != 0) continue;
    const fs::path script = folder / ("read." + fence);
    std::ofstream(script) << code;
    const fs::path output = folder / ("read_" + fence + ".txt");
    const std::string command = "cd '" + folder.string() + "' && " + interpreter + " '" + script.string() + "' > '" + output.string() + "' 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << read_text(output);
    const std::string printed = read_text(output);
    EXPECT_NE(printed.find(expected), std::string::npos) << printed;
    EXPECT_NE(printed.find("wall_pressure_mid"), std::string::npos) << printed;
    ++ran;
  }
  if (ran == 0) GTEST_SKIP() << "neither python3 with h5py nor R with hdf5r is installed";
}

// The script that regenerates the lattice page's cost table runs and prints the table's rows
// (here for the two smallest arrays: the nodes and unknowns are the lattice's, not timings).
TEST_F(Cli, LatticeBenchmarkScriptPrintsItsTable) {
  const std::string table = run_script("bench_lattice.sh", "16 2000");
  EXPECT_NE(table.find("| 8 x 8 (the seed's) | 208 | 384 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 16 x 16 | 800 | 1 536 |"), std::string::npos) << table;
  EXPECT_NE(table.find("by `scripts/bench_lattice.sh`"), std::string::npos) << table;
}

// The script behind the lattice page's table of random packings runs (one packing of each kind, 6 x
// 6 discs: seconds) and prints a row for each kind, counting the one packing as held or refused.
TEST_F(Cli, LatticePackingsScriptPrintsItsTable) {
  const std::string table = run_script("bench_lattice_packings.sh", "1 6");
  EXPECT_NE(table.find("by `scripts/bench_lattice_packings.sh 1 6`"), std::string::npos) << table;
  for (const std::string kind : {"deposited", "settled, compaction 1", "settled, compaction 30", "settled, compaction 300"}) {
    const auto row = table.find("| " + kind + " | ");
    ASSERT_NE(row, std::string::npos) << kind << "\n" << table;
    const std::string line = table.substr(row, table.find('\n', row) - row);
    // Held, or refused for one of the three reasons: the counts add up to the one packing.
    std::vector<int> counts;
    std::istringstream cells(line.substr(line.find(" of 1 |") + 7));
    for (std::string cell; counts.size() < 3 && std::getline(cells, cell, '|');) counts.push_back(std::stoi(cell));
    const int held = line.find("| 1 of 1 |") != std::string::npos ? 1 : 0;
    EXPECT_EQ(held + counts[0] + counts[1] + counts[2], 1) << line;
  }
}

// The script behind compaction.mc's tables runs (--quick: a few thousand walks) and prints every
// row. The stable scheme's conservation error is 0 in its table: every quantum reaches a boundary
// with its whole weight, so the sums agree to the last bit (a table that mixed up its columns, or a
// scheme that leaked, would show a non-zero figure there).
TEST_F(Cli, McBenchmarkScriptPrintsItsTables) {
  const std::string table = run_script("bench_mc.sh", "--quick");
  EXPECT_NE(table.find("by `scripts/bench_mc.sh`"), std::string::npos) << table;
  for (const std::string row : {"| drawn at every particle | reflects (default) |", "| drawn at every particle | absorbs (the thesis walk) |",
                                "| pool of 2^20 (default) | reflects (default) |", "| pool of 2^20 (default) | absorbs (the thesis walk) |",
                                "| top reflects (default) | ", "| top absorbs (the thesis walk) | "}) {
    EXPECT_NE(table.find(row), std::string::npos) << row << "\n" << table;
  }
  for (const std::string stable : {"| 0.4 | 0 | 0 |", "| 2 | 0 | 0 |", "| 5 | 0 | 0 |", "| 20 | 0 | 0 |"}) {
    EXPECT_NE(table.find(stable), std::string::npos) << stable << "\n" << table;
  }
}

// The script behind the spreading page's tables takes its section's table from the benchmark's
// report: here the noise study on one heap of a strip small enough for seconds.
TEST_F(Cli, SpreadingBenchmarkScriptPrintsItsSection) {
  const std::string table = run_script("bench_spreading.sh", "noise --noise 1 --candidate 'tiny=sample: {length: 0.15 mm, width: 0.16 mm}'", false);
  EXPECT_NE(table.find("by `scripts/bench_spreading.sh noise --noise 1"), std::string::npos) << table;
  EXPECT_NE(table.find("| candidate | response | particles in the layer |"), std::string::npos) << table;
  for (const std::string row : {"| tiny | absLTD \\[um\\] |", "| tiny | SCR \\[%\\] |", "| tiny | Sq \\[um\\] |"}) {
    EXPECT_NE(table.find(row), std::string::npos) << row << "\n" << table;
  }
  const std::string unknown = "'" + source("scripts/bench_spreading.sh") + "' nonsense > /dev/null 2>&1";
  EXPECT_NE(std::system(unknown.c_str()), 0);
  // A candidate whose scene the schema refuses stops the study before its first heap, naming it.
  const fs::path refused = dir_ / "refused.txt";
  const std::string bad = "'" + source("scripts/bench_spreading.sh") +
                          "' noise --noise 6 --candidate 'fine=fidelity: quick' --candidate 'typo=contact: {rolling: none, rolling_friction: 0}' > '" +
                          refused.string() + "' 2>&1";
  EXPECT_NE(std::system(bad.c_str()), 0);
  const std::string said = read_text(refused);
  EXPECT_NE(said.find("candidate 'typo'"), std::string::npos) << said;
  EXPECT_NE(said.find("rolling_friction"), std::string::npos) << said;
  EXPECT_EQ(said.find("heap 1"), std::string::npos) << said;  // no run was made
}

// The script behind the DEM page's speed table, on a few steps (LIGGGHTS is not installed by the
// set-up: the test runs where it is).
TEST_F(Cli, DemBenchmarkScriptPrintsItsTable) {
  if (std::system("command -v liggghts > /dev/null 2>&1") != 0) GTEST_SKIP() << "LIGGGHTS is not installed";
  const std::string table = run_script("bench_dem.sh", "20 1");
  EXPECT_NE(table.find("by `scripts/bench_dem.sh 20 1`"), std::string::npos) << table;
  EXPECT_NE(table.find("| without cohesion | epsd2 | 1 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| cohesive (simplified JKR in both) | epsd2 | 1 |"), std::string::npos) << table;
  EXPECT_GE(std::count(table.begin(), table.end(), '|'), 8 * 7) << table;  // the eight rows of the table
}

// Every relative link of the README, the changelog and the other pages leads to a file of the repository.
TEST_F(Cli, DocumentationLinksResolve) {
  int links = 0;
  for (const auto& page : documentation_pages()) {
    const std::string body = read_text(page);
    const std::regex link(R"(\]\(([^)#:\s]+)(#[^)\s]*)?\))");  // a path, perhaps with an anchor
    for (auto it = std::sregex_iterator(body.begin(), body.end(), link); it != std::sregex_iterator(); ++it) {
      const std::string target = (*it)[1];
      EXPECT_TRUE(fs::exists(page.parent_path() / target)) << page << " links to " << target;
      ++links;
    }
  }
  EXPECT_GE(links, 5);
}

// Every path of the repository a page names in backquotes (`plans/lattice_l9.yaml`,
// `simulators/dem/bench/compare_liggghts.sh`) exists, so that a moved or renamed file leaves no
// stale reference behind.
TEST_F(Cli, DocumentationPathsExist) {
  const std::regex path(R"(`((?:plans|scenes|scripts|simulators|tests|doe|stats|reports|cmake|evaluation)/[A-Za-z0-9_./-]*[A-Za-z0-9_/])[ `])");
  int paths = 0;
  for (const auto& page : documentation_pages()) {
    const std::string body = read_text(page);
    for (auto it = std::sregex_iterator(body.begin(), body.end(), path); it != std::sregex_iterator(); ++it) {
      const std::string named = (*it)[1];
      if (named.find('*') != std::string::npos) continue;
      EXPECT_TRUE(fs::exists(source(named))) << page << " names " << named;
      ++paths;
    }
  }
  EXPECT_GE(paths, 10);
}

// The plan shown in the plan reference (doe/README.md) is a valid plan (the docs must tell the truth).
TEST_F(Cli, ReadmePlanExampleIsValid) {
  const std::string readme = read_text(source("doe/README.md"));
  const auto section = readme.find("## Plans");
  ASSERT_NE(section, std::string::npos);
  const auto start = readme.find("```yaml\n", section);
  const auto end = readme.find("```", start + 8);
  ASSERT_NE(start, std::string::npos);
  const fs::path plan = write("readme.yaml", readme.substr(start + 8, end - start - 8));
  const Result result = doe("plan " + plan.string());
  EXPECT_EQ(result.status, 0) << result.output;
}

TEST_F(Cli, SchemaDocumentsPlanAndEngines) {
  const Result schema = doe("schema");
  ASSERT_EQ(schema.status, 0) << schema.output;
  EXPECT_NE(schema.output.find("simulator: <required>"), std::string::npos) << schema.output;
  EXPECT_NE(schema.output.find("array: auto"), std::string::npos);
  EXPECT_NE(schema.output.find("# --- simulator: compaction.janssen ---"), std::string::npos);
  EXPECT_NE(schema.output.find("  height: 10.16 mm"), std::string::npos);
  EXPECT_NE(schema.output.find("# --- simulator: dem.spreading ---"), std::string::npos);
  EXPECT_EQ(doe("schema compaction.jansen").status, 2);
}

TEST_F(Cli, RunStatusAndExport) {
  const fs::path out = dir_ / "run";
  const Result run = doe("run " + source("plans/compaction_janssen_l9.yaml") + " -o " + out.string() + " -j 2");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("[9/9] 100.0%"), std::string::npos) << run.output;
  const Result status = doe("status " + out.string());
  EXPECT_EQ(status.status, 0);
  EXPECT_NE(status.output.find("done 9, failed 0, pending 0"), std::string::npos) << status.output;
  const Result exported = doe("export " + out.string() + " --csv");
  ASSERT_EQ(exported.status, 0);
  const auto pressure = column(exported.output, "wall_pressure_mid");
  ASSERT_EQ(pressure.size(), 9u);
  // Exported in the plan's unit (MPa): between 0 and the applied 38.7 MPa.
  for (const auto& p : pressure) {
    EXPECT_GT(std::stod(p), 1.0);
    EXPECT_LT(std::stod(p), 38.7);
  }
  // --units names each column's unit in the header; the values are the same.
  const Result with_units = doe("export " + out.string() + " --units");
  ASSERT_EQ(with_units.status, 0);
  EXPECT_EQ(with_units.output.substr(0, with_units.output.find('\n')),
            "trial,row,replicate,status,wall_friction [-],internal_friction [-],height [mm],diameter [mm],bottom_fraction [-],"
            "friction_loss_fraction [-],wall_pressure_mid [MPa],wall_time_s,message");
  EXPECT_EQ(column(with_units.output, "wall_pressure_mid [MPa]"), pressure);
  // Running again into the same directory is refused; nothing is lost.
  const Result again = doe("run " + source("plans/compaction_janssen_l9.yaml") + " -o " + out.string());
  EXPECT_EQ(again.status, 1);
  EXPECT_NE(again.output.find("--resume"), std::string::npos);
  EXPECT_EQ(doe("status " + (dir_ / "nothing").string()).status, 1);
}

// Everything but the wall-time column, which differs from run to run.
std::string without_wall_time(const std::string& csv) {
  std::stringstream in(csv);
  std::string out;
  long skip = -1;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (skip < 0) skip = std::find(cells.begin(), cells.end(), "wall_time_s") - cells.begin();
    for (long i = 0; i < static_cast<long>(cells.size()); ++i) {
      if (i != skip) out += cells[static_cast<std::size_t>(i)] + ",";
    }
    out += "\n";
  }
  return out;
}

// The Monte Carlo plan with a few hundred walks a trial and three replicates: every trial's
// numbers depend on its own seed, so a resumed run that mixed up seeds, ran a trial twice or lost
// one would not export the same table.
std::string seeded_plan() {
  std::string plan = read_text(source("plans/compaction_mc_l9.yaml"));
  const auto at = plan.find("walks: 20000");
  if (at == std::string::npos) return "";
  plan.replace(at, 12, "walks: 400");
  const auto threads = plan.find("threads: 2");
  if (threads != std::string::npos) plan.replace(threads, 10, "threads: 1");
  return plan + "replicates: 3\n";
}

// The number of finished trials the run's progress lines last reported (they are written after
// each commit to the store), or -1 before the first.
int reported_trials(const fs::path& log) {
  std::ifstream in(log);
  int last = -1;
  for (std::string line; std::getline(in, line);) {
    const auto open = line.rfind('[');
    const auto slash = line.find('/', open == std::string::npos ? 0 : open);
    if (open != std::string::npos && slash != std::string::npos) {
      try {
        last = std::stoi(line.substr(open + 1, slash - open - 1));
      } catch (const std::exception&) {
      }
    }
  }
  return last;
}

// Killed (SIGKILL) twice, each time once the store has reported a few more finished trials than
// before (not after a fixed time, so a fast or a slow machine kills at the same point), then
// finished with --resume on another -j: the store held some but not all trials at each kill, and
// the finished table equals an uninterrupted run's, bit for bit but for wall times.
TEST_F(Cli, KilledRunResumesToTheSameResults) {
  const std::string text = seeded_plan();
  ASSERT_FALSE(text.empty());
  const fs::path plan = write("mc.yaml", text);
  const fs::path reference = dir_ / "reference";
  const Result full = doe("run " + plan.string() + " -o " + reference.string() + " -j 2 -q");
  ASSERT_EQ(full.status, 0) << full.output;

  const fs::path killed = dir_ / "killed";
  int held = 0;
  for (int attempt = 0; attempt < 2; ++attempt) {
    const fs::path log = dir_ / ("log" + std::to_string(attempt) + ".txt");
    std::vector<std::string> args = {"run", plan.string(), "-o", killed.string(), "-j", attempt == 0 ? "2" : "1"};
    if (attempt > 0) args.push_back("--resume");
    const pid_t pid = spawn_doe(args, log);
    int status = 0;
    bool exited = false;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    while (reported_trials(log) < held + 3 && std::chrono::steady_clock::now() < deadline) {
      if (waitpid(pid, &status, WNOHANG) == pid) {
        exited = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_FALSE(exited) << "the run ended before it was killed";
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    const Result after = doe("status " + killed.string());
    ASSERT_EQ(after.status, 0) << after.output;
    const auto at = after.output.find("done ");
    ASSERT_NE(at, std::string::npos) << after.output;
    const int done = std::stoi(after.output.substr(at + 5));
    EXPECT_GE(done, held + 3) << "the store lost trials it had reported";
    EXPECT_LT(done, 27) << "the kill came after the last trial";
    held = done;
  }
  const Result finish = doe("run " + plan.string() + " -o " + killed.string() + " --resume -j 2 -q");
  ASSERT_EQ(finish.status, 0) << finish.output;
  const Result status = doe("status " + killed.string());
  EXPECT_NE(status.output.find("done 27, failed 0, pending 0"), std::string::npos) << status.output;
  const std::string resumed = without_wall_time(doe("export " + killed.string()).output);
  EXPECT_EQ(resumed, without_wall_time(doe("export " + reference.string()).output));
  // The table's trials differ from one another (the seeds matter), so equal tables mean equal trials.
  const auto bottom = column(doe("export " + killed.string()).output, "bottom_fraction");
  ASSERT_EQ(bottom.size(), 27u);
  EXPECT_NE(bottom[0], bottom[9]);  // trial 1 and its replicate
}

// Starts a run of the seeded plan and waits until the store has reported `trials` finished ones;
// the pid, or -1 if the run ended first.
pid_t run_until_reported(const fs::path& plan, const fs::path& out, const fs::path& log, int trials) {
  const pid_t pid = spawn_doe({"run", plan.string(), "-o", out.string(), "-j", "2"}, log);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (reported_trials(log) < trials && std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return pid;
}


// Ctrl-C once: the trials in flight are cancelled, what finished is kept, exit 130 with the
// command that resumes.
TEST_F(Cli, InterruptStopsCleanlyAndSaysHowToResume) {
  const fs::path plan = write("mc.yaml", seeded_plan());
  const fs::path out = dir_ / "run";
  const pid_t pid = run_until_reported(plan, out, dir_ / "log.txt", 2);
  ASSERT_GT(pid, 0) << "the run ended before the interrupt";
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  const std::string text = read_text(dir_ / "log.txt");
  EXPECT_EQ(WEXITSTATUS(status), 130) << text;
  EXPECT_NE(text.find("--resume"), std::string::npos) << text;
  const Result report = doe("status " + out.string());
  EXPECT_EQ(report.status, 0);
  EXPECT_NE(report.output.find("pending"), std::string::npos) << report.output;
  const int done = std::stoi(report.output.substr(report.output.find("done ") + 5));
  EXPECT_GE(done, 2);
  EXPECT_LT(done, 27);
}

// Ctrl-C twice: the second ends the program at once (exit 130, no waiting for the trials in
// flight), and the store still opens with every trial it had reported; --resume finishes it.
TEST_F(Cli, SecondInterruptEndsAtOnceAndLosesNothingCommitted) {
  const fs::path plan = write("mc.yaml", seeded_plan());
  const fs::path out = dir_ / "run";
  const pid_t pid = run_until_reported(plan, out, dir_ / "log.txt", 2);
  ASSERT_GT(pid, 0) << "the run ended before the interrupt";
  const int reported = reported_trials(dir_ / "log.txt");
  kill(pid, SIGINT);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << read_text(dir_ / "log.txt");
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const Result report = doe("status " + out.string());
  ASSERT_EQ(report.status, 0) << report.output;
  const int done = std::stoi(report.output.substr(report.output.find("done ") + 5));
  EXPECT_GE(done, reported);
  const Result finish = doe("run " + plan.string() + " -o " + out.string() + " --resume -q");
  EXPECT_EQ(finish.status, 0) << finish.output;
  EXPECT_NE(doe("status " + out.string()).output.find("done 27, failed 0, pending 0"), std::string::npos);
}

}  // namespace

namespace {

// The Monte Carlo plan runs end to end (fewer walks than the committed plan, same factors), its
// stored plan reads back with the nested scene, the analysis runs on it unchanged, and the
// curves are kept in the store.
// --replicates on the command line: three runs of each L9 row, each replicate its own seed; the
// analysis reports the replicates (three blocks, 27 - 9 - 2 pure-error DF), the regression on every
// observation by default and on the nine row means with `analysis: {replicates: mean}` in a revised
// plan, which keeps the run's replicates; the resume hint and the hash know the count.
TEST_F(Cli, ReplicatesFromTheCommandLineAreAnalysedAsBlocks) {
  std::string plan = seeded_plan();
  ASSERT_FALSE(plan.empty());
  plan = plan.substr(0, plan.rfind("replicates: 3\n"));
  const fs::path file = write("mc.yaml", plan);
  const Result design = doe("plan " + file.string() + " --replicates 3 --csv");
  ASSERT_EQ(design.status, 0) << design.output;
  EXPECT_EQ(column(design.output, "trial").size(), 27u);
  const fs::path out = dir_ / "run";
  const Result run = doe("run " + file.string() + " -o " + out.string() + " --replicates 3 -q");
  ASSERT_EQ(run.status, 0) << run.output;
  // The stored plan holds the count: resuming without it is another plan.
  const Result other = doe("run " + file.string() + " -o " + out.string() + " --resume -q");
  EXPECT_NE(other.status, 0);
  EXPECT_NE(other.output.find("different plan"), std::string::npos) << other.output;
  const fs::path json = dir_ / "a.json";
  const Result analysis = doe("analyze " + out.string() + " --json " + json.string());
  ASSERT_EQ(analysis.status, 0) << analysis.output;
  EXPECT_NE(analysis.output.find("Replicates: 3 in each of 9 rows; the replicates' offsets"), std::string::npos) << analysis.output;
  const auto a = nlohmann::json::parse(std::ifstream(json));
  const auto& bottom = a["responses"]["bottom_fraction"];
  EXPECT_EQ(bottom["replicates"]["blocks"], 3);
  EXPECT_EQ(bottom["replicates"]["pure_error"]["dof"], 16);
  EXPECT_EQ(bottom["regression"]["total"]["dof"], 26);
  EXPECT_FALSE(bottom["regression"]["on_row_means"].get<bool>());
  // Each replicate drew its own walks: the pure error is not zero.
  EXPECT_GT(bottom["replicates"]["s"].get<double>(), 0.0);

  const fs::path revised = write("mc_means.yaml", plan + "  replicates: mean\n");
  const Result means = doe("analyze " + out.string() + " --plan " + revised.string() + " --json " + json.string());
  ASSERT_EQ(means.status, 0) << means.output;
  EXPECT_NE(means.output.find("Regression ANOVA on the 9 row means of 3 replicates"), std::string::npos) << means.output;
  const auto m = nlohmann::json::parse(std::ifstream(json));
  EXPECT_EQ(m["responses"]["bottom_fraction"]["regression"]["total"]["dof"], 8);
  EXPECT_TRUE(m["responses"]["bottom_fraction"]["regression"]["on_row_means"].get<bool>());
  // The lack of fit is the same test either way (balanced rows).
  EXPECT_NEAR(m["responses"]["bottom_fraction"]["replicates"]["lack_of_fit"]["f"].get<double>(),
              bottom["replicates"]["lack_of_fit"]["f"].get<double>(), 1e-9 * bottom["replicates"]["lack_of_fit"]["f"].get<double>());
}

// `doe confirm` on a replicated run: each point once per replicate (the replicate's own seed), every
// run stored, and the table shows the mean of the runs, which the regression on row means predicts.
TEST_F(Cli, ConfirmRunsEachPointOncePerReplicate) {
  std::string plan = seeded_plan();
  ASSERT_FALSE(plan.empty());
  const fs::path file = write("mc.yaml", plan);  // replicates: 3
  const fs::path out = dir_ / "run";
  ASSERT_EQ(doe("run " + file.string() + " -o " + out.string() + " -q").status, 0);
  const Result confirm = doe("confirm " + out.string());
  ASSERT_EQ(confirm.status, 0) << confirm.output;
  EXPECT_NE(confirm.output.find("simulated (mean of 3)"), std::string::npos) << confirm.output;
  const auto records = ptdoe::doe::ResultStore::open(out.string()).confirmations();
  std::map<std::string, std::vector<const ptdoe::doe::ConfirmationRecord*>> by_point;
  for (const auto& r : records) by_point[r.label].push_back(&r);
  ASSERT_FALSE(by_point.empty());
  for (const auto& [label, runs] : by_point) {
    SCOPED_TRACE(label);
    ASSERT_EQ(runs.size(), 3u);
    std::set<int> replicates;
    double sum = 0.0;
    for (const auto* r : runs) {
      replicates.insert(r->run.replicate);
      sum += r->run.responses.at("bottom_fraction");
    }
    EXPECT_EQ(replicates, (std::set<int>{1, 2, 3}));
    EXPECT_NE(runs[0]->run.responses.at("bottom_fraction"), runs[1]->run.responses.at("bottom_fraction"));  // their own walks
    // The printed mean, to its five significant digits.
    char mean[32];
    std::snprintf(mean, sizeof mean, "%.5g", sum / 3.0);
    EXPECT_NE(confirm.output.find(mean), std::string::npos) << confirm.output << " mean " << mean;
  }
  const Result report = doe("report " + out.string() + " -o " + (dir_ / "report").string());
  ASSERT_EQ(report.status, 0) << report.output;
  EXPECT_NE(read_text(dir_ / "report" / "report.md").find("(mean of 3)"), std::string::npos);
}

TEST_F(Cli, MonteCarloPlanRunsAndAnalyses) {
  std::string plan = read_text(source("plans/compaction_mc_l9.yaml"));
  const auto at = plan.find("walks: 20000");
  ASSERT_NE(at, std::string::npos);
  plan.replace(at, 12, "walks: 300");
  const fs::path file = write("mc.yaml", plan);
  const fs::path out = dir_ / "run";
  const Result run = doe("run " + file.string() + " -o " + out.string());
  ASSERT_EQ(run.status, 0) << run.output;
  const Result exported = doe("export " + out.string() + " --csv");
  ASSERT_EQ(exported.status, 0) << exported.output;
  const auto bottom = column(exported.output, "bottom_fraction");
  const auto loss = column(exported.output, "friction_loss_fraction");
  ASSERT_EQ(bottom.size(), 9u);
  for (std::size_t i = 0; i < 9; ++i) {
    // Every quantum ends at the bottom or the wall: the two fractions add up to one.
    EXPECT_NEAR(std::stod(bottom[i]) + std::stod(loss[i]), 1.0, 1e-9);
  }
  const Result analysis = doe("analyze " + out.string());
  ASSERT_EQ(analysis.status, 0) << analysis.output;
  EXPECT_NE(analysis.output.find("height"), std::string::npos);
  // The depth profile of trial 1 is an artifact in the HDF5 store.
  const std::string dump = "h5ls -r " + (out / "results.h5").string() + " 2>&1";
  FILE* pipe = popen(dump.c_str(), "r");
  std::string listing;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) listing += buffer;
  pclose(pipe);
  EXPECT_NE(listing.find("depth_profile"), std::string::npos) << listing;
}

}  // namespace
