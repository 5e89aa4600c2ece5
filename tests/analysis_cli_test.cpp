// End-to-end tests of doe analyze, doe report and doe confirm: the paper's Table 6 through the
// real executable, the report rendered by headless Chromium, confirmation runs on a real engine.

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "temp_dir.hpp"
#include <nlohmann/json.hpp>

#include "ptdoe/janssen/janssen.hpp"

namespace {
namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string output;
};

Result run(const std::string& command) {
  Result result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) result.output += buffer;
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

Result doe(const std::string& arguments) { return run(std::string(PTDOE_DOE_EXE) + " " + arguments); }

// The value as the confirm table prints it (5 significant digits).
std::string fmt_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.5g", v);
  return buffer;
}

const std::string kTable6 = std::string(PTDOE_SHARED_DIR) + "/reference/spreading_l27_table6.csv";
const std::string kSpreading = std::string(PTDOE_SOURCE_DIR) + "/plans/spreading_l27.yaml";

class Analysis : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::string read(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  const ptdoe::testing::TempDir temp_{"ptdoe_analysis"};
  const fs::path dir_ = temp_.path();
};

double term(const nlohmann::json& response, const std::string& name, const char* key) {
  for (const auto& t : response["regression"]["terms"]) {
    if (t["name"] == name) return t[key].get<double>();
  }
  throw std::out_of_range(name);
}

// The paper's appendix A (contributions), equations 35-36 and Tables 8-10 from its own Table 6.
// Printed figures carry 2-4 significant digits; each tolerance is half a unit of the last digit.
TEST_F(Analysis, Table6ReproducesThePaper) {
  const std::string json_path = (dir_ / "out.json").string();
  const Result r = doe("analyze --csv " + kTable6 + " --plan " + kSpreading + " --json " + json_path);
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(read(json_path));
  const auto& res = j["responses"];
  EXPECT_NEAR(term(res["absLTD"], "u_tr", "contribution_pct"), 87.49, 0.005);
  EXPECT_NEAR(term(res["absLTD"], "A_vib", "contribution_pct"), 5.70, 0.005);
  EXPECT_NEAR(term(res["absLTD"], "f_vib", "contribution_pct"), 0.36, 0.005);
  EXPECT_NEAR(term(res["SCR"], "u_tr", "contribution_pct"), 78.44, 0.005);
  EXPECT_NEAR(term(res["SCR"], "theta_rel", "contribution_pct"), 1.60, 0.005);
  EXPECT_NEAR(term(res["Sq"], "u_tr", "contribution_pct"), 65.79, 0.005);
  EXPECT_NEAR(term(res["Sq"], "theta_rel", "contribution_pct"), 5.61, 0.005);
  EXPECT_NEAR(term(res["Sq"], "u_tr*A_vib", "contribution_pct"), 6.37, 0.005);
  EXPECT_NEAR(res["absLTD"]["regression"]["error"]["contribution_pct"].get<double>(), 5.32, 0.005);
  EXPECT_NEAR(term(res["absSsk"], "f_vib", "contribution_pct"), 4.79, 0.005);
  EXPECT_NEAR(term(res["Sku"], "A_vib", "contribution_pct"), 6.16, 0.005);
  EXPECT_NEAR(term(res["Sku"], "A_vib*theta_rel", "contribution_pct"), 2.74, 0.005);

  const std::vector<std::pair<std::string, double>> eq35 = {
      {"(Intercept)", 0.587}, {"u_tr", -0.90}, {"f_vib", 0.000295}, {"A_vib", 0.1455}, {"theta_rel", 0.0112},
      {"u_tr*f_vib", -0.00318}, {"u_tr*A_vib", -1.222}, {"A_vib*theta_rel", -0.00901}};
  const std::vector<std::pair<std::string, double>> eq36 = {
      {"(Intercept)", 3.498}, {"u_tr", -9.95}, {"f_vib", 0.000656}, {"A_vib", 0.4665}, {"theta_rel", 0.0582},
      {"u_tr*f_vib", -0.00613}, {"u_tr*A_vib", -3.07}, {"A_vib*theta_rel", -0.0273}};
  for (const auto& [name, printed] : eq35) {
    EXPECT_NEAR(res["absSsk"]["regression"]["coefficients"][name].get<double>(), printed, 0.006 * std::abs(printed)) << name;
  }
  for (const auto& [name, printed] : eq36) {
    EXPECT_NEAR(res["Sku"]["regression"]["coefficients"][name].get<double>(), printed, 0.006 * std::abs(printed)) << name;
  }
  // Section 4: the regressions at the optimum (0.01 m/s, 2000 Hz, 5 um, 0 deg) give
  // |Ssk| = 1.771 and Sku = 6.766.
  auto at_optimum = [&](const nlohmann::json& c) {
    const double u = 0.01, f = 2000, a = 5, t = 0;
    return c["(Intercept)"].get<double>() + c["u_tr"].get<double>() * u + c["f_vib"].get<double>() * f +
           c["A_vib"].get<double>() * a + c["theta_rel"].get<double>() * t + c["u_tr*f_vib"].get<double>() * u * f +
           c["u_tr*A_vib"].get<double>() * u * a + c["A_vib*theta_rel"].get<double>() * a * t;
  };
  EXPECT_NEAR(at_optimum(res["absSsk"]["regression"]["coefficients"]), 1.771, 0.0005);
  EXPECT_NEAR(at_optimum(res["Sku"]["regression"]["coefficients"]), 6.766, 0.0005);

  // Table 8: optimum levels and regression predictions.
  const auto& ltd = res["absLTD"]["optimum"];
  EXPECT_EQ(ltd["values"]["u_tr"], 0.01);
  EXPECT_EQ(ltd["values"]["f_vib"], 2000);
  EXPECT_EQ(ltd["values"]["A_vib"], 5);
  EXPECT_EQ(ltd["values"]["theta_rel"], 10);
  EXPECT_NEAR(ltd["predicted_regression"].get<double>(), 20.8, 0.05);
  EXPECT_EQ(res["SCR"]["optimum"]["values"]["theta_rel"], 0);
  EXPECT_NEAR(res["SCR"]["optimum"]["predicted_regression"].get<double>(), 99.54, 0.005);
  EXPECT_NEAR(res["Sq"]["optimum"]["predicted_regression"].get<double>(), 15.8, 0.05);

  // Section 4: the weighted-mean fit against Ssk.
  const auto& wm = j["weighted_mean"]["Ssk"];
  EXPECT_EQ(wm["weights"]["absLTD"], 0.35);
  EXPECT_EQ(wm["weights"]["100 - SCR"], 0.05);
  EXPECT_EQ(wm["weights"]["Sq"], 0.60);
  EXPECT_NEAR(wm["slope"].get<double>(), 0.6449, 5e-5);
  EXPECT_NEAR(wm["intercept"].get<double>(), 0.9549, 5e-5);
  EXPECT_NEAR(wm["r2"].get<double>(), 0.8869, 5e-5);
  // The multi-response optimum of the paper's conclusion.
  EXPECT_EQ(wm["optimum"]["values"]["theta_rel"], 0);
  EXPECT_EQ(wm["optimum"]["values"]["A_vib"], 5);
  EXPECT_TRUE(j["weighted_mean"].contains("Sku"));
  EXPECT_EQ(read(json_path).find("NaN"), std::string::npos);
}

