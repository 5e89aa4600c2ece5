// End-to-end tests of doe analyze, doe report and doe confirm: the paper's Table 6 through the
// real executable, the report rendered by headless Chromium, confirmation runs on a real engine.

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#include <boost/math/distributions/fisher_f.hpp>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "temp_dir.hpp"
#include "text_file.hpp"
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
  std::string read(const fs::path& path) { return ptdoe::testing::read_text(path); }
  // `doe sim` of a lattice.shear scene whose keys under `scene:` are `body`, its JSON as NAME.json:
  // the run, and the JSON it wrote (null where it failed).
  struct SimRun {
    Result result;
    nlohmann::json json;
  };
  SimRun lattice_sim(const std::string& name, const std::string& body) {
    const std::string scene = write(name + ".yaml", "simulator: lattice.shear\nscene:\n" + body);
    const std::string json = (dir_ / (name + ".json")).string();
    SimRun run{doe("sim " + scene + " --json " + json), nullptr};
    if (run.result.status == 0) run.json = nlohmann::json::parse(read(json));
    return run;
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
  // The summary comes first and names the blade speed with the paper's shares (its appendix A:
  // 87.5 % of |LTD|, 78.4 % of SCR, 65.8 % of Sq), to the whole percent it prints.
  const std::size_t summary = md.find("## Summary");
  ASSERT_NE(summary, std::string::npos);
  EXPECT_LT(summary, md.find("## Design and results"));
  const std::string first_screen = md.substr(summary, md.find("## Design and results") - summary);
  for (const char* share : {"u\\_tr 87 %", "u\\_tr 78 %", "u\\_tr 66 %"}) EXPECT_NE(first_screen.find(share), std::string::npos) << share << "\n" << first_screen;
  // Each share with its bootstrap interval (R's resampling gives |LTD|'s u_tr 79.7-91.6 %: the golden).
  EXPECT_NE(first_screen.find("u\\_tr 87 % (95 % interval 80-92 %"), std::string::npos) << first_screen;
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
// The Taguchi side of the analysis on the whole L27 (not a toy L9): the response tables of means
// and of S/N ratios per level, and the categorical ANOVA of means and of S/N with the plan's three
// interactions, against R (stats/tests/golden/make_taguchi_golden.R: aov's sequential SS with the
// factors as R factors); and the weighted-mean fits against Ssk and Sku against a grid search in
// R. Both sides compute in doubles from the same 27 rows: 1e-9 relative.
TEST_F(Analysis, Table6TaguchiTablesAndWeightedMeansMatchR) {
  const std::string json_path = (dir_ / "out.json").string();
  const Result r = doe("analyze --csv " + kTable6 + " --plan " + kSpreading + " --json " + json_path);
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(read(json_path));
  std::ifstream golden(std::string(PTDOE_SOURCE_DIR) + "/stats/tests/golden/taguchi.csv");
  ASSERT_TRUE(golden) << "taguchi.csv";
  std::string line;
  std::getline(golden, line);  // header: response,kind,source,level,value
  auto near = [](double actual, double expected) { return std::abs(actual - expected) <= 1e-9 * std::max(1.0, std::abs(expected)); };
  int checked = 0;
  while (std::getline(golden, line)) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) f.push_back(cell);
    if (f.size() == 4) f.push_back("");
    ASSERT_EQ(f.size(), 5u) << line;
    const std::string &response = f[0], &kind = f[1], &source = f[2];
    const int level = std::stoi(f[3]);
    const double expected = std::stod(f[4]);
    double actual = std::nan("");
    if (kind == "mean" || kind == "sn") {
      const auto& t = j["responses"][response]["taguchi"][kind == "mean" ? "means" : "sn"][source];
      actual = t["values"][static_cast<std::size_t>(level - 1)].get<double>();
    } else if (kind == "anova_means_ss" || kind == "anova_sn_ss") {
      for (const auto& row : j["responses"][response]["taguchi"][kind == "anova_means_ss" ? "anova_means" : "anova_sn"]) {
        if (row["source"] == source) {
          EXPECT_EQ(row["dof"].get<int>(), level) << line;  // the golden's level column holds the DF
          actual = row["ss"].get<double>();
        }
      }
    } else if (kind == "additive_ci_half") {
      // Taguchi's interval of the additive prediction at the optimum (all four factors predict).
      const auto& i = j["responses"][response]["optimum"]["additive_interval_95"];
      actual = 0.5 * (i[1].get<double>() - i[0].get<double>());
      EXPECT_NEAR(0.5 * (i[1].get<double>() + i[0].get<double>()), j["responses"][response]["optimum"]["predicted_additive"].get<double>(), 1e-9);
    } else if (kind == "wm_weight") {
      actual = j["weighted_mean"][response]["weights"][source].get<double>();
    } else if (kind == "wm_slope" || kind == "wm_intercept" || kind == "wm_r2") {
      actual = j["weighted_mean"][response][kind.substr(3)].get<double>();
    } else {
      FAIL() << "unknown kind in " << line;
    }
    EXPECT_TRUE(near(actual, expected)) << line << ": got " << actual;
    ++checked;
  }
  EXPECT_EQ(checked, 135);  // 3 responses x (24 level means + 16 ANOVA rows + the additive interval) + 2 fits x 6
  // Ranks follow the deltas of the S/N table (R's level means give u_tr, A_vib, f_vib, theta_rel
  // for |LTD|).
  const auto& sn = j["responses"]["absLTD"]["taguchi"]["sn"];
  EXPECT_EQ(sn["u_tr"]["rank"], 1);
  EXPECT_EQ(sn["A_vib"]["rank"], 2);
  EXPECT_EQ(sn["f_vib"]["rank"], 3);
  EXPECT_EQ(sn["theta_rel"]["rank"], 4);
}

// The half-unit of the last digit a printed number carries ("87.49%" 0.005, "8.56e-08" 5e-11,
// "1138.48" 0.005): how far the report may round the value it was given.
double printed_tolerance(std::string text) {
  if (!text.empty() && text.back() == '%') text.pop_back();
  const auto e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  const int exponent = e == std::string::npos ? 0 : std::stoi(text.substr(e + 1));
  const auto dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  return 0.5 * std::pow(10.0, exponent - decimals) * (1.0 + 1e-9);
}

std::string unescape_markdown(std::string text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\' && i + 1 < text.size()) ++i;
    out += text[i];
  }
  return out;
}

// The cells of the first Markdown table after `heading` inside the section that starts at
// `section` (a line that begins with it), header row first, separator row left out; cells
// unescaped.
std::vector<std::vector<std::string>> markdown_table(const std::string& md, const std::string& section, const std::string& heading) {
  std::size_t at = md.find("\n" + section);
  if (at == std::string::npos) throw std::out_of_range("no section " + section);
  const std::size_t end = md.find("\n## ", at + 1);
  at = md.find("\n" + heading, at);
  if (at == std::string::npos || at > end) throw std::out_of_range("no " + heading + " in " + section);
  std::vector<std::vector<std::string>> rows;
  std::stringstream lines(md.substr(at + 1, end == std::string::npos ? std::string::npos : end - at - 1));
  std::string line;
  std::getline(lines, line);  // the heading
  while (std::getline(lines, line)) {
    if (line.rfind("|", 0) != 0) {
      if (rows.empty()) continue;  // text between the heading and its table
      break;
    }
    if (line.rfind("| :---", 0) == 0) continue;
    std::vector<std::string> cells;
    std::size_t from = 1;
    for (std::size_t k = 1; k < line.size(); ++k) {
      if (line[k] == '|' && line[k - 1] != '\\') {
        std::string cell = line.substr(from, k - from);
        cell.erase(0, cell.find_first_not_of(' '));
        cell.erase(cell.find_last_not_of(' ') + 1);
        cells.push_back(unescape_markdown(cell));
        from = k + 1;
      }
    }
    rows.push_back(cells);
  }
  return rows;
}

#define EXPECT_PRINTED(cell, value) \
  EXPECT_NEAR(std::stod(cell), (value), printed_tolerance(cell)) << "printed " << (cell)

