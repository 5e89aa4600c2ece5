// Hostile and mistaken input through the real executable: text that must never run as a command,
// names that must not shift a table's columns, inputs that must not give silently wrong numbers.

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "temp_dir.hpp"
#include "text_file.hpp"
#include <nlohmann/json.hpp>

#include "support/process.hpp"

namespace {
namespace fs = std::filesystem;
using ptdoe::testing::ProcessResult;
using ptdoe::testing::run_doe;
using ptdoe::testing::run_program;

class Hostile : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(dir_ / "markers"); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  static std::string read(const fs::path& path) { return ptdoe::testing::read_text(path); }
  // A shell command that leaves a marker file if anything ever runs it.
  std::string touch(const std::string& marker) const { return "touch " + (dir_ / "markers" / marker).string(); }
  std::vector<std::string> markers() const {
    std::vector<std::string> out;
    for (const auto& entry : fs::directory_iterator(dir_ / "markers")) out.push_back(entry.path().filename().string());
    return out;
  }
  const ptdoe::testing::TempDir temp_{"ptdoe_hostile"};
  const fs::path dir_ = temp_.path();
};

// A closed-form study (seconds) whose plan name, derived response names and units hold what a
// shell, gnuplot, a CSV reader or a Markdown renderer would act on.
std::string hostile_plan(const std::string& name, const std::string& response, const std::string& unit) {
  const auto yaml = [](const std::string& text) { return nlohmann::json(text).dump(); };  // a JSON string is a YAML string
  return "name: " + yaml(name) + "\nsimulator: compaction.janssen\narray: L9\nfactors:\n"
         "  - {name: wall_friction, levels: [0.05, 0.10, 0.15]}\n"
         "  - {name: internal_friction, levels: [0.25, 0.35, 0.45]}\n"
         "  - {name: height, unit: mm, levels: [5, 10, 20]}\n"
         "  - {name: diameter, unit: mm, levels: [10, 20, 30]}\n"
         "responses:\n  - {name: bottom_fraction, goal: larger}\n"
         "  - {name: " + yaml(response) + ", unit: " + yaml(unit) + ", expr: 2 * bottom_fraction, goal: smaller}\n";
}

TEST_F(Hostile, ReportOfAHostilePlanRunsNothingAndShowsTheNames) {
  const std::string name = "study `" + touch("name") + "` $(" + touch("name2") + ") 'q\" \\ µm é";
  const std::string response = "bf,\"q\" `" + touch("response") + "` $(" + touch("response2") + ") ' \\";
  const std::string unit = "a,b `" + touch("unit") + "`";
  const fs::path plan = write("plan.yaml", hostile_plan(name, response, unit));
  const fs::path run = dir_ / "run";
  ProcessResult r = run_doe({"run", plan.string(), "-o", run.string(), "-q"});
  ASSERT_EQ(r.status, 0) << r.output;
  // The report folder's own name is hostile too: no shell ever sees it.
  const fs::path report = dir_ / ("report '$(" + touch("folder") + ")' `" + touch("folder2") + "`");
  r = run_doe({"report", run.string(), "-o", report.string()});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(markers(), std::vector<std::string>{}) << "a command written into the plan ran";
  const std::string html = read(report / "report.html");
  EXPECT_NE(html.find("bf,&quot;q&quot; `" + touch("response") + "`"), std::string::npos);
  std::string svgs;
  for (const auto& entry : fs::directory_iterator(report / "plots")) {
    if (entry.path().extension() == ".svg") svgs += read(entry.path());
  }
  EXPECT_NE(svgs.find("mean of " + response), std::string::npos) << "the label is not drawn as written";
}

