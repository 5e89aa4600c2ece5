// The report with hostile labels: text from a plan, a table or a results file is drawn as
// written and never runs as a command, in gnuplot, Markdown or HTML.

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "temp_dir.hpp"

#include "ptdoe/reports/document.hpp"
#include "ptdoe/reports/gnuplot.hpp"
#include "ptdoe/reports/report.hpp"

namespace ptdoe::reports {
namespace {
namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// How gnuplot's SVG terminal writes text: & and < as entities, the rest as it is.
std::string as_svg_text(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else out += c;
  }
  return out;
}

class HostileReport : public ::testing::Test {
 protected:
  // A shell command that leaves a file named `marker` in the test folder if anything runs it.
  std::string touch(const std::string& marker) const { return "touch " + (dir_ / marker).string(); }
  const ptdoe::testing::TempDir temp_{"ptdoe_report"};
  const fs::path dir_ = temp_.path();
};

// A 3 x 3 full factorial (both columns of the "array"), two factors and three responses whose
// names, units and the title carry every kind of text an interpreter might act on.
stats::AnalysisInput hostile_input(const std::vector<std::string>& names, const std::vector<std::string>& units,
                                   const std::string& factor_name, const std::string& factor_unit) {
  stats::AnalysisInput in;
  in.factor_names = {factor_name, "B"};
  in.factor_units = {factor_unit, "-"};
  in.level_values = {{1, 2, 3}, {10, 20, 30}};
  in.column_levels = {3, 3};
  in.factor_columns = {0, 1};
  in.interactions = {{0, 1, {}}};
  in.factor_values.resize(9, 2);
  for (int r = 0; r < 9; ++r) {
    in.array_levels.push_back({r / 3, r % 3});
    in.trial.push_back(r + 1);
    in.row.push_back(r);
    in.factor_values(r, 0) = in.level_values[0][static_cast<std::size_t>(r / 3)];
    in.factor_values(r, 1) = in.level_values[1][static_cast<std::size_t>(r % 3)];
  }
  for (std::size_t k = 0; k < names.size(); ++k) {
    stats::AnalysisInput::Response response{names[k], units[k], k == 0 ? "smaller" : "larger", {}, {factor_name, "B"}};
    for (int r = 0; r < 9; ++r) response.values.push_back(1.0 + (r / 3) * (1.0 + k) + 0.3 * (r % 3) + 0.05 * ((r * 7) % 5));
    in.responses.push_back(response);
  }
  return in;
}

TEST_F(HostileReport, LabelsAreDrawnAsWrittenAndNothingRuns) {
  const std::string backquote = "a`" + touch("backquote") + "`";
  const std::string dollar = "b$(" + touch("dollar") + ")";
  const std::string quotes = "c'q\"d\\e'' \\\" \\' end\\";
  const std::string newline = "line\nsystem('" + touch("newline") + "')\nEOD\n!" + touch("bang");
  const std::string non_ascii = "µm² é 漢字 <script>alert(1)</script> & *bold* [x](javascript:y) | #h";
  const std::string macro = "m @" + std::string("GPVAL_PWD") + " \\n %s";
  const std::vector<std::string> names = {backquote, dollar + " " + quotes, newline + " " + non_ascii};
  const std::vector<std::string> units = {"u`" + touch("unit") + "`", "'$(" + touch("unit2") + ")", macro};
  stats::AnalysisInput in = hostile_input(names, units, "A'\"`" + touch("factor") + "`", "mm`" + touch("factor_unit") + "`");
  const stats::Analysis analysis = stats::analyse(in);
  ReportInput input;
  input.title = "t`" + touch("title") + "` $(" + touch("title2") + ") " + non_ascii;
  input.simulator = "sim";
  input.array = "full factorial";
  input.source = "s`" + touch("source") + "`";
  input.analysis = &analysis;
  input.height_maps.push_back({"map `" + touch("map") + "`", 3, 3, 1e-6, {1e-6, 2e-6, 3e-6, 4e-6, 5e-6, 6e-6, 7e-6, 8e-6, 9e-6}});
  const fs::path out = dir_ / "out dir 'quoted' `x` $(y)";
  const ReportFiles files = write_report(input, out);

  // Nothing ran: no marker file anywhere in the test folder.
  for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
    EXPECT_FALSE(entry.is_regular_file() && entry.path().parent_path() == dir_) << "a command ran: " << entry.path();
  }
  // Every plot was drawn (gnuplot stops at the first error, so a broken literal loses plots).
  int svgs = 0;
  for (const auto& entry : fs::directory_iterator(out / "plots")) svgs += entry.path().extension() == ".svg";
  EXPECT_EQ(svgs, files.figures);
  EXPECT_EQ(files.figures, 1 + 3 * 5);  // the height map; per response contributions, residuals, means, S/N, interaction
  // The labels appear in the plots as written (control characters shown as spaces).
  std::string svg_text;
  for (const auto& entry : fs::directory_iterator(out / "plots")) {
    if (entry.path().extension() == ".svg") svg_text += read(entry.path());
  }
  EXPECT_NE(svg_text.find(as_svg_text("mean of " + backquote)), std::string::npos);
  EXPECT_NE(svg_text.find(as_svg_text("mean of " + dollar + " " + quotes)), std::string::npos);
  std::string flattened = newline + " " + non_ascii;
  for (char& c : flattened) c = c == '\n' ? ' ' : c;
  EXPECT_NE(svg_text.find(as_svg_text("mean of " + flattened)), std::string::npos);
  EXPECT_NE(svg_text.find(as_svg_text(units[2])), std::string::npos) << "a macro or escape was expanded";
  EXPECT_EQ(svg_text.find("<script"), std::string::npos);
  // HTML: every label escaped, the page's only scripts none.
  const std::string html = read(files.html);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt; &amp; *bold*"), std::string::npos);
  EXPECT_NE(html.find("c&#39;q&quot;d\\e"), std::string::npos);
  // Markdown: no raw HTML, no emphasis, link or table cell opened by a label, one line per row.
  const std::string md = read(files.markdown);
  EXPECT_EQ(md.find("<script"), std::string::npos);
  EXPECT_EQ(md.find("[x](javascript"), std::string::npos);
  EXPECT_NE(md.find("&lt;script&gt;alert(1)&lt;/script&gt; &amp; \\*bold\\* \\[x\\](javascript:y) \\| #h"), std::string::npos);
  EXPECT_EQ(md.find("\nEOD"), std::string::npos);
  EXPECT_EQ(md.find("\nsystem("), std::string::npos);
}