// The report prints the analysis it was given: every number of the optimum table, of each goal
// response's regression ANOVA, response tables and categorical ANOVA equals the analysis JSON of
// the same table and plan to the digits printed (half a unit of the last one), and the design
// table holds the CSV's rows. A report that printed the adjusted SS as sequential, a row or a
// level shifted, or a stale number fails.
TEST_F(Analysis, ReportPrintsTheNumbersOfTheAnalysis) {
  const std::string json_path = (dir_ / "out.json").string();
  ASSERT_EQ(doe("analyze --csv " + kTable6 + " --plan " + kSpreading + " --json " + json_path).status, 0);
  const Result made = doe("report --csv " + kTable6 + " --plan " + kSpreading + " -o " + (dir_ / "report").string());
  ASSERT_EQ(made.status, 0) << made.output;
  const nlohmann::json j = nlohmann::json::parse(read(json_path));
  const std::string md = read(dir_ / "report" / "report.md");
  const std::vector<std::string> factors = {"u_tr", "f_vib", "A_vib", "theta_rel"};

  // The design: the CSV's 27 rows, with the plan's derived |LTD| and |Ssk|.
  const auto design = markdown_table(md, "## Design and results", "## Design and results");
  ASSERT_EQ(design.size(), 28u);
  std::ifstream csv(kTable6);
  std::string line;
  std::getline(csv, line);  // trial,u_tr,f_vib,A_vib,theta_rel,LTD,absLTD,SCR,Sq,PD_tr,Sa,Ssk,Sku
  for (std::size_t trial = 1; trial <= 27; ++trial) {
    ASSERT_TRUE(std::getline(csv, line));
    std::vector<double> v;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 13u);
    const std::vector<double> expected = {v[0], v[1], v[2], v[3], v[4], v[5], std::abs(v[5]), v[7], v[8], v[9], v[10], v[11], std::abs(v[11]), v[12]};
    ASSERT_EQ(design[trial].size(), expected.size());
    for (std::size_t c = 0; c < expected.size(); ++c) EXPECT_PRINTED(design[trial][c], expected[c]) << " trial " << trial;
  }

  int checked = 0;
  for (const auto& row : markdown_table(md, "## Optimum levels", "## Optimum levels")) {
    if (row[0] == "response") continue;
    const std::string name = row[0].substr(0, row[0].find(' '));
    const nlohmann::json* optimum = nullptr;
    if (j["responses"].contains(name)) optimum = &j["responses"][name]["optimum"];
    if (row[0] == "weighted mean (Ssk fit)") optimum = &j["weighted_mean"]["Ssk"]["optimum"];
    if (row[0] == "weighted mean (Sku fit)") optimum = &j["weighted_mean"]["Sku"]["optimum"];
    ASSERT_NE(optimum, nullptr) << row[0];
    for (std::size_t f = 0; f < factors.size(); ++f) EXPECT_PRINTED(row[3 + f], (*optimum)["values"][factors[f]].get<double>());
    EXPECT_PRINTED(row[7], (*optimum)["predicted_additive"].get<double>());
    if (!(*optimum)["predicted_regression"].is_null()) {
      EXPECT_PRINTED(row[8], (*optimum)["predicted_regression"].get<double>());
    }
    // The 95 % intervals, "low to high", as the analysis computed them (none for a weighted mean).
    for (const auto& [column, key] : {std::pair<std::size_t, const char*>{9, "additive_interval_95"}, {10, "regression_prediction_interval_95"}}) {
      if (!optimum->contains(key) || (*optimum)[key].is_null()) {
        EXPECT_EQ(row[column], "") << row[0];
        continue;
      }
      const auto to = row[column].find(" to ");
      ASSERT_NE(to, std::string::npos) << row[column];
      EXPECT_PRINTED(row[column].substr(0, to), (*optimum)[key][0].get<double>());
      EXPECT_PRINTED(row[column].substr(to + 4), (*optimum)[key][1].get<double>());
    }
    ++checked;
  }
  EXPECT_EQ(checked, 7);

  for (const std::string name : {"absLTD", "SCR", "Sq", "PD_tr", "Sa"}) {
    SCOPED_TRACE(name);
    const auto& res = j["responses"][name];
    const std::string section = "## " + std::regex_replace(std::string(name), std::regex("_"), "\\_") + " ";
    // Regression ANOVA: Source | DF | Seq SS | Contribution | Adj SS | Adj MS | F | P | its 95 % interval.
    const auto anova = markdown_table(md, section, "### Regression ANOVA");
    ASSERT_EQ(anova.size(), 1u + 1u + res["regression"]["terms"].size() + 2u);
    for (const auto& row : anova) {
      const auto& reg = res["regression"];
      if (row[0] == "Source") continue;
      if (row[0] == "Regression" || row[0] == "Error") {
        const auto& part = reg[row[0] == "Regression" ? "regression" : "error"];
        EXPECT_EQ(std::stoi(row[1]), part["dof"].get<int>());
        EXPECT_PRINTED(row[2], part["ss"].get<double>());
        EXPECT_PRINTED(row[3], part["contribution_pct"].get<double>());
        EXPECT_PRINTED(row[5], part["ms"].get<double>());
      } else if (row[0] == "Total") {
        EXPECT_PRINTED(row[2], reg["total"]["ss"].get<double>());
      } else {
        EXPECT_EQ(std::stoi(row[1]), term(res, row[0], "dof"));
        EXPECT_PRINTED(row[2], term(res, row[0], "seq_ss"));
        EXPECT_PRINTED(row[3], term(res, row[0], "contribution_pct"));
        EXPECT_PRINTED(row[4], term(res, row[0], "adj_ss"));
        EXPECT_PRINTED(row[5], term(res, row[0], "adj_ms"));
        EXPECT_PRINTED(row[6], term(res, row[0], "f"));
        EXPECT_PRINTED(row[7], term(res, row[0], "p"));
        // The share's 95 % bootstrap interval, "low to high%".
        const nlohmann::json* ci = nullptr;
        for (const auto& t : reg["terms"]) {
          if (t["name"] == row[0]) ci = &t["contribution_ci_95"];
        }
        ASSERT_NE(ci, nullptr);
        ASSERT_FALSE(ci->is_null()) << row[0];
        const auto to = row[8].find(" to ");
        ASSERT_NE(to, std::string::npos) << row[8];
        EXPECT_PRINTED(row[8].substr(0, to), (*ci)[0].get<double>());
        EXPECT_PRINTED(row[8].substr(to + 4, row[8].size() - to - 5), (*ci)[1].get<double>());
      }
    }
    // Response tables: Level | factors..., rows 1-3, Delta, Rank.
    for (const auto& [heading, key] : {std::pair{"### Response table for means", "means"}, std::pair{"### Response table for S/N", "sn"}}) {
      const auto table = markdown_table(md, section, heading);
      ASSERT_EQ(table.size(), 6u) << heading;
      for (std::size_t f = 0; f < factors.size(); ++f) {
        ASSERT_EQ(table[0][1 + f], factors[f]);
        const auto& t = res["taguchi"][key][factors[f]];
        for (std::size_t level = 0; level < 3; ++level) EXPECT_PRINTED(table[1 + level][1 + f], t["values"][level].get<double>());
        EXPECT_PRINTED(table[4][1 + f], t["delta"].get<double>());
        EXPECT_EQ(std::stoi(table[5][1 + f]), t["rank"].get<int>()) << heading << " " << factors[f];
      }
    }
    // Categorical ANOVA of means: Source | DF | SS | MS | F | P | Contribution.
    const auto categorical = markdown_table(md, section, "### Analysis of variance for means");
    int rows = 0;
    for (const auto& source : res["taguchi"]["anova_means"]) {
      for (const auto& row : categorical) {
        if (row[0] != source["source"].get<std::string>()) continue;
        ++rows;
        EXPECT_EQ(std::stoi(row[1]), source["dof"].get<int>());
        EXPECT_PRINTED(row[2], source["ss"].get<double>());
        if (row[0] == "Total") continue;
        EXPECT_PRINTED(row[3], source["ms"].get<double>());
        if (row[0] != "Error") {
          EXPECT_PRINTED(row[4], source["f"].get<double>());
          EXPECT_PRINTED(row[5], source["p"].get<double>());
        }
        EXPECT_PRINTED(row[6], source["contribution_pct"].get<double>());
      }
    }
    EXPECT_EQ(rows, static_cast<int>(res["taguchi"]["anova_means"].size()));
    EXPECT_EQ(rows + 1, static_cast<int>(categorical.size()));
  }
}