// The exported CSV read back by Python's csv module (an independent RFC 4180 reader): the header
// names every column as the plan does, and every row has as many cells as the header.
TEST_F(Hostile, ExportedCsvKeepsItsColumnsInARealCsvReader) {
  const std::string response = "bf,\"q\" x";
  const std::string unit = "a,b";
  const fs::path plan = write("plan.yaml", hostile_plan("csv", response, unit));
  const fs::path run = dir_ / "run";
  ASSERT_EQ(run_doe({"run", plan.string(), "-o", run.string(), "-q"}).status, 0);
  const ProcessResult exported = run_doe({"export", run.string(), "--csv"});
  ASSERT_EQ(exported.status, 0) << exported.output;
  const fs::path csv = write("export.csv", exported.output);
  const ProcessResult parsed = run_program(
      {"python3", "-c",
       "import csv, json, sys\nrows = list(csv.reader(open(sys.argv[1], newline='')))\nprint(json.dumps(rows))", csv.string()});
  ASSERT_EQ(parsed.status, 0) << parsed.output << " (scripts/dependencies.sh installs python3)";
  const nlohmann::json rows = nlohmann::json::parse(parsed.output);
  ASSERT_EQ(rows.size(), 10u);
  const std::vector<std::string> header = rows[0];
  const std::vector<std::string> expected = {"trial", "row", "replicate", "status", "wall_friction", "internal_friction", "height",
                                             "diameter", "bottom_fraction", response, "wall_time_s", "message"};
  EXPECT_EQ(header, expected);
  for (const auto& row : rows) EXPECT_EQ(row.size(), header.size());
  // The derived column holds twice the bottom fraction, in the column its name heads.
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_DOUBLE_EQ(std::stod(rows[i][9].get<std::string>()), 2.0 * std::stod(rows[i][8].get<std::string>()));
  }
  // And the project's own reader takes the file back for an analysis, same as from the store.
  const ProcessResult from_csv = run_doe({"analyze", "--csv", csv.string(), "--plan", plan.string()});
  const ProcessResult from_store = run_doe({"analyze", run.string()});
  ASSERT_EQ(from_csv.status, 0) << from_csv.output;
  EXPECT_EQ(from_csv.output.substr(from_csv.output.find('\n')), from_store.output.substr(from_store.output.find('\n')));
}

// A plan over 64 KiB (long comments, a long description) runs, its text is stored whole and a
// resumed run and an analysis read it back.
TEST_F(Hostile, APlanOverSixtyFourKilobytesRunsAndIsStoredWhole) {
  std::string comments;
  while (comments.size() < 100 * 1024) comments += "# a measured curve, kept with the plan: 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9\n";
  const std::string text = comments + hostile_plan("big", "twice", "-") + "description: \"" + std::string(70000, 'd') + "\"\n";
  const fs::path plan = write("big.yaml", text);
  const fs::path run = dir_ / "run";
  ProcessResult r = run_doe({"run", plan.string(), "-o", run.string(), "-q"});
  ASSERT_EQ(r.status, 0) << r.output;
  r = run_doe({"run", plan.string(), "-o", run.string(), "-q", "--resume"});
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(run_doe({"analyze", run.string()}).status, 0);
  const ProcessResult dump = run_program({"h5dump", "-d", "/plan/source_yaml", "-b", "-o", (dir_ / "source.bin").string(), (run / "results.h5").string()});
  ASSERT_EQ(dump.status, 0) << dump.output;
  EXPECT_EQ(read(dir_ / "source.bin"), text);
}

// A run that fails before its store exists leaves no lock and no temporary file behind: here
// the temporary's place is taken by a folder of the user's, so the store cannot be made.
TEST_F(Hostile, ARunThatCannotStartLeavesNothingBehind) {
  const fs::path plan = write("plan.yaml", hostile_plan("p", "twice", "-"));
  const fs::path run = dir_ / "run";
  fs::create_directories(run / "results.h5.tmp" / "keep");
  const ProcessResult r = run_doe({"run", plan.string(), "-o", run.string(), "-q"});
  EXPECT_EQ(r.status, 1) << r.output;
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(run)) left.push_back(entry.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"results.h5.tmp"}) << "the lock or a half-made store was left";
}