TEST_F(Analysis, ReportRendersInChromiumWithEveryPlot) {
  const fs::path out = dir_ / "report";
  const Result r = doe("report --csv " + kTable6 + " --plan " + kSpreading + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::smatch match;
  ASSERT_TRUE(std::regex_search(r.output, match, std::regex("\\((\\d+) plots\\)"))) << r.output;
  const int plots = std::stoi(match[1]);
  // Per response: main effects (means), residuals, contributions, three interactions; S/N for
  // the five with goals; and the two weighted-mean fits.
  EXPECT_EQ(plots, 9 * 6 + 5 + 2);
  const std::string md = read(out / "report.md");
  EXPECT_NE(md.find("## Optimum levels"), std::string::npos);
  EXPECT_NE(md.find("87.49%"), std::string::npos);
  EXPECT_EQ(md.find("nan"), std::string::npos);
  // Headless Chromium loads the page and reports the DOM it built: every plot is an inline SVG.
  const std::string chromium =
      "chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking "
      "--disable-component-update --disable-sync --user-data-dir=" + (dir_ / "profile").string() + " --dump-dom file://" +
      fs::absolute(out / "report.html").string();
  const Result dom = run("timeout 120 " + chromium + " 2>/dev/null");
  ASSERT_EQ(dom.status, 0) << "chromium failed (scripts/dependencies.sh installs it)";
  int figures = 0, svgs = 0;
  for (std::size_t at = dom.output.find("<figure class=\"plot\">"); at != std::string::npos; at = dom.output.find("<figure class=\"plot\">", at + 1)) ++figures;
  for (std::size_t at = dom.output.find("<svg"); at != std::string::npos; at = dom.output.find("<svg", at + 1)) ++svgs;
  EXPECT_EQ(figures, plots);
  EXPECT_EQ(svgs, plots);
  EXPECT_NE(dom.output.find("Optimum-parameter report: spreading_l27"), std::string::npos);
}

TEST_F(Analysis, BadTablesGiveClearErrors) {
  std::string table = read(kTable6);
  auto bad = [&](const std::string& from, const std::string& to) {
    std::string t = table;
    t.replace(t.find(from), from.size(), to);
    return write("bad.csv", t);
  };
  Result r = doe("analyze --csv " + bad("-21.5,21.5,99.3", "-21.5,21.5,high") + " --plan " + kSpreading);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("bad.csv:10: column SCR: 'high' is not a number"), std::string::npos) << r.output;
  r = doe("analyze --csv " + bad("9,0.01,2000,5.0,5", "9,0.02,2000,5.0,5") + " --plan " + kSpreading);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("0.02 is not a level of u_tr"), std::string::npos) << r.output;
  r = doe("analyze --csv " + bad("trial,u_tr", "trial,speed") + " --plan " + kSpreading);
  EXPECT_NE(r.output.find("no column 'u_tr'"), std::string::npos) << r.output;
  r = doe("analyze --csv " + kTable6);
  EXPECT_EQ(r.status, 2);  // a mistake on the command line
  EXPECT_NE(r.output.find("--plan"), std::string::npos);
  // A missing value is a warning: that response is left out, the others are analysed.
  r = doe("analyze --csv " + bad("-21.5,21.5,99.3,16.4", "-21.5,21.5,99.3,") + " --plan " + kSpreading);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("Sq has no value for trial(s) 9: not analysed"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("nan"), std::string::npos);
}