// The lattice engine's L9 (plans/lattice_l9.yaml) runs, analyses and reports like the others, and
// through the plan its numbers keep their physics: K0 is the single grain cell's closed form,
// (rho / (sqrt 2 + rho))^(1/3), whatever the load, the stiffness and the friction (to the digits
// exported: 1e-9), and more friction delays the first sliding contact (the level means rise).
// The engine's responses are wired to the model's numbers: at the seed's printed bar area the
// first contact reaches mu on the 0.245 % stage, so a shear stopped at 0.24 % has no sliding
// contact and no first_critical_strain, one stopped at 0.245 % has it and at least one of the 112
// grain contacts sliding; the peak ratio at 0.1 % is the seed's 0.2 (within 0.02, the model test's).
// The report's first screen says what the analysis says: for the main job's plan on Table 6, each
// response's summary row names its terms in the order of their shares (the first the largest of
// the regression), each share, bootstrap interval and p-value as the analysis JSON has them (to the
// digits printed), the optimum's levels and prediction with its 95 % interval, R², adjusted R² and
// the error's share; and every warning the analysis raised is on the page. A summary that named
// the wrong factor, rounded a share from another term or dropped a warning fails.
TEST_F(Analysis, ReportSummarySaysWhatTheAnalysisSays) {
  const std::string json_path = (dir_ / "summary.json").string();
  ASSERT_EQ(doe("analyze --csv " + kTable6 + " --plan " + kSpreading + " --json " + json_path).status, 0);
  ASSERT_EQ(doe("report --csv " + kTable6 + " --plan " + kSpreading + " -o " + (dir_ / "summary_report").string()).status, 0);
  const nlohmann::json j = nlohmann::json::parse(read(json_path));
  const std::string md = read(dir_ / "summary_report" / "report.md");
  const auto table = markdown_table(md, "## Summary", "## Summary");
  ASSERT_EQ(table.size(), 1u + j["responses"].size());
  const std::regex term_pattern(R"(([A-Za-z_*]+) (\d+) % \(95 % interval (\d+)-(\d+) %, p = ([0-9.e+-]+), ([a-z ]+)\))");
  int rows = 0, terms_checked = 0;
  for (const auto& row : table) {
    if (row[0] == "response") continue;
    const std::string name = row[0].substr(0, row[0].find(' '));
    SCOPED_TRACE(name);
    const auto& res = j["responses"][name];
    const auto& reg = res["regression"];
    // The terms, in the order printed: shares falling, the first the regression's largest.
    double largest = -1.0, previous = 1e9;
    std::string largest_name;
    for (const auto& t : reg["terms"]) {
      if (t["contribution_pct"].get<double>() > largest) largest = t["contribution_pct"].get<double>(), largest_name = t["name"];
    }
    bool first = true;
    for (auto it = std::sregex_iterator(row[2].begin(), row[2].end(), term_pattern); it != std::sregex_iterator(); ++it) {
      const std::string term_name = (*it)[1];
      const nlohmann::json* term = nullptr;
      for (const auto& t : reg["terms"]) {
        if (t["name"] == term_name) term = &t;
      }
      ASSERT_NE(term, nullptr) << term_name;
      if (first) {
        EXPECT_EQ(term_name, largest_name);
      }
      first = false;
      const double share = (*term)["contribution_pct"].get<double>();
      EXPECT_LE(share, previous + 1e-9);
      previous = share;
      EXPECT_NEAR(std::stod((*it)[2]), share, 0.5 + 1e-9) << term_name;
      EXPECT_NEAR(std::stod((*it)[3]), (*term)["contribution_ci_95"][0].get<double>(), 0.5 + 1e-9) << term_name;
      EXPECT_NEAR(std::stod((*it)[4]), (*term)["contribution_ci_95"][1].get<double>(), 0.5 + 1e-9) << term_name;
      // The sequential F test of the share (its SS over the error's mean square), by Boost's F
      // distribution; printed to two significant digits.
      const double f = (*term)["seq_ss"].get<double>() / (*term)["dof"].get<double>() / reg["error"]["ms"].get<double>();
      const double p = boost::math::cdf(boost::math::complement(
          boost::math::fisher_f_distribution<double>((*term)["dof"].get<double>(), reg["error"]["dof"].get<double>()), f));
      EXPECT_NEAR(std::stod((*it)[5]), p, 0.051 * p) << term_name;
      EXPECT_EQ(std::string((*it)[6]), p < 0.05 ? "significant" : p < 0.10 ? "weak" : "not distinguishable from noise") << term_name;
      ++terms_checked;
    }
    EXPECT_FALSE(first) << "no term named";
    // R² (adjusted) and the error's share, in whole percent.
    const std::regex r2_pattern(R"((\d+) % \((\d+) %\))");
    std::smatch r2;
    ASSERT_TRUE(std::regex_match(row[5], r2, r2_pattern)) << row[5];
    EXPECT_NEAR(std::stod(r2[1]), 100.0 * reg["r2"].get<double>(), 0.5 + 1e-9);
    EXPECT_NEAR(std::stod(r2[2]), 100.0 * reg["r2_adj"].get<double>(), 0.5 + 1e-9);
    EXPECT_NEAR(std::stod(row[6]), reg["error"]["contribution_pct"].get<double>(), 0.5 + 1e-9);
    // The optimum, its prediction and interval: a goal response's, none for goal none.
    const auto& optimum = res["optimum"];
    if (res["goal"] == "none") {
      EXPECT_EQ(row[3], "");
    } else {
      for (const std::string factor : {"u_tr", "f_vib", "A_vib", "theta_rel"}) {
        const auto at = row[3].find(factor + " = ");
        ASSERT_NE(at, std::string::npos) << row[3];
        const std::string value = row[3].substr(at + factor.size() + 3);
        EXPECT_PRINTED(value.substr(0, value.find(' ')), optimum["values"][factor].get<double>());
      }
      EXPECT_PRINTED(row[4], optimum["predicted_regression"].get<double>());
      const auto to = row[7].find(" to ");
      ASSERT_NE(to, std::string::npos) << row[7];
      EXPECT_PRINTED(row[7].substr(0, to), optimum["regression_prediction_interval_95"][0].get<double>());
      const std::string high = row[7].substr(to + 4);  // "25.612 (prediction interval); additive model 21.278, 19.983 to 22.573"
      EXPECT_PRINTED(high.substr(0, high.find(' ')), optimum["regression_prediction_interval_95"][1].get<double>());
      // Beside it the Taguchi additive model's prediction and confidence interval.
      const std::regex additive(R"(; additive model ([0-9.e+-]+), ([0-9.e+-]+) to ([0-9.e+-]+)$)");
      std::smatch a;
      ASSERT_TRUE(std::regex_search(row[7], a, additive)) << row[7];
      EXPECT_PRINTED(std::string(a[1]), optimum["predicted_additive"].get<double>());
      EXPECT_PRINTED(std::string(a[2]), optimum["additive_interval_95"][0].get<double>());
      EXPECT_PRINTED(std::string(a[3]), optimum["additive_interval_95"][1].get<double>());
    }
    // Every warning of the analysis, on the page.
    for (const auto& w : res["warnings"]) {
      EXPECT_NE(unescape_markdown(md).find(w.get<std::string>()), std::string::npos) << w;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 9);
  EXPECT_GE(terms_checked, 14);
  // The multi-response answer: each weighted-mean fit's R² and optimum, in the summary (before the
  // design); and, for a table, how to confirm the optima on the engine.
  const std::string summary = unescape_markdown(md.substr(md.find("## Summary"), md.find("## Design and results") - md.find("## Summary")));
  for (const std::string against : {"Ssk", "Sku"}) {
    SCOPED_TRACE(against);
    const auto& w = j["weighted_mean"][against];
    const auto at = summary.find("that a straight line in " + against + " explains best, R² ");
    ASSERT_NE(at, std::string::npos) << summary;
    const std::string line = summary.substr(at, summary.find('\n', at) - at);
    EXPECT_NEAR(std::stod(line.substr(line.find("R² ") + 4)), w["r2"].get<double>(), 0.005 + 1e-9);
    for (const std::string factor : {"u_tr", "f_vib", "A_vib", "theta_rel"}) {
      const auto f = line.find(factor + " = ");
      ASSERT_NE(f, std::string::npos) << line;
      const std::string value = line.substr(f + factor.size() + 3);
      EXPECT_PRINTED(value.substr(0, value.find(' ')), w["optimum"]["values"][factor].get<double>());
    }
  }
  EXPECT_NE(summary.find("No confirmation runs: the data come from a table"), std::string::npos);
}

TEST_F(Analysis, LatticeEngineReportsTheSeedsOnset) {
  auto sim = [&](const std::string& max_strain) {
    SimRun run = lattice_sim("onset" + max_strain, "  area_factor: 0.819\n  shear: {max_strain: " + max_strain + "}\n");
    EXPECT_EQ(run.result.status, 0) << run.result.output;
    return run.json["responses"];
  };
  const nlohmann::json before = sim("0.0024"), at = sim("0.00245");
  EXPECT_FALSE(before.contains("first_critical_strain"));
  EXPECT_EQ(before["sliding_fraction"].get<double>(), 0.0);
  EXPECT_NEAR(at["first_critical_strain"].get<double>(), 0.00245, 1e-12);
  EXPECT_GE(at["sliding_fraction"].get<double>(), 1.0 / 112.0);
  EXPECT_NEAR(at["peak_stress_ratio"].get<double>(), 0.2, 0.02);
  EXPECT_NEAR(at["k0"].get<double>(), std::cbrt(0.1 / (std::sqrt(2.0) + 0.1)), 1e-9);
}

// The condition number is estimated at every stage (the seed's shear: 0.05 % to 0.1 %), so its
// largest is at least the estimates after the load and at the end, and finite; switched off, only
// those two are given.
TEST_F(Analysis, LatticeEstimatesTheConditionAtEveryStage) {
  auto sim = [&](const std::string& name, const std::string& extra) {
    SimRun run = lattice_sim(name, "  shear: {max_strain: 0.001}\n" + extra);
    EXPECT_EQ(run.result.status, 0) << run.result.output;
    return run.json["diagnostics"];
  };
  const nlohmann::json every = sim("every", ""), ends = sim("ends", "  condition_each_stage: false\n");
  ASSERT_TRUE(every.contains("condition_max")) << every;
  const double largest = every["condition_max"].get<double>();
  EXPECT_TRUE(std::isfinite(largest));
  EXPECT_GE(largest, every["condition_after_load"].get<double>());
  EXPECT_GE(largest, every["condition_final"].get<double>());
  EXPECT_FALSE(ends.contains("condition_max"));
  EXPECT_EQ(ends["condition_final"], every["condition_final"]);
}

// A deposited random packing through the engine (the seed's lattice: contacts carry tension). Each
// disc off the bottom came to rest on two supports, a disc's (a contact it shares) or a wall's, and
// a disc on the bottom on one, so the contacts per grain are at least 4 - (3 B + W) / N for B discs
// on the bottom and W wall supports: with at most 20 (16 mean diameters of discs 0.8-1.2 of the
// mean) and 40 (a column of the smallest discs up each wall of a bed about 16 mean diameters high),
// 3.61 here; every stage balances its nodes to round-off;
// the packing's grains are stored; the same seed gives the same packing and numbers, another seed
// another packing; more friction leaves fewer contacts sliding under the same load on the same
// packing (a contact slides where tau / sigma reaches mu); and with contacts that open the
// deposited packing becomes a mechanism, which the trial says, naming the way out.
TEST_F(Analysis, LatticeRunsOnADepositedPacking) {
  auto sim = [&](const std::string& name, const std::string& extra, nlohmann::json* whole = nullptr, int seed = 5) {
    const SimRun run = lattice_sim(name, "  grains: {packing: deposited, columns: 16, rows: 16, seed: " + std::to_string(seed) +
                                             "}\n  shear: {max_strain: 0.001}\n" + extra);
    if (run.result.status != 0) return nlohmann::json{{"failed", run.result.output}};
    if (whole != nullptr) *whole = run.json;
    return run.json;
  };
  nlohmann::json whole;
  const nlohmann::json base = sim("packing", "  contacts_open: false\n", &whole);
  ASSERT_FALSE(base.contains("failed")) << base["failed"];
  const auto& d = base["diagnostics"];
  EXPECT_EQ(d["grains"].get<double>() + d["grains_removed"].get<double>(), 256.0);
  EXPECT_LT(d["equilibrium_residual_max"].get<double>(), 1e-12);
  EXPECT_GE(base["responses"]["coordination"].get<double>(), 4.0 - (3.0 * 20.0 + 40.0) / 256.0) << base["responses"];
  EXPECT_GT(base["responses"]["k0"].get<double>(), 0.0);
  // Contacts at mu under the load alone: the first critical strain is the load's, 0.
  EXPECT_GT(base["responses"]["load_sliding_fraction"].get<double>(), 0.0);
  EXPECT_EQ(base["responses"]["first_critical_strain"].get<double>(), 0.0);
  bool stored = false;
  for (const auto& a : whole["artifacts"]) {
    if (a["name"] == "grains") stored = a["shape"] == nlohmann::json({d["grains"].get<int>(), 3});
  }
  EXPECT_TRUE(stored) << whole["artifacts"];
  const nlohmann::json again = sim("again", "  contacts_open: false\n");
  EXPECT_EQ(again["responses"], base["responses"]);
  const nlohmann::json other = sim("other", "  contacts_open: false\n", nullptr, 6);
  ASSERT_FALSE(other.contains("failed")) << other["failed"];
  EXPECT_NE(other["responses"]["k0"], base["responses"]["k0"]);
  const nlohmann::json rough = sim("rough", "  contacts_open: false\n  friction: 0.9\n"),
                       smooth = sim("smooth", "  contacts_open: false\n  friction: 0.3\n");
  ASSERT_FALSE(rough.contains("failed") || smooth.contains("failed"));
  EXPECT_LT(rough["responses"]["load_sliding_fraction"].get<double>(), smooth["responses"]["load_sliding_fraction"].get<double>());
  const nlohmann::json opening = sim("opening", "");
  ASSERT_TRUE(opening.contains("failed"));
  EXPECT_NE(opening["failed"].get<std::string>().find("contacts_open: false"), std::string::npos) << opening["failed"];
}

// A bed settled by the DEM engine, with contacts that open (the default): on packing 6 the lattice
// holds through the load and 0.3 % of shear, contacts open (and some are held in tension where
// opening would free a grain), every stage balances to round-off, and the packing is stored; its
// grains touch by their overlaps, so it has more contacts a grain than the deposited packings'
// bound above. Packing 7 compacted 300 times is one where opened contacts leave a group of grains
// nearly free and the solve loses equilibrium under the load: the trial stops and says so, naming
// the ways out, and gives no numbers; so does one that would hold over a tenth of its contacts in
// tension.
TEST_F(Analysis, LatticeRunsOnASettledPackingWithContactsThatOpen) {
  auto sim = [&](const std::string& name, int seed, nlohmann::json& j, const std::string& compaction = "1", int side = 16) {
    const SimRun run = lattice_sim(name, "  grains: {packing: settled, columns: " + std::to_string(side) + ", rows: " + std::to_string(side) +
                                             ", seed: " + std::to_string(seed) + ", compaction: " + compaction + "}\n  shear: {max_strain: 0.003}\n");
    if (run.result.status == 0) j = run.json;
    return run.result;
  };
  nlohmann::json j;
  const Result held = sim("settled", 6, j);
  ASSERT_EQ(held.status, 0) << held.output;
  const auto& d = j["diagnostics"];
  EXPECT_LT(d["equilibrium_residual_max"].get<double>(), 1e-12);
  EXPECT_GT(d["open_contacts_max"].get<double>(), 0.0);
  EXPECT_EQ(d["final_strain"].get<double>(), 0.003);
  EXPECT_LT(d["settle_kinetic_energy_ratio"].get<double>(), 1e-6);
  EXPECT_GT(j["responses"]["coordination"].get<double>(), 4.0 - (3.0 * 20.0 + 40.0) / 256.0);
  EXPECT_GT(j["responses"]["k0"].get<double>(), 0.0);
  // No ratio above mu (0.5, to the redistribution's 1e-9) at the report strain: contacts beside open
  // ones that carry next to nothing would show 1.58 there, a ratio of round-off errors.
  EXPECT_LE(j["responses"]["peak_stress_ratio"].get<double>(), 0.5 * (1.0 + 1e-9));
  bool stored = false;
  for (const auto& a : j["artifacts"]) stored = stored || a["name"] == "grains";
  EXPECT_TRUE(stored);
  // Compacted 300 times its weight, packing 5 holds: at one stage's end the new areas made the truss
  // a mechanism, and the open contact nearest its free node was closed again and held, after which
  // the stage still balanced to round-off.
  const Result compacted = sim("compacted", 5, j, "300");
  ASSERT_EQ(compacted.status, 0) << compacted.output;
  EXPECT_GE(j["diagnostics"]["contacts_held_at_stage_end"].get<double>(), 1.0);
  EXPECT_LT(j["diagnostics"]["equilibrium_residual_max"].get<double>(), 1e-12);
  EXPECT_GT(j["diagnostics"]["settle_max_overlap_ratio"].get<double>(), 0.01);
  const Result lost = sim("nearly_free", 7, j, "300");
  EXPECT_EQ(lost.status, 1) << lost.output;
  EXPECT_NE(lost.output.find("lost equilibrium under the load"), std::string::npos) << lost.output;
  EXPECT_NE(lost.output.find("contacts_open: false"), std::string::npos) << lost.output;
  EXPECT_NE(lost.output.find("grains.compaction"), std::string::npos) << lost.output;
  // A 6 x 6 bed compacted 30 times: balanced, but 19 of its 72 contacts would be held in tension:
  // refused.
  const Result tense = sim("tense", 1, j, "30", 6);
  EXPECT_EQ(tense.status, 1) << tense.output;
  EXPECT_NE(tense.output.find("were held in tension"), std::string::npos) << tense.output;
}

// A lattice too large to factorise here is refused before it is built, at the scene's line, not
// left to exhaust the memory.
TEST_F(Analysis, LatticeTooLargeIsRefusedAtItsLine) {
  const std::string scene = write("huge.yaml", "simulator: lattice.shear\nscene:\n  grains: {columns: 5000, rows: 5000}\n");
  const Result r = doe("sim " + scene);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("huge.yaml:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("25000000 grains"), std::string::npos) << r.output;
}

// With contacts that carry tension, deposited packing 3's walls pull after the load (K0 < 0): the
// trial says so beside K0, and counts them; the seed's array, whose walls push, has no such note.
TEST_F(Analysis, LatticeSaysWhereItsWallsPull) {
  auto sim = [&](const std::string& name, const std::string& grains) {
    const SimRun run = lattice_sim(name, "  test: confined_compression\n  contacts_open: false\n" + grains);
    EXPECT_EQ(run.result.status, 0) << run.result.output;
    return run.json;
  };
  const nlohmann::json pulled = sim("pulled", "  grains: {packing: deposited, columns: 16, rows: 16, seed: 3}\n");
  EXPECT_LT(pulled["responses"]["k0"].get<double>(), 0.0);
  EXPECT_GT(pulled["diagnostics"]["wall_contacts_in_tension"].get<double>(), 0.0);
  ASSERT_TRUE(pulled["notes"].contains("k0")) << pulled["notes"];
  EXPECT_NE(pulled["notes"]["k0"].get<std::string>().find("no lateral stress ratio"), std::string::npos);
  const nlohmann::json array = sim("array", "");
  EXPECT_EQ(array["diagnostics"]["wall_contacts_in_tension"].get<double>(), 0.0);
  EXPECT_FALSE(array.contains("notes") && array["notes"].contains("k0"));
}

// A settling key given to a packing that does not settle is refused at its line, not ignored; so is
// a settled bed too large to pour in reasonable time.
TEST_F(Analysis, LatticeSettlingKeysOutsideASettledPackingAreRefused) {
  const std::string scene = write("compacted_deposit.yaml", "simulator: lattice.shear\nscene:\n  grains: {packing: deposited, compaction: 30}\n");
  const Result r = doe("sim " + scene);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("compacted_deposit.yaml:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("grains.compaction = 30 is for packing: settled"), std::string::npos) << r.output;
  const std::string heavy = write("heavy_array.yaml", "simulator: lattice.shear\nscene:\n  grains: {density: 7800}\n");
  const Result h = doe("sim " + heavy);
  EXPECT_EQ(h.status, 1) << h.output;
  EXPECT_NE(h.output.find("grains.density = 7800 kg/m3 is for packing: settled"), std::string::npos) << h.output;
  // A settled bed over 5 000 discs is refused before it is poured (4 900 take about 8 min).
  const std::string tall = write("tall_bed.yaml", "simulator: lattice.shear\nscene:\n  grains: {packing: settled, columns: 100, rows: 51}\n");
  const Result t = doe("sim " + tall);
  EXPECT_EQ(t.status, 1) << t.output;
  EXPECT_NE(t.output.find("= 5100 discs: over the 5 000"), std::string::npos) << t.output;
}

TEST_F(Analysis, LatticePlanKeepsItsClosedFormsThroughThePlan) {
  const fs::path out = dir_ / "lattice";
  const Result run = doe("run " + std::string(PTDOE_SOURCE_DIR) + "/plans/lattice_l9.yaml -o " + out.string() + " -q");
  ASSERT_EQ(run.status, 0) << run.output;
  const Result exported = doe("export " + out.string());
  ASSERT_EQ(exported.status, 0) << exported.output;
  std::istringstream lines(exported.output);
  std::string line;
  std::getline(lines, line);
  std::vector<std::string> header;
  {
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) header.push_back(cell);
  }
  auto column = [&](const std::string& prefix) {
    const auto it = std::find_if(header.begin(), header.end(), [&](const std::string& h) { return h.rfind(prefix, 0) == 0; });
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t rho_column = column("diagonal_area_ratio"), mu_column = column("friction"), k0_column = column("k0"),
                    onset_column = column("first_critical_strain");
  ASSERT_LT(onset_column, header.size()) << line;
  std::map<double, std::vector<double>> onset_by_friction;
  int rows = 0;
  while (std::getline(lines, line)) {
    std::vector<double> v;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::strtod(cell.c_str(), nullptr));
    const double rho = v[rho_column];
    EXPECT_NEAR(v[k0_column], std::cbrt(rho / (std::sqrt(2.0) + rho)), 1e-9) << line;
    onset_by_friction[v[mu_column]].push_back(v[onset_column]);
    ++rows;
  }
  EXPECT_EQ(rows, 9);
  double previous = 0.0;
  for (const auto& [mu, onsets] : onset_by_friction) {
    double mean = 0.0;
    for (const double o : onsets) mean += o / static_cast<double>(onsets.size());
    EXPECT_GT(mean, previous) << "friction " << mu;
    previous = mean;
  }
  // The report draws the stored stress-ratio fields (the seed's contour plots) for the best and the
  // worst trial: two fields each (at report_strain and at the end).
  const Result report = doe("report " + out.string() + " -o " + (dir_ / "lattice_report").string());
  ASSERT_EQ(report.status, 0) << report.output;
  const std::string markdown = read(dir_ / "lattice_report" / "report.md");
  EXPECT_NE(markdown.find("## Fields"), std::string::npos);
  EXPECT_NE(markdown.find("## Summary"), std::string::npos);
  int fields = 0;
  for (std::size_t at = markdown.find("](plots/field_"); at != std::string::npos; at = markdown.find("](plots/field_", at + 1)) ++fields;
  EXPECT_EQ(fields, 4) << markdown;
}

TEST_F(Analysis, ConfirmRunsTheEngineAtTheOptimum) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(doe("run " + std::string(PTDOE_SOURCE_DIR) + "/plans/compaction_janssen_l9.yaml -o " + out.string() + " -q").status, 0);
  // Before the confirmation the report's summary says how to run it, with the run's directory.
  ASSERT_EQ(doe("report " + out.string() + " -o " + (dir_ / "before").string()).status, 0);
  EXPECT_NE(unescape_markdown(read(dir_ / "before" / "report.md")).find("No confirmation runs yet: `doe confirm " + out.string() + "`"),
            std::string::npos);
  const Result c = doe("confirm " + out.string());
  ASSERT_EQ(c.status, 0) << c.output;
  EXPECT_NE(c.output.find("optimum for bottom_fraction"), std::string::npos) << c.output;
  // The optimum of the L9: wall friction 0.05, internal friction 0.45, H = 5 mm, D = 30 mm.
  const double beta = ptdoe::janssen::unckel_stress_ratio(0.05, 0.45);
  const double expected = std::exp(-4.0 * 0.05 * beta * 5.0 / 30.0);
  EXPECT_NE(c.output.find(fmt_number(expected)), std::string::npos) << c.output << " expected " << expected;
  const Result report = doe("report " + out.string() + " -o " + (dir_ / "report").string());
  ASSERT_EQ(report.status, 0) << report.output;
  // The report's confirmation table: the point, the engine's values against the closed forms
  // (friction loss 1 - p_H / p0, side-wall pressure beta p0 exp(-2 mu beta H / D) at mid-height),
  // the regression's prediction at that point from the analysis JSON's coefficients, and the
  // deviation recomputed from those two; each to the digits printed.
  const std::string json_path = (dir_ / "analysis.json").string();
  ASSERT_EQ(doe("analyze " + out.string() + " --json " + json_path).status, 0);
  const nlohmann::json j = nlohmann::json::parse(read(json_path));
  const auto table = markdown_table(read(dir_ / "report" / "report.md"), "## Confirmation runs", "## Confirmation runs");
  ASSERT_EQ(table.size(), 4u);
  // After it, the summary points to them with the largest departure from a prediction.
  EXPECT_NE(read(dir_ / "report" / "report.md").find("Confirmation runs: 1 point(s), in the section below; the largest departure"),
            std::string::npos);
  const std::vector<std::string> header = {"point", "wall_friction", "internal_friction", "height", "diameter", "response", "predicted", "simulated", "deviation"};
  EXPECT_EQ(table[0], header);
  const std::map<std::string, double> point = {{"wall_friction", 0.05}, {"internal_friction", 0.45}, {"height", 5.0}, {"diameter", 30.0}};
  const std::map<std::string, double> closed_form = {
      {"bottom_fraction", expected}, {"friction_loss_fraction", 1.0 - expected},
      {"wall_pressure_mid", 38.7 * beta * std::exp(-2.0 * 0.05 * beta * 5.0 / 30.0)}};
  std::set<std::string> seen;
  for (std::size_t k = 1; k < table.size(); ++k) {
    const auto& row = table[k];
    SCOPED_TRACE(row[5]);
    EXPECT_EQ(row[0], "optimum for bottom_fraction, optimum for friction_loss_fraction");
    for (std::size_t f = 1; f <= 4; ++f) EXPECT_PRINTED(row[f], point.at(header[f]));
    seen.insert(row[5]);
    double predicted = 0.0;
    for (const auto& [name, coefficient] : j["responses"][row[5]]["regression"]["coefficients"].items()) {
      double x = 1.0;
      if (name != "(Intercept)") {
        std::stringstream factors(name);
        for (std::string factor; std::getline(factors, factor, '*');) x *= point.at(factor);
      }
      predicted += coefficient.get<double>() * x;
    }
    EXPECT_PRINTED(row[6], predicted);
    EXPECT_PRINTED(row[7], closed_form.at(row[5]));
    EXPECT_PRINTED(row[8], 100.0 * (closed_form.at(row[5]) - predicted) / predicted);
  }
  EXPECT_EQ(seen.size(), 3u);
  EXPECT_NEAR(j["responses"]["bottom_fraction"]["optimum"]["predicted_regression"].get<double>(),
              std::stod(table[1][5] == "bottom_fraction" ? table[1][6] : table[2][6]), printed_tolerance(table[1][6]));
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

// Responses are printed in the unit the target was written in (an angle typed in degrees shows
// in degrees, not radians); the JSON stays SI. Janssen's mid-height wall pressure against the wall
// friction: the target in MPa, every run line and the unbracketed error in MPa too.
TEST_F(Analysis, CalibrationPrintsResponsesInTheTargetsUnit) {
  const std::string scene = write("janssen_unit.yaml", "simulator: compaction.janssen\nscene:\n  height: 10 mm\n  diameter: 20 mm\n");
  const std::string json_path = (dir_ / "unit.json").string();
  const Result r = doe("calibrate " + scene + " --parameter wall_friction --response wall_pressure_mid --target \"27 MPa\" --low 0.05 "
                       "--high 0.19 --json " + json_path);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("so that wall_pressure_mid = 27 MPa"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("wall_pressure_mid = 25.2797 MPa"), std::string::npos) << r.output;  // the first run, wall_friction 0.05
  EXPECT_EQ(r.output.find(" Pa"), std::string::npos) << "no line in pascals: " << r.output;
  const nlohmann::json result = nlohmann::json::parse(read(json_path));
  EXPECT_EQ(result["target"].get<double>(), 2.7e7);
  EXPECT_NEAR(result["runs"][0]["response"].get<double>(), 2.52797e7, 1e3);
  const Result bad = doe("calibrate " + scene + " --parameter wall_friction --response wall_pressure_mid --target \"20MPa\" --low 0.05 --high 0.19");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.output.find("wall_pressure_mid is 25.2797 MPa at 0.05 and 28.8844 MPa at 0.19"), std::string::npos) << bad.output;
  const Result si = doe("calibrate " + scene + " --parameter wall_friction --response wall_pressure_mid --target 2.7e7 --low 0.05 --high 0.19");
  EXPECT_NE(si.output.find("so that wall_pressure_mid = 2.7e+07 Pa"), std::string::npos) << si.output;
  // A parameter shows in the unit its --low was written in (the die's height in cm, not its mm).
  const Result cm = doe("calibrate " + scene + " --parameter height --response bottom_fraction --target 0.5 --low \"0.5 cm\" --high \"2 cm\" --max-runs 3");
  EXPECT_NE(cm.output.find("run  1: height = 0.5 cm"), std::string::npos) << cm.output;
  EXPECT_NE(cm.output.find("run  2: height = 2 cm"), std::string::npos) << cm.output;
}

// A calibration's journal: every finished run is kept as it finishes, and a run already there
// (same engine, parameters and seed) is taken from it, so that an interrupted calibration resumes
// with the same answer. Each case could fail: a journal that is written but never read (the
// doctored value would not show), one that drops or garbles runs (the resumed answer would move
// or the journal would not hold each run once), a cut-short last line that breaks the next
// append, a corrupt line read as if it were fine, or a run reused under other parameters.
TEST_F(Analysis, CalibrationJournalResumesWhereItStopped) {
  const std::string scene = write("mcj.yaml",
                                  "simulator: compaction.mc\nseed: 7\nscene:\n  height: 5 mm\n  walks: 1000\n  particle_pool: 20000\n");
  const std::string arguments = "calibrate " + scene + " --parameter wall_friction --response bottom_fraction --target 0.6 "
                                "--low 0.05 --high 0.6 --seeds 3 --max-runs 4 --jobs 2";
  auto calibrate = [&](const std::string& scene_file, const fs::path& journal, const std::string& name) {
    const std::string json_path = (dir_ / name).string();
    std::string command = arguments + " --journal " + journal.string() + " --json " + json_path;
    if (scene_file != scene) command.replace(command.find(scene), scene.size(), scene_file);
    const Result r = doe(command);
    return std::make_pair(r, r.status == 0 ? nlohmann::json::parse(read(json_path)) : nlohmann::json());
  };
  auto lines_of = [&](const fs::path& path) {
    std::vector<std::string> lines;
    std::istringstream in(read(path));
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  };
  const fs::path full = dir_ / "full.jsonl";
  const auto [first, answer] = calibrate(scene, full, "first.json");
  ASSERT_EQ(first.status, 0) << first.output;
  const std::vector<std::string> runs = lines_of(full);
  const std::size_t points = answer["runs"].size();
  ASSERT_EQ(runs.size(), 3 * points) << "one line a run: 3 seeds a point";
  std::set<std::string> keys;
  for (const auto& line : runs) keys.insert(nlohmann::json::parse(line)["key"].get<std::string>());
  EXPECT_EQ(keys.size(), runs.size()) << "each run its own key";

  // Interrupted after five runs, the sixth cut short while written: resumed, the same answer to
  // the bit, and the journal holds every run once, each line whole.
  const fs::path cut = dir_ / "cut.jsonl";
  {
    std::ofstream out(cut);
    for (int k = 0; k < 5; ++k) out << runs[static_cast<std::size_t>(k)] << '\n';
    out << runs[5].substr(0, runs[5].size() / 2);
  }
  const auto [resumed, resumed_answer] = calibrate(scene, cut, "resumed.json");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("5 run(s) from earlier calls (a last line cut short was dropped)"), std::string::npos) << resumed.output;
  EXPECT_EQ(resumed_answer["value"].get<double>(), answer["value"].get<double>());
  EXPECT_EQ(resumed_answer["runs"], answer["runs"]);
  const std::vector<std::string> after = lines_of(cut);
  ASSERT_EQ(after.size(), runs.size());
  std::set<std::string> after_keys;
  for (const auto& line : after) after_keys.insert(nlohmann::json::parse(line)["key"].get<std::string>());
  EXPECT_EQ(after_keys, keys);

  // The journal's runs are read, not run again: a value doctored in it is the one averaged (a
  // seed of the last point, lines 10-12: the points run one after another, and nothing depends on
  // the last).
  ASSERT_EQ(points, 4u);
  const fs::path doctored = dir_ / "doctored.jsonl";
  {
    std::ofstream out(doctored);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      nlohmann::json line = nlohmann::json::parse(runs[k]);
      if (k == 9) line["responses"]["bottom_fraction"] = line["responses"]["bottom_fraction"].get<double>() + 0.3;
      out << line.dump() << '\n';
    }
  }
  const auto [reread, reread_answer] = calibrate(scene, doctored, "doctored.json");
  ASSERT_EQ(reread.status, 0) << reread.output;
  EXPECT_NE(reread.output.find("(from the journal)"), std::string::npos) << reread.output;
  EXPECT_EQ(reread_answer["runs"][2], answer["runs"][2]);
  EXPECT_EQ(reread.output.find("were made by commit"), std::string::npos) << "this program's own runs: " << reread.output;
  EXPECT_NEAR(reread_answer["runs"][3]["response"].get<double>(), answer["runs"][3]["response"].get<double>() + 0.1, 1e-12);
  EXPECT_EQ(lines_of(doctored).size(), runs.size()) << "nothing ran again";

  // Runs of another commit: taken, with a note.
  const fs::path older = dir_ / "older.jsonl";
  {
    std::ofstream out(older);
    for (const auto& text : runs) {
      nlohmann::json line = nlohmann::json::parse(text);
      line["commit"] = "0123456789ab";
      out << line.dump() << '\n';
    }
  }
  const auto [old_runs, old_answer] = calibrate(scene, older, "older.json");
  ASSERT_EQ(old_runs.status, 0) << old_runs.output;
  EXPECT_NE(old_runs.output.find("were made by commit 0123456789ab"), std::string::npos) << old_runs.output;
  EXPECT_EQ(old_answer["runs"], answer["runs"]);

  // A run kept without the response asked for (an engine that has added one since) runs again,
  // and its new line is the one read afterwards.
  const fs::path lacking = dir_ / "lacking.jsonl";
  {
    std::ofstream out(lacking);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      nlohmann::json line = nlohmann::json::parse(runs[k]);
      if (k == 9) line["responses"].erase("bottom_fraction");
      out << line.dump() << '\n';
    }
  }
  const auto [rerun, rerun_answer] = calibrate(scene, lacking, "lacking.json");
  ASSERT_EQ(rerun.status, 0) << rerun.output;
  EXPECT_EQ(rerun_answer["runs"], answer["runs"]);
  EXPECT_EQ(lines_of(lacking).size(), runs.size() + 1) << "that one run again, appended";

  // Other parameters (more walks): none of the journal's runs is theirs.
  const std::string other = write("mcj2.yaml",
                                  "simulator: compaction.mc\nseed: 7\nscene:\n  height: 5 mm\n  walks: 1200\n  particle_pool: 20000\n");
  fs::copy_file(full, dir_ / "other.jsonl");
  const auto [fresh, fresh_answer] = calibrate(other, dir_ / "other.jsonl", "other.json");
  ASSERT_EQ(fresh.status, 0) << fresh.output;
  EXPECT_EQ(fresh.output.find("(from the journal)"), std::string::npos) << fresh.output;
  EXPECT_EQ(lines_of(dir_ / "other.jsonl").size(), runs.size() + 3 * fresh_answer["runs"].size());

  // Another thread count, which the engine declares changes nothing: every run the journal's.
  const std::string threaded = write("mcj3.yaml", "simulator: compaction.mc\nseed: 7\nscene:\n  height: 5 mm\n  walks: 1000\n"
                                                  "  particle_pool: 20000\n  threads: 2\n");
  fs::copy_file(full, dir_ / "threads.jsonl");
  const auto [threads_run, threads_answer] = calibrate(threaded, dir_ / "threads.jsonl", "threads.json");
  ASSERT_EQ(threads_run.status, 0) << threads_run.output;
  EXPECT_EQ(threads_answer["runs"], answer["runs"]);
  EXPECT_EQ(lines_of(dir_ / "threads.jsonl").size(), runs.size()) << "nothing ran again: " << threads_run.output;

  // A corrupt line in the middle: an error naming the file and the line, the journal untouched.
  const fs::path corrupt = dir_ / "corrupt.jsonl";
  {
    std::ofstream out(corrupt);
    out << runs[0] << "\n{\"key\": \"x\", \"responses\": {\"bottom_fraction\": \"high\"}}\n" << runs[2] << '\n';
  }
  const std::string before = read(corrupt);
  const auto [bad, unused] = calibrate(scene, corrupt, "corrupt.json");
  EXPECT_EQ(bad.status, 1) << bad.output;
  EXPECT_NE(bad.output.find("corrupt.jsonl, line 2: key 'responses.bottom_fraction': not a number"), std::string::npos) << bad.output;
  EXPECT_EQ(read(corrupt), before);
}