TEST(GnuplotLiteral, SingleQuotedWithQuotesJoinedInAndControlsAsSpaces) {
  EXPECT_EQ(gnuplot_literal("a`b`"), "'a`b`'");
  EXPECT_EQ(gnuplot_literal("it's"), "'it'.\"'\".'s'");
  EXPECT_EQ(gnuplot_literal("a\nb\rc\td"), "'a b c d'");
  EXPECT_EQ(gnuplot_literal("back\\"), "'back\\'");
  EXPECT_EQ(gnuplot_literal(""), "''");
}

TEST(FileSlug, SafeBoundedAndDistinctForLongLabels) {
  EXPECT_EQ(file_slug("a b/../c"), "a_b____c");
  EXPECT_EQ(file_slug("µ"), "__");
  const std::string long_a = std::string(200, 'x') + "a", long_b = std::string(200, 'x') + "b";
  EXPECT_LE(file_slug(long_a).size(), 80u);
  EXPECT_NE(file_slug(long_a), file_slug(long_b));
}

// Two responses whose names differ only in punctuation get a plot file each.
TEST_F(HostileReport, LabelsWithTheSameSlugGetTheirOwnPlots) {
  stats::AnalysisInput in = hostile_input({"a b", "a_b", "a-b"}, {"-", "-", "-"}, "A", "mm");
  const stats::Analysis analysis = stats::analyse(in);
  ReportInput input;
  input.title = "slugs";
  input.analysis = &analysis;
  const ReportFiles files = write_report(input, dir_ / "out");
  int svgs = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "out" / "plots")) svgs += entry.path().extension() == ".svg";
  EXPECT_EQ(svgs, files.figures);
  EXPECT_EQ(files.figures, 3 * 5);
}