TEST_F(Analysis, ConstantResponseIsOnlyAWarning) {
  std::stringstream in(read(kTable6));
  std::string line, out;
  std::getline(in, line);
  out = line + "\n";
  while (std::getline(in, line)) {
    // PD_tr (column 10) set to 67.0 everywhere.
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    cells[9] = "67.0";
    for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
    out += "\n";
  }
  const std::string json = (dir_ / "c.json").string();
  const Result r = doe("analyze --csv " + write("constant.csv", out) + " --plan " + kSpreading + " --json " + json);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("PD_tr is constant (67) over all trials: nothing to analyse"), std::string::npos) << r.output;
  const std::string text = read(json);
  const auto nan_at = text.find("NaN");
  EXPECT_EQ(nan_at, std::string::npos) << text.substr(nan_at == std::string::npos ? 0 : nan_at - std::min<std::size_t>(nan_at, 300), 400);
}

TEST_F(Analysis, PlanChecksAnalysisSettings) {
  const std::string base = "simulator: compaction.janssen\narray: L9\nfactors:\n  - {name: wall_friction, levels: [0.05, 0.1, 0.15]}\n"
                           "  - {name: height, unit: mm, levels: [5, 10, 20]}\nresponses:\n  - {name: bottom_fraction, goal: larger}\n";
  Result r = doe("plan " + write("a.yaml", base + "  - {name: loss, expr: 1 - bottom_fractoin}\n"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("a.yaml:8:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'bottom_fractoin' in '1 - bottom_fractoin'"), std::string::npos) << r.output;
  r = doe("plan " + write("b.yaml", base + "analysis:\n  terms: [wall_friction, wall_friction*diameter]\n"));
  EXPECT_NE(r.output.find("'diameter' in term 'wall_friction*diameter' is not a factor"), std::string::npos) << r.output;
  r = doe("plan " + write("c.yaml", base + "analysis:\n  weighted_mean: {criteria: [bottom_fraction], against: [Ssk]}\n"));
  EXPECT_NE(r.output.find("'Ssk' is not a response of this plan"), std::string::npos) << r.output;
  r = doe("plan " + write("d.yaml", base + "analysis:\n  confirm:\n    - {name: corner, wall_friction: 0.3, height: 5}\n"));
  EXPECT_NE(r.output.find("wall_friction = 0.3"), std::string::npos) << r.output;
  r = doe("plan " + write("e.yaml", base + "  - {name: loss, expr: \"1 - bottom_fraction\", goal: smaller}\n"));
  EXPECT_EQ(r.status, 0) << r.output;
}

// doe confirm runs the engine at the predicted optimum; the stored run is the engine's closed form.
TEST_F(Analysis, ConfirmRunsTheEngineAtTheOptimum) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(doe("run " + std::string(PTDOE_SOURCE_DIR) + "/plans/compaction_janssen_l9.yaml -o " + out.string() + " -q").status, 0);
  const Result c = doe("confirm " + out.string());
  ASSERT_EQ(c.status, 0) << c.output;
  EXPECT_NE(c.output.find("optimum for bottom_fraction"), std::string::npos) << c.output;
  // The optimum of the L9: wall friction 0.05, internal friction 0.45, H = 5 mm, D = 30 mm.
  const double beta = ptdoe::janssen::unckel_stress_ratio(0.05, 0.45);
  const double expected = std::exp(-4.0 * 0.05 * beta * 5.0 / 30.0);
  EXPECT_NE(c.output.find(fmt_number(expected)), std::string::npos) << c.output << " expected " << expected;
  const Result report = doe("report " + out.string() + " -o " + (dir_ / "report").string());
  ASSERT_EQ(report.status, 0) << report.output;
  EXPECT_NE(read(dir_ / "report" / "report.md").find("## Confirmation runs"), std::string::npos);
}

}  // namespace