// Unckel's stress ratio and Janssen's bottom fraction, written out here from seed 000's closed
// forms (eq. 2.3 and the exponential law), independently of the engine's code.
double unckel_beta(double mu, double mu_i) {
  const double a = 1.0 + mu_i, root = std::sqrt(mu_i * mu_i - a * a * mu * mu);
  return (a - root) / (a + root);
}
double janssen_bottom_fraction(double mu, double mu_i, double height_over_diameter) {
  return std::exp(-4.0 * mu * unckel_beta(mu, mu_i) * height_over_diameter);
}

// A parameter that moves other keys with it (one powder's rolling friction in both its contacts,
// the wall's surface energy a fixed fraction of the particles'): here the internal friction tied
// to three times the wall friction. The target is the closed form's at mu = 0.2, mu_i = 0.6; with
// the tie ignored (mu_i the scene's 0.45) the bracket would end elsewhere (the same target needs mu
// = 0.1751 there), so a tolerance of 1e-6 on the answer tells the two apart. The journal writes
// the tied key's value beside the parameter's.
TEST_F(Analysis, CalibrateMovesTiedKeysWithTheParameter) {
  const std::string scene = write("janssen_tied.yaml",
                                  "simulator: compaction.janssen\nscene:\n  height: 10 mm\n  diameter: 20 mm\n  internal_friction: 0.45\n");
  const std::string json_path = (dir_ / "tied.json").string();
  const fs::path journal = dir_ / "tied.jsonl";
  const Result r = doe(fmt::format("calibrate {} --parameter wall_friction,internal_friction*3 --response bottom_fraction --target {:.17g} "
                                   "--low 0.1 --high 0.3 --tolerance 1e-9 --json {} --journal {}",
                                   scene, janssen_bottom_fraction(0.2, 0.6, 0.5), json_path, journal.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json result = nlohmann::json::parse(read(json_path));
  EXPECT_NEAR(result["value"].get<double>(), 0.2, 1e-6);
  EXPECT_EQ(result["parameter"].get<std::string>(), "wall_friction,internal_friction*3");
  std::ifstream lines(journal);
  int runs = 0;
  for (std::string line; std::getline(lines, line);) {
    const nlohmann::json run = nlohmann::json::parse(line);
    EXPECT_DOUBLE_EQ(run["values"]["internal_friction"].get<double>(), 3.0 * run["values"]["wall_friction"].get<double>()) << line;
    ++runs;
  }
  EXPECT_GE(runs, 3);

  // Mistakes: a tie of another kind, a factor on the parameter itself, one that is not positive, a
  // key set twice, a tied value out of its key's range.
  const std::string tail = " --response bottom_fraction --target 0.8 --low 0.1 --high 0.3";
  const std::vector<std::pair<std::string, std::string>> mistakes = {
      {"wall_friction,height", "not of wall_friction's kind"},
      {"wall_friction*2", "the first key is the parameter itself"},
      {"wall_friction,internal_friction*-1", "not a positive factor"},
      {"wall_friction,wall_friction", "'wall_friction' is set twice"},
      {"wall_friction,internal_friction*100", "the tied internal_friction"},
      {"wall_friction,internal_frction", "did you mean 'internal_friction'"}};
  for (const auto& [parameter, message] : mistakes) {
    const Result bad = doe("calibrate " + scene + " --parameter " + parameter + tail);
    EXPECT_EQ(bad.status, 2) << parameter << "\n" << bad.output;
    EXPECT_NE(bad.output.find(message), std::string::npos) << parameter << "\n" << bad.output;
  }
}

// Two parameters against two targets: the targets are the closed form's at mu = 0.18, mu_i = 0.55
// (H/D = 0.5), and the response-surface calibration must find that point. After four rounds the
// last box is an eighth of the first, in which a quadratic leaves errors of order 1e-8 in mu and
// 1e-6 in mu_i (measured: 9e-9 and 7e-7); the tolerances are ten times that.
TEST_F(Analysis, CalibrateTwoParametersMeetsTwoTargets) {
  const std::string scene = write("janssen2.yaml", "simulator: compaction.janssen\nscene:\n  height: 10 mm\n  diameter: 20 mm\n");
  const std::string json_path = (dir_ / "two.json").string();
  const Result r = doe(fmt::format("calibrate {} --parameter wall_friction --low 0.1 --high 0.25 --parameter internal_friction --low 0.4 "
                                   "--high 0.8 --response bottom_fraction --target {:.17g} --response stress_ratio --target {:.17g} "
                                   "--rounds 4 --json {}",
                                   scene, janssen_bottom_fraction(0.18, 0.55, 0.5), unckel_beta(0.18, 0.55), json_path));
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json result = nlohmann::json::parse(read(json_path));
  EXPECT_NEAR(result["value"][0].get<double>(), 0.18, 1e-7);
  EXPECT_NEAR(result["value"][1].get<double>(), 0.55, 1e-5);
  EXPECT_TRUE(result["reached"].get<bool>());
  EXPECT_EQ(result["rounds"].size(), 4u);
  EXPECT_LE(result["runs"].size(), 4u * 9u + 1u);
  EXPECT_EQ(r.output.find("NOT met"), std::string::npos) << r.output;

  // A target the box cannot reach (beta = 0.30 needs mu_i beyond 0.8): the nearest point, on the
  // bound, said plainly.
  const Result far = doe(fmt::format("calibrate {} --parameter wall_friction --low 0.1 --high 0.25 --parameter internal_friction --low 0.4 "
                                     "--high 0.8 --response bottom_fraction --target 0.85 --response stress_ratio --target 0.30 --json {}",
                                     scene, json_path));
  ASSERT_EQ(far.status, 0) << far.output;
  EXPECT_NE(far.output.find("NOT met together"), std::string::npos) << far.output;
  const nlohmann::json nearest = nlohmann::json::parse(read(json_path));
  EXPECT_FALSE(nearest["reached"].get<bool>());
  EXPECT_EQ(nearest["value"][1].get<double>(), 0.8);

  // Mistakes on the command line: bounds that do not pair with the parameters, fewer responses
  // than parameters.
  Result bad = doe("calibrate " + scene + " --parameter wall_friction --parameter internal_friction --low 0.1 --high 0.2 "
                   "--response bottom_fraction --target 0.8 --response stress_ratio --target 0.5");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("--low and --high once for each --parameter"), std::string::npos) << bad.output;
  bad = doe("calibrate " + scene + " --parameter wall_friction --low 0.1 --high 0.2 --parameter internal_friction --low 0.4 --high 0.8 "
            "--response bottom_fraction --target 0.8");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("at least as many responses"), std::string::npos) << bad.output;
}