// A derived response that is not a number fails its trial, as the README promises for engine
// responses: 1 / (height - 10) at height 10 mm is infinite, sqrt(-x) is NaN.
TEST_F(Hostile, ADerivedResponseThatIsNotANumberFailsItsTrial) {
  std::string text = hostile_plan("nan", "twice", "-");
  text += "  - {name: inverse, unit: 1/mm, expr: 1 / (height - 10)}\n  - {name: root, expr: sqrt(-bottom_fraction)}\n";
  const fs::path plan = write("plan.yaml", text);
  const fs::path run = dir_ / "run 'a' $(b)";
  ProcessResult r = run_doe({"run", plan.string(), "-o", run.string(), "-q"});
  EXPECT_EQ(r.status, 3) << r.output;
  // The command it suggests is quoted for the shell: run as printed, it reads the same folder.
  const auto see = r.output.find("see  ");
  ASSERT_NE(see, std::string::npos) << r.output;
  const std::string suggested = r.output.substr(see + 5, r.output.find('\n', see) - see - 5);
  EXPECT_EQ(suggested, "doe status '" + dir_.string() + "/run '\\''a'\\'' $(b)'");
  const ProcessResult shell = run_program({"sh", "-c", std::string(PTDOE_DOE_EXE) + suggested.substr(3)});
  EXPECT_NE(shell.output.find("done 0, failed 9"), std::string::npos) << shell.output;
  r = run_doe({"status", run.string()});
  EXPECT_NE(r.output.find("done 0, failed 9"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("derived response 'inverse' = 1 / (height - 10) is infinite"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("derived response 'root' = sqrt(-bottom_fraction) is NaN"), std::string::npos) << r.output;
}

const std::string kTable6 = std::string(PTDOE_SHARED_DIR) + "/reference/spreading_l27_table6.csv";
const std::string kSpreading = std::string(PTDOE_SOURCE_DIR) + "/plans/spreading_l27.yaml";

bool prints_nan_or_inf(const std::string& text) {
  for (const char* bad : {"nan", "NaN", "inf", "Inf"}) {
    if (text.find(bad) != std::string::npos) return true;
  }
  return false;
}

// A value of 1e308 in an analysed table printed -nan%, S = inf and -inf in the equation, and the
// report then failed; now that response is left out by name and the rest is analysed and drawn.
TEST_F(Hostile, AHugeValueInATableIsNamedAndTheRestAnalysed) {
  std::string table = read(kTable6);
  const std::string row9 = "9,0.01,2000,5.0,5,-21.5,21.5,99.3";
  ASSERT_NE(table.find(row9), std::string::npos);
  table.replace(table.find(row9), row9.size(), "9,0.01,2000,5.0,5,-21.5,21.5,1e308");
  const fs::path csv = write("huge.csv", table);
  const ProcessResult r = run_doe({"analyze", "--csv", csv.string(), "--plan", kSpreading});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("SCR of trial 9 is 1e+308, beyond what sums of squares hold"), std::string::npos) << r.output;
  EXPECT_FALSE(prints_nan_or_inf(r.output.substr(r.output.find('\n')))) << r.output;
  const ProcessResult report = run_doe({"report", "--csv", csv.string(), "--plan", kSpreading, "-o", (dir_ / "report").string()});
  EXPECT_EQ(report.status, 0) << report.output;
}

// Three rows of L27: u_tr is at its first level in all of them, and the other factors move
// together. The analysis says which factors are not estimable, ranks none of them, fits none of
// their terms and leaves them out of the optimum (printed "not estimable").
TEST_F(Hostile, TooFewRowsSayWhatIsNotEstimable) {
  std::stringstream in(read(kTable6));
  std::string text, line;
  for (int k = 0; k < 4 && std::getline(in, line); ++k) text += line + "\n";
  const fs::path csv = write("three.csv", text);
  const ProcessResult r = run_doe({"analyze", "--csv", csv.string(), "--plan", kSpreading, "--json", (dir_ / "a.json").string()});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("the design is not estimable for u_tr: it was observed at one level only (0.01)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("u_tr not estimable"), std::string::npos) << r.output;
  const nlohmann::json j = nlohmann::json::parse(read(dir_ / "a.json"));
  EXPECT_TRUE(j["responses"]["SCR"]["taguchi"]["means"]["u_tr"]["rank"].is_null());
  EXPECT_TRUE(j["responses"]["SCR"]["optimum"]["values"]["u_tr"].is_null());
  EXPECT_FALSE(prints_nan_or_inf(r.output.substr(r.output.find('\n')))) << r.output;
}

// doe metrics: a table in micrometres (all-zero metrics and a layer mass of 1e11 kg before), a
// particle below the substrate, particles outside the sample (counted in the mass behind PD_tr
// before, without a word), an empty sample, and grids too fine for memory (std::bad_alloc before).
TEST_F(Hostile, LayerTablesThatCannotBeAMetreLayerAreRefusedOrExplained) {
  const fs::path um = write("um.csv", "id,diameter,x,y,z\n1,20,0,0,10\n2,30,100,0,15\n");
  ProcessResult r = run_doe({"metrics", um.string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("um.csv:2: diameter 20 m is not a powder particle: the table's lengths are in metres"), std::string::npos) << r.output;
  const fs::path below = write("below.csv", "id,diameter,x,y,z\n1,2e-5,0,0,1e-5\n2,2e-5,1e-4,0,-1e-5\n");
  r = run_doe({"metrics", below.string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("below.csv:3: the centre lies 10 um below the substrate"), std::string::npos) << r.output;
  // Two touching 20 um spheres over the sample and one outside: PD_tr counts the two only, so it
  // equals what the table of the two alone gives, and a note says what was left out.
  const std::string inside = "id,diameter,x,y,z\n1,2e-5,0,0,1e-5\n2,2e-5,2e-5,0,1e-5\n";
  const fs::path two = write("two.csv", inside);
  const fs::path three = write("three.csv", inside + "3,4e-5,6e-4,0,2e-5\n");
  const fs::path j2 = dir_ / "two.json", j3 = dir_ / "three.json";
  ASSERT_EQ(run_doe({"metrics", two.string(), "--json", j2.string()}).status, 0);
  r = run_doe({"metrics", three.string(), "--json", j3.string()});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("note: 1 of 3 particles (80.0 % of the volume) have their centres outside the sample"), std::string::npos) << r.output;
  const nlohmann::json a = nlohmann::json::parse(read(j2)), b = nlohmann::json::parse(read(j3));
  EXPECT_EQ(a["PD_tr_pct"], b["PD_tr_pct"]);
  EXPECT_EQ(b["particles_outside"], 1);
  const fs::path away = write("away.csv", "id,diameter,x,y,z\n1,2e-5,5e-4,4e-4,1e-5\n");
  r = run_doe({"metrics", away.string(), "--square-um", "100"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("no particle centre lies over the 100 x 100 um sample"), std::string::npos) << r.output;
  for (const std::vector<std::string>& option : {std::vector<std::string>{"--grid-um", "0.001"}, {"--square-um", "1e9"}}) {
    r = run_doe({"metrics", two.string(), option[0], option[1]});
    EXPECT_EQ(r.status, 2) << r.output;  // a value the option cannot take
    EXPECT_NE(r.output.find("GB, more than half of this machine's"), std::string::npos) << r.output;
  }
  r = run_doe({"metrics", "--help"});
  EXPECT_NE(r.output.find("the layer is the particles whose centres lie over the sample"), std::string::npos) << r.output;
}

// Command-line conventions: a mistyped command or option gets the nearest one suggested, doe help
// works, mistakes on the command line exit with 2 (CLI11's own codes were 105 to 109), range
// messages are short, --version says what the binary is.
TEST_F(Hostile, CommandLineMistakesAreNamedWithTheNearestCommandOrOption) {
  ProcessResult r = run_doe({"rn"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unknown command 'rn' (did you mean 'run'?)"), std::string::npos) << r.output;
  r = run_doe({});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("a command is required"), std::string::npos) << r.output;
  r = run_doe({"--bogus"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unknown option '--bogus'"), std::string::npos) << r.output;
  r = run_doe({"help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("calibrate"), std::string::npos) << r.output;
  r = run_doe({"help", "run"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
  r = run_doe({"help", "rn"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("did you mean 'run'?"), std::string::npos) << r.output;
  const fs::path plan = write("plan.yaml", hostile_plan("cli", "twice", "-"));
  r = run_doe({"run", plan.string(), "-o", (dir_ / "run").string(), "--resum"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unknown option '--resum' (did you mean '--resume'?)"), std::string::npos) << r.output;
  r = run_doe({"run", plan.string(), "-o", (dir_ / "run").string(), "-j", "0"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--jobs: must be a whole number from 1 to 4096, not 0"), std::string::npos) << r.output;
  EXPECT_LT(r.output.size(), 200u) << r.output;
  r = run_doe({"run", plan.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--output is required"), std::string::npos) << r.output;
  r = run_doe({"metrics", "x.csv", "--grid-um", "-1"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--grid-um: must be above 0, not -1"), std::string::npos) << r.output;
  r = run_doe({"analyze", "--csv", "x.csv"});
  EXPECT_EQ(r.status, 2);
  r = run_doe({"run", plan.string(), "-o", (dir_ / "run").string(), "--retry-failed"});
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(dir_ / "run")) << "a refused command started the run";
  r = run_doe({"--version"});
  EXPECT_EQ(r.status, 0);
  for (const char* part : {"doe (ptdoe) ", "commit ", "GCC ", "HDF5 1.", "Eigen 3."}) EXPECT_NE(r.output.find(part), std::string::npos) << part << r.output;
}

// --fidelity for an engine without presets is refused (it was ignored); so is a plan without factors.
TEST_F(Hostile, FidelityWithoutPresetsAndAFactorlessPlanAreRefused) {
  const fs::path plan = write("plan.yaml", hostile_plan("fidelity", "twice", "-"));
  ProcessResult r = run_doe({"run", plan.string(), "-o", (dir_ / "run").string(), "--fidelity", "bogus"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--fidelity: 'bogus': compaction.janssen has no fidelity presets"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "run"));
  const fs::path empty = write("empty.yaml", "simulator: compaction.janssen\nfactors: []\n");
  r = run_doe({"run", empty.string(), "-o", (dir_ / "run2").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("factors: a plan needs at least one factor"), std::string::npos) << r.output;
}

// Text that is not UTF-8 in a plan (the name: doe analyze --json then died and left an empty file),
// in a scene file and in a CSV table is refused where it is.
TEST_F(Hostile, TextThatIsNotUtf8IsRefusedWhereItIs) {
  const fs::path plan = write("latin1.yaml", "name: caf\xE9\n" + hostile_plan("x", "twice", "-").substr(10));
  ProcessResult r = run_doe({"run", plan.string(), "-o", (dir_ / "run").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("latin1.yaml:1:10: byte 0xE9 is not UTF-8 text"), std::string::npos) << r.output;
  const fs::path scene = write("scene.yaml", "simulator: compaction.janssen\n# \xFF\n");
  r = run_doe({"sim", scene.string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("scene.yaml:2:3: byte 0xFF is not UTF-8 text"), std::string::npos) << r.output;
  const fs::path csv = write("t.csv", "trial,wall_friction\n1,0.05\xA0\n");
  r = run_doe({"analyze", "--csv", csv.string(), "--plan", write("ok.yaml", hostile_plan("x", "twice", "-")).string(), "--json",
               (dir_ / "out.json").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("t.csv:2:7: byte 0xA0 is not UTF-8 text"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out.json")) << "a failed command left an output file";
}

// A damaged results file never gives other numbers and never crashes: with one byte changed at
// each of a few hundred places, doe export prints what it printed before or refuses the file with
// an error naming it (the store's metadata carries checksums; its artifacts' chunks too).
TEST_F(Hostile, ADamagedStoreIsRefusedNeverMisread) {
  const fs::path plan = write("plan.yaml", hostile_plan("damage", "twice", "-"));
  const fs::path run = dir_ / "run";
  ASSERT_EQ(run_doe({"run", plan.string(), "-o", run.string(), "-q"}).status, 0);
  const std::string good = read(run / "results.h5");
  const ProcessResult reference = run_doe({"export", run.string()});
  ASSERT_EQ(reference.status, 0);
  const std::string numbers = reference.output;
  const fs::path damaged = dir_ / "damaged.h5";
  int refused = 0, same = 0;
  for (std::size_t at = 3; at < good.size(); at += 41) {
    std::string bytes = good;
    bytes[at] = static_cast<char>(bytes[at] ^ 0x5a);
    std::ofstream(damaged, std::ios::binary) << bytes;
    const ProcessResult r = run_doe({"export", damaged.string()});
    if (r.status == 0) {
      // Everything printed (numbers, statuses, wall times) must be what the good file gives.
      EXPECT_EQ(r.output, numbers) << "byte " << at << " changed the numbers";
      ++same;
    } else {
      EXPECT_EQ(r.status, 1) << "byte " << at << ": " << r.output;
      EXPECT_NE(r.output.find(damaged.string()), std::string::npos) << "byte " << at << ": " << r.output;
      ++refused;
    }
  }
  EXPECT_GT(refused, same) << "most damage should be detected";
}

// The README's exit-status table lists the statuses the program names in its help, no more and
// no fewer (each is produced by a test: 1 and 2 above, 3 by the failing derived response, 130 by
// the interrupt test of cli_test).
TEST_F(Hostile, TheReadmeExitTableIsTheProgramsOwn) {
  const std::string readme = read(std::string(PTDOE_SOURCE_DIR) + "/README.md");
  const auto table = readme.find("| exit status | meaning |");
  ASSERT_NE(table, std::string::npos);
  std::vector<std::string> listed;
  std::stringstream rows(readme.substr(table));
  std::string line;
  std::getline(rows, line);
  std::getline(rows, line);  // the separator
  while (std::getline(rows, line) && line.rfind("| ", 0) == 0) listed.push_back(line.substr(2, line.find(' ', 2) - 2));
  EXPECT_EQ(listed, (std::vector<std::string>{"0", "1", "2", "3", "130"}));
  const ProcessResult help = run_doe({"--help"});
  EXPECT_NE(help.output.find("Exit status: 0 success, 1 an error (printed), 2 a mistake on the command line, 3 some trials failed, "
                             "130 interrupted."),
            std::string::npos)
      << help.output;
}

}  // namespace