namespace {

// `doe calibrate` finds the wall friction at which Janssen/Unckel passes 80 % of the load to the
// bottom of a compact with H/D = 0.5; the closed form checks the answer: exp(-4 mu beta(mu) H/D)
// = 0.8 to 1e-6 (the bracket is narrowed to 1e-8).
TEST_F(Analysis, CalibrateFindsTheParameterThatMeetsTheTarget) {
  const std::string scene = write("janssen.yaml",
                                  "simulator: compaction.janssen\nscene:\n  height: 10 mm\n  diameter: 20 mm\n"
                                  "  internal_friction: 0.45\n");
  const std::string json_path = (dir_ / "calibration.json").string();
  const Result r = doe("calibrate " + scene + " --parameter wall_friction --response bottom_fraction --target 0.8 "
                       "--low 0 --high 0.3 --tolerance 1e-8 --json " + json_path);
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json result = nlohmann::json::parse(read(json_path));
  const double mu = result["value"].get<double>();
  const double beta = ptdoe::janssen::unckel_stress_ratio(mu, 0.45);
  EXPECT_NEAR(std::exp(-4.0 * mu * beta * 0.5), 0.8, 1e-6);
  EXPECT_LE(result["runs"].size(), 20u);

  // A target outside the bracket, a parameter or response that does not exist: clear errors.
  Result bad = doe("calibrate " + scene + " --parameter wall_friction --response bottom_fraction --target 0.5 --low 0 --high 0.1");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.output.find("not bracketed"), std::string::npos) << bad.output;
  bad = doe("calibrate " + scene + " --parameter wall_frction --response bottom_fraction --target 0.8 --low 0 --high 0.3");
  EXPECT_EQ(bad.status, 2);  // a mistake on the command line
  EXPECT_NE(bad.output.find("did you mean 'wall_friction'"), std::string::npos) << bad.output;
  bad = doe("calibrate " + scene + " --parameter height --response bottom_fraction --target 0.8 --low 5kg --high 20mm");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("--low '5kg'"), std::string::npos) << bad.output;
}

// The seeds of a calibration point run side by side (--jobs) give the same runs and the same answer
// as one after another: each seed's engine is its own and the mean is summed in seed order, so
// the JSON must match exactly (compaction.mc with few walks, whose responses vary with the seed).
TEST_F(Analysis, CalibrationSeedsRunSideBySideGiveTheSameAnswer) {
  const std::string scene = write("mc.yaml",
                                  "simulator: compaction.mc\nseed: 7\nscene:\n  height: 5 mm\n  walks: 1000\n  particle_pool: 20000\n");
  auto calibrate = [&](int jobs) {
    const std::string json_path = (dir_ / ("jobs" + std::to_string(jobs) + ".json")).string();
    const Result r = doe("calibrate " + scene + " --parameter wall_friction --response bottom_fraction --target 0.6 "
                         "--low 0.05 --high 0.6 --seeds 3 --max-runs 4 --jobs " + std::to_string(jobs) + " --json " + json_path);
    EXPECT_EQ(r.status, 0) << r.output;
    return nlohmann::json::parse(read(json_path));
  };
  const nlohmann::json one = calibrate(1), three = calibrate(3);
  ASSERT_EQ(one["runs"].size(), three["runs"].size());
  EXPECT_GE(one["runs"].size(), 3u);
  for (std::size_t k = 0; k < one["runs"].size(); ++k) {
    EXPECT_EQ(one["runs"][k]["response"].get<double>(), three["runs"][k]["response"].get<double>()) << "point " << k;
    EXPECT_EQ(one["runs"][k]["spread"].get<double>(), three["runs"][k]["spread"].get<double>()) << "point " << k;
    EXPECT_GT(one["runs"][k]["spread"].get<double>(), 0.0) << "the seeds must differ for the test to mean anything";
  }
  EXPECT_EQ(one["value"].get<double>(), three["value"].get<double>());
}

}  // namespace