// Responses from two scenes (the repose and the drum test of one powder, say): each parameter is
// set in both; a response both give is named FILE:NAME. Here two dies, H/D 0.5 and 1.5: the short
// one's bottom fraction and the tall one's, which the closed form gives at mu = 0.12, mu_i = 0.5.
TEST_F(Analysis, CalibrateAcrossTwoScenesNamesTheScene) {
  const std::string short_die = write("short.yaml", "simulator: compaction.janssen\nscene:\n  height: 10 mm\n  diameter: 20 mm\n");
  const std::string tall_die = write("tall.yaml", "simulator: compaction.janssen\nscene:\n  height: 30 mm\n  diameter: 20 mm\n");
  const std::string json_path = (dir_ / "scenes.json").string();
  const std::string common = fmt::format("calibrate {} {} --parameter wall_friction --low 0.05 --high 0.2 --parameter internal_friction "
                                         "--low 0.3 --high 0.7 ",
                                         short_die, tall_die);
  const Result r = doe(fmt::format("{} --response short.yaml:stress_ratio --target {:.17g} --response tall:bottom_fraction --target {:.17g} "
                                   "--rounds 4 --json {}",
                                   common, unckel_beta(0.12, 0.5), janssen_bottom_fraction(0.12, 0.5, 1.5), json_path));
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json result = nlohmann::json::parse(read(json_path));
  EXPECT_NEAR(result["value"][0].get<double>(), 0.12, 1e-6);
  EXPECT_NEAR(result["value"][1].get<double>(), 0.5, 1e-5);
  EXPECT_EQ(result["responses"][1]["scene"].get<std::string>(), tall_die);

  Result bad = doe(common + "--response stress_ratio --target 0.5 --response tall:bottom_fraction --target 0.6");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("2 scenes give it; name one as FILE:stress_ratio"), std::string::npos) << bad.output;
  bad = doe(common + "--response wide:stress_ratio --target 0.5 --response tall:bottom_fraction --target 0.6");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("no scene 'wide'"), std::string::npos) << bad.output;
}