// The page reads well: every axis carries its quantity and unit and no label leaks from one plot
// into the next (the height map's "x [um]" once reached the contribution chart); the main effects
// drawn in panels of an interaction plot's size, two to a row; the height map in a perceptually
// uniform colour map (viridis runs from dark violet, #440154, to yellow, #fde725; the rainbow it
// replaced has neither); a navigation bar linking every section to an anchor that exists; no script.
TEST_F(HostileReport, PlotsAreLabelledAndThePageNavigable) {
  stats::AnalysisInput in = hostile_input({"R1", "R2"}, {"mm", "N"}, "A", "mm");
  const stats::Analysis analysis = stats::analyse(in);
  ReportInput input;
  input.title = "layout";
  input.analysis = &analysis;
  input.height_maps.push_back({"map", 3, 3, 1e-6, {1e-6, 2e-6, 3e-6, 4e-6, 5e-6, 6e-6, 7e-6, 8e-6, 9e-6}});
  const ReportFiles files = write_report(input, dir_ / "out");
  const fs::path plots = dir_ / "out" / "plots";
  for (const std::string response : {"R1", "R2"}) {
    SCOPED_TRACE(response);
    const std::string unit = response == "R1" ? "mm" : "N";
    const std::string contributions = read(plots / (response + "_contributions.svg"));
    EXPECT_EQ(contributions.find("x [um]"), std::string::npos);
    EXPECT_NE(contributions.find("share of the total sum of squares (%)"), std::string::npos);
    const std::string residuals = read(plots / (response + "_residuals.svg"));
    EXPECT_NE(residuals.find("fitted " + response + " [" + unit + "]"), std::string::npos);
    EXPECT_NE(residuals.find("residual [" + unit + "]"), std::string::npos);
    const std::string means = read(plots / (response + "_main_means.svg"));
    EXPECT_NE(means.find("width=\"960\" height=\"370\""), std::string::npos) << means.substr(0, 400);
    EXPECT_NE(means.find("A [mm]"), std::string::npos);
    EXPECT_NE(means.find("B [-]"), std::string::npos);
    const std::string interaction = read(plots / (response + "_interaction_A_B.svg"));
    EXPECT_NE(interaction.find("mean of " + response + " [" + unit + "]"), std::string::npos);
  }
  // The colour box's colours, as gnuplot's SVG writes them (rgb( 68,   1,  84)): some within 8 of
  // each of viridis's ends (the box samples the map in steps: here its last is rgb(248, 230, 38)).
  const std::string map = read(plots / "height_map_map.svg");
  const std::regex colour(R"(rgb\(\s*(\d+),\s*(\d+),\s*(\d+)\))");
  bool dark = false, bright = false;
  for (auto it = std::sregex_iterator(map.begin(), map.end(), colour); it != std::sregex_iterator(); ++it) {
    const int r = std::stoi((*it)[1]), g = std::stoi((*it)[2]), b = std::stoi((*it)[3]);
    dark = dark || (std::abs(r - 68) <= 8 && std::abs(g - 1) <= 8 && std::abs(b - 84) <= 8);
    bright = bright || (std::abs(r - 253) <= 8 && std::abs(g - 231) <= 8 && std::abs(b - 37) <= 8);
  }
  EXPECT_TRUE(dark);
  EXPECT_TRUE(bright);
  const std::string html = read(files.html);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  const auto nav_start = html.find("<nav>"), nav_end = html.find("</nav>");
  ASSERT_NE(nav_start, std::string::npos);
  const std::string nav = html.substr(nav_start, nav_end - nav_start);
  int links = 0;
  for (std::size_t at = nav.find("href=\"#"); at != std::string::npos; at = nav.find("href=\"#", at + 1)) {
    const std::string anchor = nav.substr(at + 7, nav.find('"', at + 7) - at - 7);
    EXPECT_NE(html.find("<h2 id=\"" + anchor + "\">"), std::string::npos) << anchor;
    ++links;
  }
  EXPECT_EQ(links, 6);  // summary, design, optimum, R1, R2, height maps
  for (const std::string section : {">Summary<", ">R1<", ">R2<", ">Layer height maps<"}) EXPECT_NE(nav.find(section), std::string::npos) << section;
}

// Long tables fold behind a checkbox (no script) and print unfolded; short ones stay open.
TEST(DocumentLayout, LongTablesFoldAndShortOnesDoNot) {
  Document doc;
  doc.heading(2, "Long");
  doc.table({"k"}, std::vector<std::vector<std::string>>(13, {"1"}));
  doc.heading(2, "Short");
  doc.table({"k"}, std::vector<std::vector<std::string>>(12, {"1"}));
  const std::string html = doc.html("t", ".");
  const auto fold = html.find("class=\"folded\"");
  ASSERT_NE(fold, std::string::npos);
  EXPECT_EQ(html.find("class=\"folded\"", fold + 1), std::string::npos);  // the short one is not folded
  EXPECT_LT(html.find("13 rows"), html.find("id=\"section-2\""));
  EXPECT_NE(html.find("@media print{nav,.fold+label{display:none}.folded{display:block!important}"), std::string::npos);
}

}  // namespace
}  // namespace ptdoe::reports
