#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "ptdoe/doe/plan.hpp"

namespace ptdoe::doe {
namespace {

const std::string kJanssen = R"(simulator: compaction.janssen
array: L9
factors:
  - name: wall_friction
    levels: [0.05, 0.10, 0.15]
  - name: height
    unit: mm
    levels: [5, 10, 20]
)";

// The first diagnostic of a plan that must fail.
sim::Diagnostic first_error(const std::string& text) {
  try {
    parse_plan(text, "bad.yaml");
  } catch (const sim::ValidationError& error) {
    EXPECT_FALSE(error.diagnostics().empty());
    EXPECT_NE(std::string(error.what()).find("bad.yaml:"), std::string::npos) << error.what();
    return error.diagnostics().items().front();
  }
  ADD_FAILURE() << "plan was accepted:\n" << text;
  return {};
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(Plan, ValidPlanExpandsIntoTrials) {
  const Plan plan = parse_plan(kJanssen, "ok.yaml");
  EXPECT_EQ(plan.name, "ok");
  EXPECT_EQ(plan.array->name, "L9(3^4)");
  ASSERT_EQ(plan.trial_count(), 9);
  const auto trials = plan.trials();
  EXPECT_EQ(trials[5].levels, (std::vector<int>{1, 2}));  // L9 row 6: 2 3 1 2
  EXPECT_DOUBLE_EQ(trials[5].values[1], 20.0);
  EXPECT_DOUBLE_EQ(plan.parameters_for(trials[5]).number("height"), 0.020);
  EXPECT_EQ(plan.responses.size(), 4u);  // every engine response when none are listed
  EXPECT_NE(plan.resolved_text.find("column: 2"), std::string::npos) << plan.resolved_text;
}

TEST(Plan, SeedsDependOnPlanSeedAndTrialOnly) {
  const Plan a = parse_plan(kJanssen + "seed: 7\n", "a.yaml");
  const Plan b = parse_plan(kJanssen + "seed: 7\n", "b.yaml");
  const Plan c = parse_plan(kJanssen + "seed: 8\n", "c.yaml");
  EXPECT_EQ(a.trials()[3].seed, b.trials()[3].seed);
  EXPECT_NE(a.trials()[3].seed, c.trials()[3].seed);
  EXPECT_NE(a.trials()[3].seed, a.trials()[4].seed);
}

TEST(Plan, ReplicatesRepeatEveryRowWithOwnSeeds) {
  const Plan plan = parse_plan(kJanssen + "replicates: 3\n", "r.yaml");
  ASSERT_EQ(plan.trial_count(), 27);
  const auto trials = plan.trials();
  EXPECT_EQ(trials[9].row, 1);
  EXPECT_EQ(trials[9].replicate, 2);
  EXPECT_EQ(trials[9].values, trials[0].values);
  EXPECT_NE(trials[9].seed, trials[0].seed);
}

// How the analysis treats replicates: `mean` sets the regression on row means and is written to the
// resolved plan (so a stored run analyses as it was planned); the default is left out of it (the
// resolved plans of earlier stores are unchanged); a misspelt choice names its line and the choices;
// a count from the command line replaces the plan's.
TEST(Plan, AnalysisReplicatesChoosesTheRegressionOnRowMeans) {
  const Plan plain = parse_plan(kJanssen + "replicates: 2\n", "p.yaml");
  EXPECT_FALSE(plain.analysis.regression_on_row_means);
  EXPECT_EQ(plain.resolved_text.find("replicates: mean"), std::string::npos);
  const Plan means = parse_plan(kJanssen + "replicates: 2\nanalysis: {replicates: mean}\n", "m.yaml");
  EXPECT_TRUE(means.analysis.regression_on_row_means);
  EXPECT_TRUE(parse_plan(means.resolved_text, "resolved.yaml").analysis.regression_on_row_means);
  EXPECT_EQ(means.hash, plain.hash);  // an analysis setting: the same trials
  const auto d = first_error(kJanssen + "analysis:\n  replicates: means\n");
  EXPECT_EQ(d.path, "analysis.replicates");
  EXPECT_NE(d.message.find("did you mean 'mean'"), std::string::npos) << d.message;
  const Plan counted = parse_plan(kJanssen + "replicates: 2\n", "c.yaml", "", 5);
  EXPECT_EQ(counted.trial_count(), 45);
  EXPECT_NE(counted.hash, plain.hash);
}

TEST(Plan, UnknownKeyNamesLineAndSuggests) {
  const auto d = first_error(replace(kJanssen, "array: L9", "arrya: L9"));
  EXPECT_EQ(d.mark.line, 2);
  EXPECT_EQ(d.path, "arrya");
  EXPECT_NE(d.message.find("did you mean 'array'"), std::string::npos) << d.message;
  const auto nested = first_error(replace(kJanssen, "    levels: [5, 10, 20]", "    levles: [5, 10, 20]"));
  EXPECT_EQ(nested.mark.line, 8);
  EXPECT_NE(nested.message.find("did you mean 'levels'"), std::string::npos) << nested.message;
}

TEST(Plan, WrongTypeIsReported) {
  const auto d = first_error(replace(kJanssen, "[5, 10, 20]", "[5, ten, 20]"));
  EXPECT_EQ(d.path, "factors[1].levels[1]");
  EXPECT_EQ(d.mark.line, 8);
  EXPECT_NE(d.message.find("expected number"), std::string::npos) << d.message;
}

TEST(Plan, WrongNumberOfLevelsForTheArray) {
  const auto d = first_error(replace(kJanssen, "[5, 10, 20]", "[5, 20]"));
  EXPECT_NE(d.message.find("2 levels"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("L9(3^4)"), std::string::npos) << d.message;
}

TEST(Plan, NonMonotonicAndDuplicateLevels) {
  const auto d = first_error(replace(kJanssen, "[5, 10, 20]", "[5, 20, 10]"));
  EXPECT_NE(d.message.find("monotonic"), std::string::npos) << d.message;
  EXPECT_EQ(d.path, "factors[1].levels[2]");
  const auto dup = first_error(replace(kJanssen, "[5, 10, 20]", "[5, 10, 10]"));
  EXPECT_NE(dup.message.find("duplicate level 10"), std::string::npos) << dup.message;
}

TEST(Plan, ImpossiblePhysicalValues) {
  const auto d = first_error(replace(kJanssen, "[5, 10, 20]", "[-5, 10, 20]"));
  EXPECT_NE(d.message.find("impossible"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("-5 mm"), std::string::npos) << d.message;
  // A negative blade speed in the spreading scene.
  const std::string spreading = "simulator: dem.spreading\nfactors:\n  - {name: u_tr, unit: m/s, levels: [-0.01, 0.05, 0.1]}\n";
  const auto speed = first_error(spreading);
  EXPECT_EQ(speed.mark.line, 3);
  EXPECT_NE(speed.message.find("u_tr"), std::string::npos) << speed.message;
  // Combinations: wall friction above mu_i / (1 + mu_i) in one trial.
  const auto combination = first_error(replace(kJanssen, "[0.05, 0.10, 0.15]", "[0.05, 0.10, 0.25]"));
  EXPECT_NE(combination.message.find("trial 7"), std::string::npos) << combination.message;
  EXPECT_NE(combination.message.find("no real solution"), std::string::npos) << combination.message;
}

TEST(Plan, UnitsAreChecked) {
  const auto missing = first_error(replace(kJanssen, "    unit: mm\n", ""));
  EXPECT_NE(missing.message.find("needs a unit"), std::string::npos) << missing.message;
  const auto wrong = first_error(replace(kJanssen, "unit: mm", "unit: Hz"));
  EXPECT_NE(wrong.message.find("'Hz' is a frequency unit, but height is a length"), std::string::npos) << wrong.message;
  EXPECT_EQ(wrong.mark.line, 7);
  const auto unknown = first_error(replace(kJanssen, "unit: mm", "unit: milimetre"));
  EXPECT_NE(unknown.message.find("unknown unit"), std::string::npos) << unknown.message;
}

TEST(Plan, UnknownSimulatorFactorAndResponse) {
  const auto sim = first_error(replace(kJanssen, "compaction.janssen", "compaction.jansen"));
  EXPECT_NE(sim.message.find("did you mean 'compaction.janssen'"), std::string::npos) << sim.message;
  EXPECT_EQ(sim.mark.line, 1);
  const auto factor = first_error(replace(kJanssen, "name: height", "name: hieght"));
  EXPECT_NE(factor.message.find("did you mean 'height'"), std::string::npos) << factor.message;
  const auto response = first_error(kJanssen + "responses:\n  - name: bottom_fractoin\n");
  EXPECT_NE(response.message.find("did you mean 'bottom_fraction'"), std::string::npos) << response.message;
}

TEST(Plan, FactorOnAnInteractionColumn) {
  const std::string text = R"(simulator: dem.spreading
array: L27
factors:
  - {name: u_tr, unit: m/s, levels: [0.01, 0.05, 0.1], column: 1}
  - {name: f_vib, unit: Hz, levels: [500, 1000, 2000], column: 2}
  - {name: A_vib, unit: um, levels: [1, 2.5, 5], column: 4}
interactions:
  - [u_tr, f_vib]
)";
  const auto d = first_error(text);
  EXPECT_EQ(d.mark.line, 6);
  EXPECT_NE(d.message.find("column 4 of L27(3^13) holds the interaction u_tr x f_vib"), std::string::npos) << d.message;
}

TEST(Plan, YamlSyntaxErrorsCarryTheirPosition) {
  const auto d = first_error("simulator: compaction.janssen\nfactors: [\n");
  EXPECT_GE(d.mark.line, 2);
  EXPECT_NE(d.message.find("not valid YAML"), std::string::npos);
}

TEST(Plan, AutomaticArrayIsTheSmallestThatFits) {
  EXPECT_EQ(parse_plan(replace(kJanssen, "array: L9\n", ""), "a.yaml").array->name, "L9(3^4)");
  const std::string two_level = R"(simulator: compaction.janssen
factors:
  - {name: wall_friction, levels: [0.05, 0.1]}
  - {name: internal_friction, levels: [0.25, 0.5]}
  - {name: height, unit: mm, levels: [5, 10]}
interactions: [[wall_friction, internal_friction], [wall_friction, height], [internal_friction, height]]
)";
  const Plan plan = parse_plan(two_level, "two.yaml");
  EXPECT_EQ(plan.array->name, "L8(2^7)");
  EXPECT_EQ(plan.interactions.size(), 3u);
  // The stored (resolved) plan lists the interactions' columns and reads back as the same trials
  // (export, analyze and confirm re-read it).
  ASSERT_NE(plan.resolved_text.find("interaction_columns"), std::string::npos);
  const Plan again = parse_plan(plan.resolved_text, "stored");
  EXPECT_EQ(again.hash, plan.hash);
}

// A fidelity preset fills what the scene leaves out; --fidelity replaces the scene's choice, and
// the stored plan (every key explicit) reads back with the same hash.
TEST(Plan, FidelityPresetsFillTheSceneAndTravelWithTheStoredPlan) {
  const std::string text = "simulator: dem.spreading\narray: L9\nfactors:\n  - {name: u_tr, unit: m/s, levels: [0.01, 0.05, 0.1]}\n"
                           "scene:\n  fidelity: quick\n  sample: {width: 0.3 mm}\n";
  const Plan quick = parse_plan(text, "q.yaml");
  EXPECT_DOUBLE_EQ(quick.base_parameters.number("sample.length"), 0.4e-3);  // from the preset
  EXPECT_DOUBLE_EQ(quick.base_parameters.number("sample.width"), 0.3e-3);   // the scene's own
  EXPECT_DOUBLE_EQ(quick.base_parameters.number("material.shear_modulus"), 1e6);
  const Plan standard = parse_plan(text, "q.yaml", "standard");
  EXPECT_DOUBLE_EQ(standard.base_parameters.number("sample.length"), 1e-3);
  EXPECT_NE(standard.hash, quick.hash);
  EXPECT_EQ(parse_plan(quick.resolved_text, "stored").hash, quick.hash);
  try {
    parse_plan(text, "q.yaml", "quik");
    FAIL() << "an unknown fidelity was accepted";
  } catch (const sim::ValidationError& error) {
    EXPECT_NE(std::string(error.what()).find("did you mean 'quick'"), std::string::npos) << error.what();
  }
}

// A mistake in the scene of an engine with presets is reported where it stands, the preset merged
// in or not (merging once copied the scene and every error read line 1), nested keys included.
TEST(Plan, SceneMistakesUnderAPresetKeepTheirLine) {
  const std::string text = "simulator: dem.spreading\narray: L9\nfactors:\n  - {name: u_tr, unit: m/s, levels: [0.01, 0.05, 0.1]}\n"
                           "scene:\n  fidelity: quick\n  A_vib: 5000 um\n  sample: {width: -0.3 mm}\n  heap: {seeed: 3}\n";
  try {
    parse_plan(text, "q.yaml", "standard");
    FAIL() << "the plan was accepted";
  } catch (const sim::ValidationError& error) {
    std::map<std::string, int> line_of;
    for (const auto& item : error.diagnostics().items()) line_of[item.path] = item.mark.line;
    EXPECT_EQ(line_of["scene.A_vib"], 7) << error.what();
    EXPECT_EQ(line_of["scene.sample.width"], 8) << error.what();
    EXPECT_EQ(line_of["scene.heap.seeed"], 9) << error.what();
  }
  // The merge leaves the caller's scene as written (--fidelity does not overwrite its key).
  const YAML::Node scene = YAML::Load("fidelity: quick\nmaterial: {density: 3900 kg/m^3}\n");
  sim::Diagnostics d;
  const sim::EngineInfo* engine = parse_plan(replace(text, "  A_vib: 5000 um\n  sample: {width: -0.3 mm}\n  heap: {seeed: 3}\n", ""), "ok.yaml").engine;
  ASSERT_NE(engine, nullptr);
  const YAML::Node merged = sim::with_preset(*engine, scene, "fine", d, "scene");
  EXPECT_EQ(merged["fidelity"].as<std::string>(), "fine");
  EXPECT_EQ(merged["material"]["density"].as<std::string>(), "3900 kg/m^3");
  EXPECT_TRUE(merged["material"]["shear_modulus"].IsDefined());  // the preset's, beside the scene's own
  EXPECT_EQ(scene["fidelity"].as<std::string>(), "quick");
  EXPECT_FALSE(scene["material"]["shear_modulus"].IsDefined());
}

TEST(Plan, FactorAlsoInSceneIsAnError) {
  const auto d = first_error(kJanssen + "scene:\n  height: 10 mm\n");
  EXPECT_EQ(d.path, "scene.height");
}

// The paper's design (seed 002, Table 6) from plans/spreading_l27.yaml, row for row.
TEST(Plan, SpreadingPlanReproducesTable6) {
  const Plan plan = load_plan(std::string(PTDOE_SOURCE_DIR) + "/plans/spreading_l27.yaml");
  std::ifstream table(std::string(PTDOE_SHARED_DIR) + "/reference/spreading_l27_table6.csv");
  ASSERT_TRUE(table) << "reference table missing";
  std::string line;
  std::getline(table, line);
  EXPECT_EQ(line.rfind("trial,u_tr,f_vib,A_vib,theta_rel,", 0), 0u);
  const auto trials = plan.trials();
  int rows = 0;
  while (std::getline(table, line)) {
    std::stringstream cells(line);
    std::string cell;
    std::vector<double> values;
    while (std::getline(cells, cell, ',')) values.push_back(std::stod(cell));
    const int trial = static_cast<int>(values[0]);
    ASSERT_LE(trial, 27);
    for (int f = 0; f < 4; ++f) {
      // Exact: the plan holds the very decimal values the table prints.
      EXPECT_EQ(trials[static_cast<std::size_t>(trial - 1)].values[static_cast<std::size_t>(f)], values[static_cast<std::size_t>(f + 1)])
          << "trial " << trial << " factor " << plan.factors[static_cast<std::size_t>(f)].name;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 27);
}

// Every independent mistake of a plan in one report, each at its line: the structure (unknown
// keys at the top, in a factor and in the scene), the array, the factors (name, duplicate level,
// unit), the interactions, the responses (name, goal) and the analysis (terms, pool). Before,
// this plan needed six rounds of fixing and re-running.
TEST(Plan, EveryIndependentErrorIsReportedAtOnce) {
  const std::string text = R"(name: multi
simulator: compaction.janssen
aray: L9
array: L10
factors:
  - {name: wall_frictoin, levels: [0.05, 0.10, 0.15]}
  - {name: internal_friction, levels: [0.25, 0.35, 0.35]}
  - {name: height, unit: kg, levels: [5, 10, 20]}
  - {name: diameter, unit: mm, levels: [10, 20, 30], colum: 3}
interactions: [[height, diametr]]
responses:
  - {name: bottom_fractoin, goal: larger}
  - {name: friction_loss_fraction, goal: best}
scene:
  applied_presure: 38.7 MPa
analysis:
  terms: [height, heigth*diameter]
  pool: [internal_fricton]
)";
  std::string what;
  try {
    parse_plan(text, "multi.yaml");
    FAIL() << "accepted";
  } catch (const sim::ValidationError& error) {
    what = error.what();
  }
  const std::vector<std::string> expected = {
      "multi.yaml:3:1: aray: unknown key 'aray' (did you mean 'array'?)",
      "multi.yaml:4:8: array: unknown array 'L10'",
      "multi.yaml:6:12: factors[0].name: 'wall_frictoin' is not a numeric parameter",
      "multi.yaml:7:52: factors[1].levels[2]: duplicate level 0.35",
      "multi.yaml:8:26: factors[2].unit: 'kg' is a mass unit",
      "multi.yaml:9:54: factors[3].colum: unknown key 'colum'",
      "multi.yaml:10:25: interactions[0][1]: 'diametr' is not a factor of this plan (did you mean 'diameter'?)",
      "multi.yaml:12:12: responses[0].name: compaction.janssen has no response 'bottom_fractoin'",
      "multi.yaml:13:42: responses[1].goal: 'best' is not one of",
      "multi.yaml:15:3: scene.applied_presure: unknown key 'applied_presure'",
      "multi.yaml:17:19: analysis.terms[1]: 'heigth' in term 'heigth*diameter' is not a factor",
      "multi.yaml:18:10: analysis.pool[0]: 'internal_fricton' is not a factor"};
  std::size_t previous = 0;
  for (const auto& line : expected) {
    const auto at = what.find(line);
    EXPECT_NE(at, std::string::npos) << line << "\n---\n" << what;
    if (at != std::string::npos) {
      EXPECT_GE(at, previous) << "not in the file's order: " << line;
      previous = at;
    }
  }
  // Nothing but these: a factor with an error is still a name the later sections may use.
  EXPECT_EQ(std::count(what.begin(), what.end(), '\n') + 1, static_cast<long>(expected.size())) << what;
}

TEST(Plan, AFactorlessPlanIsRefused) {
  const auto e = first_error("simulator: compaction.janssen\nfactors: []\n");
  EXPECT_EQ(e.path, "factors");
  EXPECT_NE(e.message.find("at least one factor"), std::string::npos) << e.message;
}

// A huge levels list is refused by its length, before any check that would visit every level
// (the duplicate check compared each level with all before it: minutes for a million).
TEST(Plan, AHugeLevelsListIsRefusedByItsLength) {
  std::string levels;
  for (int i = 0; i < 200000; ++i) levels += (i ? ", " : "") + std::to_string(1 + i);
  const auto e = first_error("simulator: compaction.janssen\nfactors:\n  - {name: height, unit: mm, levels: [" + levels + "]}\n");
  EXPECT_EQ(e.path, "factors[0].levels");
  EXPECT_NE(e.message.find("200000 levels; a factor has at most 100"), std::string::npos) << e.message;
  EXPECT_EQ(e.mark.line, 3);
}

// Text that is not UTF-8 is refused where it is (a Latin-1 name once ran, then broke the JSON
// writer); names and units are one line without control characters.
TEST(Plan, TextMustBeUtf8AndNamesOneLine) {
  auto e = first_error("name: caf\xE9\n" + kJanssen);
  EXPECT_EQ(e.mark.line, 1);
  EXPECT_EQ(e.mark.column, 10);
  EXPECT_NE(e.message.find("byte 0xE9 is not UTF-8"), std::string::npos) << e.message;
  e = first_error(kJanssen + "responses:\n  - {name: \"two\\nlines\", expr: height}\n");
  EXPECT_EQ(e.path, "responses[0].name");
  EXPECT_NE(e.message.find("control character 0x0A"), std::string::npos) << e.message;
  e = first_error(kJanssen + "responses:\n  - {name: h2, unit: \"a\\tb\", expr: height}\n");
  EXPECT_EQ(e.path, "responses[0].unit");
  e = first_error("name: \"a\\rb\"\n" + kJanssen);
  EXPECT_EQ(e.path, "name");
  EXPECT_EQ(e.mark.line, 1);
  // A description may span lines; non-ASCII UTF-8 is welcome anywhere.
  const Plan plan = parse_plan("description: \"first\\nsecond\"\nname: µm² étude 漢字\n" + kJanssen, "ok.yaml");
  EXPECT_EQ(plan.name, "µm² étude 漢字");
}

// A level whose products would overflow the regression in double precision is refused.
TEST(Plan, LevelsBeyondWhatTheAnalysisHoldsAreRefused) {
  const auto e = first_error(replace(kJanssen, "levels: [5, 10, 20]", "levels: [1e-200, 10, 20]"));
  EXPECT_EQ(e.path, "factors[1].levels[0]");
  EXPECT_NE(e.message.find("beyond what the analysis can hold"), std::string::npos) << e.message;
}

// --fidelity for an engine that has no presets is a mistake to report, not to ignore.
TEST(Plan, FidelityForAnEngineWithoutPresetsIsRefused) {
  try {
    parse_plan(kJanssen, "j.yaml", "bogus");
    FAIL() << "accepted";
  } catch (const sim::ValidationError& error) {
    EXPECT_NE(std::string(error.what()).find("--fidelity: 'bogus': compaction.janssen has no fidelity presets"), std::string::npos)
        << error.what();
  }
}

// Found by the plan fuzzer: a key that is not a plain name (here an anchor on an empty key) threw
// yaml-cpp's "bad conversion" past the checks, unlocated.
TEST(Plan, AKeyThatIsNotANameIsALocatedError) {
  const auto e = first_error(replace(kJanssen, "  - name: height\n", "  - {name: height,&levels: [5, 10]}\n  - name: height\n"));
  EXPECT_NE(e.message.find("a key must be a plain name"), std::string::npos) << e.message;
  EXPECT_EQ(e.mark.line, 6);
  EXPECT_EQ(first_error("? [a, b]\n: c\nsimulator: compaction.janssen\n").message, "a key must be a plain name, got a list");
}

}  // namespace
}  // namespace ptdoe::doe