// Each scene its own number of seeds (--seeds-of FILE:N): the heap scatters more than the drum
// in the powder's calibration. Two Monte Carlo dies, one run a point of the first and three of the
// second: every point must hold exactly those runs (counted in the journal) and each response be
// the mean of its own scene's runs, the spread of the three; a wrong scene or count is refused.
TEST_F(Analysis, CalibrationSeedsPerScene) {
  const std::string low_die = write("die_a.yaml", "simulator: compaction.mc\nseed: 3\nscene:\n  height: 5 mm\n  walks: 1000\n  particle_pool: 20000\n");
  const std::string high_die = write("die_b.yaml", "simulator: compaction.mc\nseed: 11\nscene:\n  height: 8 mm\n  walks: 1000\n  particle_pool: 20000\n");
  const std::string common = fmt::format("calibrate {} {} --parameter wall_friction --low 0.05 --high 0.4 --parameter voidage --low 0.4 "
                                         "--high 0.6 --response die_a:bottom_fraction --target 0.7 --response die_b:lateral_spread_diameters "
                                         "--target 3 --rounds 1 ",
                                         low_die, high_die);
  const fs::path journal = dir_ / "per_scene.jsonl";
  const std::string json_path = (dir_ / "per_scene.json").string();
  const Result r = doe(common + "--seeds 1 --seeds-of die_b.yaml:3 --journal " + journal.string() + " --json " + json_path);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("[seeds: " + low_die + " 1, " + high_die + " 3]"), std::string::npos) << r.output;
  const nlohmann::json result = nlohmann::json::parse(read(json_path));
  EXPECT_EQ(result["seeds"][low_die].get<int>(), 1);
  EXPECT_EQ(result["seeds"][high_die].get<int>(), 3);
  // The journal's runs by point (the calibrated values) and scene.
  std::map<std::vector<double>, std::map<std::string, std::vector<nlohmann::json>>> by_point;
  std::istringstream in(read(journal));
  for (std::string line; std::getline(in, line);) {
    const nlohmann::json run = nlohmann::json::parse(line);
    const std::vector<double> x = {run["values"]["wall_friction"].get<double>(), run["values"]["voidage"].get<double>()};
    by_point[x][run["scene"].get<std::string>()].push_back(run);
  }
  ASSERT_EQ(by_point.size(), result["runs"].size());
  for (const auto& point : result["runs"]) {
    const std::vector<double> x = point["values"].get<std::vector<double>>();
    auto& runs = by_point[x];
    ASSERT_EQ(runs[low_die].size(), 1u);
    ASSERT_EQ(runs[high_die].size(), 3u);
    EXPECT_EQ(point["responses"][0].get<double>(), runs[low_die][0]["responses"]["bottom_fraction"].get<double>());
    std::set<std::uint64_t> seeds;
    double sum = 0.0, sum_sq = 0.0;
    for (const auto& run : runs[high_die]) {
      seeds.insert(run["seed"].get<std::uint64_t>());
      const double v = run["responses"]["lateral_spread_diameters"].get<double>();
      sum += v;
      sum_sq += v * v;
    }
    EXPECT_EQ(seeds, (std::set<std::uint64_t>{11, 12, 13}));
    const double mean = sum / 3.0;
    EXPECT_NEAR(point["responses"][1].get<double>(), mean, 1e-12 * std::abs(mean));
    EXPECT_NEAR(point["spreads"][1].get<double>(), std::sqrt(std::max(0.0, (sum_sq - 3.0 * mean * mean) / 2.0)), 1e-9);
    EXPECT_EQ(point["spreads"][0].get<double>(), 0.0) << "one run: no spread";
  }
  Result bad = doe(common + "--seeds-of die_c.yaml:2");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("--seeds-of 'die_c.yaml:2': no scene 'die_c.yaml'"), std::string::npos) << bad.output;
  bad = doe(common + "--seeds-of die_b.yaml:0");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("write FILE:N"), std::string::npos) << bad.output;
}

// A run whose response stands in for a measurement (a heap's column that stood, reported as 90 deg)
// is no value of that response: the surface leaves its point out, and the seeds' pooled scatter
// too. A two-parameter Monte Carlo calibration is read back from its journal with one seed of one
// point made a stand-in of an absurd value (5, where the fraction lies in 0..1): averaged in, it
// would lift that corner of the surface by about 2 and the pooled standard error about fivefold.
// Left out, the answer is the clean one's within one of its standard uncertainties (the same
// runs less one point of nine). A stand-in at four of the nine points leaves five for a quadratic
// of six coefficients: refused, saying so.
TEST_F(Analysis, CalibrationLeavesStandInsOutOfItsSurfaces) {
  // (the targets are met inside the box, at about 0.24 and 0.55, each known within 0.03)
  const std::string scene = write("mcs.yaml", "simulator: compaction.mc\nseed: 3\nscene:\n  height: 5 mm\n  walks: 1000\n  particle_pool: 20000\n");
  const std::string common = "calibrate " + scene + " --parameter wall_friction --low 0.05 --high 0.4 --parameter voidage --low 0.4 --high 0.6 "
                             "--response bottom_fraction --target 0.56 --response wall_pressure_mid --target 2.6e7 --seeds 2 --rounds 1 ";
  auto calibrate = [&](const fs::path& journal, const std::string& name) {
    const std::string json_path = (dir_ / name).string();
    const Result r = doe(common + "--journal " + journal.string() + " --json " + json_path);
    return std::make_pair(r, r.status == 0 ? nlohmann::json::parse(read(json_path)) : nlohmann::json());
  };
  const fs::path clean_journal = dir_ / "clean.jsonl";
  const auto [clean, answer] = calibrate(clean_journal, "clean.json");
  ASSERT_EQ(clean.status, 0) << clean.output;
  std::vector<nlohmann::json> lines;
  {
    std::istringstream in(read(clean_journal));
    for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  }
  // A copy of the journal in which the answer's runs `runs` (numbered as printed) give a stand-in of
  // 5 for bottom_fraction: at one seed each, or at every seed.
  auto doctor = [&](const std::string& name, const std::set<std::size_t>& runs, bool every_seed) {
    const fs::path path = dir_ / name;
    std::ofstream out(path);
    std::set<std::size_t> done;
    for (nlohmann::json line : lines) {
      const std::vector<double> x = {line["values"]["wall_friction"].get<double>(), line["values"]["voidage"].get<double>()};
      for (const std::size_t run : runs) {
        if (answer["runs"][run - 1]["values"].get<std::vector<double>>() != x || (!every_seed && done.contains(run))) continue;
        line["responses"]["bottom_fraction"] = 5.0;
        line["stand_ins"] = {"bottom_fraction"};
        done.insert(run);
      }
      out << line.dump() << '\n';
    }
    EXPECT_EQ(done, runs);
    return path;
  };
  const auto [read_back, result] = calibrate(doctor("one.jsonl", {2}, false), "one.json");
  ASSERT_EQ(read_back.status, 0) << read_back.output;
  EXPECT_NE(read_back.output.find("bottom_fraction's surface leaves out run 2 (a seed's value there a stand-in"), std::string::npos)
      << read_back.output;
  EXPECT_NE(read_back.output.find("[1 of 2 a stand-in]"), std::string::npos) << read_back.output;
  EXPECT_EQ(result["rounds"][0]["left_out"], nlohmann::json({{"bottom_fraction", {2}}}));
  EXPECT_EQ(result["runs"][1]["stand_ins"], nlohmann::json({1, 0}));
  EXPECT_GT(result["runs"][1]["spreads"][0].get<double>(), 2.0) << "the stand-in is in the point's mean and spread";
  double pooled = 0.0;
  int measured = 0;
  for (const auto& run : result["runs"]) {
    if (run["stand_ins"][0].get<int>() > 0) continue;
    pooled += std::pow(run["spreads"][0].get<double>(), 2);
    ++measured;
  }
  EXPECT_EQ(measured, static_cast<int>(result["runs"].size()) - 1);
  EXPECT_NEAR(result["responses"][0]["standard_error"].get<double>(), std::sqrt(pooled / measured / 2.0), 1e-12);
  for (std::size_t i = 0; i < 2; ++i) {
    std::cout << "answer " << i << ": " << answer["value"][i] << " +- " << answer["uncertainty"][i] << ", one point a stand-in: " << result["value"][i] << '\n';
    EXPECT_NEAR(result["value"][i].get<double>(), answer["value"][i].get<double>(), answer["uncertainty"][i].get<double>()) << i;
  }

  const Result too_few = doe(common + "--journal " + doctor("four.jsonl", {1, 2, 3, 4}, true).string());
  EXPECT_EQ(too_few.status, 1) << too_few.output;
  EXPECT_NE(too_few.output.find("bottom_fraction was measured at 5 of the box's 9 points, and its quadratic surface in 2 parameters has 6 "
                                "coefficients"),
            std::string::npos)
      << too_few.output;

  // A journal line whose stand-ins are not a list of names is refused, naming the line.
  const fs::path bad = dir_ / "bad.jsonl";
  {
    std::ofstream out(bad);
    nlohmann::json line = lines.front();
    line["stand_ins"] = "bottom_fraction";
    out << lines[1].dump() << '\n' << line.dump() << '\n';
  }
  const Result refused = doe(common + "--journal " + bad.string());
  EXPECT_EQ(refused.status, 1) << refused.output;
  EXPECT_NE(refused.output.find(bad.string() + ", line 2: key 'stand_ins': not a list of response names"), std::string::npos) << refused.output;
}

// The one-parameter bracket with a stand-in at an end (one seed of the high end's two giving an
// absurd -5 where the fraction lies in 0..1, on the side of the target the end lies on): the sign
// holds, so the target stays bracketed, but regula falsi on that value would put the next point
// near the other end. The next point must be the bracket's middle, and where the bracket stops
// there (--max-runs 2) the answer too, without an uncertainty drawn from the stand-in's spread.
TEST_F(Analysis, CalibrationBracketBisectsAtAStandIn) {
  const std::string scene = write("mcb.yaml", "simulator: compaction.mc\nseed: 7\nscene:\n  height: 5 mm\n  walks: 1000\n  particle_pool: 20000\n");
  const std::string common = "calibrate " + scene + " --parameter wall_friction --response bottom_fraction --target 0.6 --low 0.05 --high 0.6 --seeds 2 ";
  auto calibrate = [&](const fs::path& journal, int max_runs, const std::string& name) {
    const std::string json_path = (dir_ / name).string();
    const Result r = doe(common + fmt::format("--max-runs {} --journal {} --json {}", max_runs, journal.string(), json_path));
    return std::make_pair(r, r.status == 0 ? nlohmann::json::parse(read(json_path)) : nlohmann::json());
  };
  const fs::path clean_journal = dir_ / "bracket_clean.jsonl";
  const auto [clean, answer] = calibrate(clean_journal, 3, "bracket_clean.json");
  ASSERT_EQ(clean.status, 0) << clean.output;
  ASSERT_EQ(answer["runs"].size(), 3u);
  const double middle = 0.5 * (0.05 + 0.6);
  ASSERT_GT(std::abs(answer["runs"][2]["value"].get<double>() - middle), 0.01) << "regula falsi's point must differ from the middle";
  EXPECT_EQ(answer["estimate"], "interpolated");
  const fs::path doctored = dir_ / "bracket_stand_in.jsonl";
  {
    std::ofstream out(doctored);
    std::istringstream in(read(clean_journal));
    bool done = false;
    for (std::string text; std::getline(in, text);) {
      nlohmann::json line = nlohmann::json::parse(text);
      if (!done && line["values"]["wall_friction"].get<double>() == 0.6) {
        line["responses"]["bottom_fraction"] = -5.0;
        line["stand_ins"] = {"bottom_fraction"};
        done = true;
      }
      out << line.dump() << '\n';
    }
    ASSERT_TRUE(done);
  }
  const auto [third, result] = calibrate(doctored, 3, "bracket_third.json");
  ASSERT_EQ(third.status, 0) << third.output;
  EXPECT_EQ(result["runs"][1]["stand_ins"].get<int>(), 1);
  EXPECT_LT(result["runs"][1]["response"].get<double>(), -2.0) << "the stand-in is in the point's mean";
  EXPECT_EQ(result["runs"][2]["value"].get<double>(), middle);
  const auto [two, stopped] = calibrate(doctored, 2, "bracket_two.json");
  ASSERT_EQ(two.status, 0) << two.output;
  EXPECT_EQ(stopped["value"].get<double>(), middle);
  EXPECT_EQ(stopped["estimate"], "bracket middle");
  EXPECT_FALSE(stopped.contains("uncertainty")) << stopped;
  EXPECT_NE(two.output.find("an end of the bracket holds a stand-in for bottom_fraction: the answer is the bracket's middle"), std::string::npos)
      << two.output;
}

// The surface calibration's runs side by side give the same points as one after another (the
// Monte Carlo engine with few walks, two seeds a point); its uncertainty is finite.
TEST_F(Analysis, CalibrateSurfaceRunsSideBySideGiveTheSameAnswer) {
  const std::string scene = write("mc2.yaml",
                                  "simulator: compaction.mc\nseed: 3\nscene:\n  height: 5 mm\n  walks: 1000\n  particle_pool: 20000\n");
  auto calibrate = [&](int jobs) {
    const std::string json_path = (dir_ / fmt::format("surface{}.json", jobs)).string();
    const Result r = doe(fmt::format("calibrate {} --parameter wall_friction --low 0.05 --high 0.4 --parameter voidage --low 0.4 --high 0.6 "
                                     "--response bottom_fraction --target 0.7 --response lateral_spread_diameters --target 3 --seeds 2 "
                                     "--rounds 1 --jobs {} --json {}",
                                     scene, jobs, json_path));
    EXPECT_EQ(r.status, 0) << r.output;
    return nlohmann::json::parse(read(json_path));
  };
  const nlohmann::json one = calibrate(1), three = calibrate(3);
  EXPECT_EQ(one["runs"], three["runs"]);
  EXPECT_EQ(one["value"], three["value"]);
  EXPECT_EQ(one["runs"].size(), 10u);  // nine design points and the check
  EXPECT_GT(one["runs"][0]["spreads"][0].get<double>(), 0.0) << "the seeds must differ for the test to mean anything";
  EXPECT_TRUE(one["uncertainty"][0].is_number() && one["uncertainty"][1].is_number()) << one["uncertainty"];
}

}  // namespace
