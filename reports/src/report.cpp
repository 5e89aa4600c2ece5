#include "ptdoe/reports/report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include <boost/math/distributions/normal.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "ptdoe/reports/document.hpp"
#include "ptdoe/reports/gnuplot.hpp"
#include "ptdoe/stats/summary.hpp"
#include "ptdoe/stats/text.hpp"

namespace ptdoe::reports {
namespace fs = std::filesystem;
namespace {

std::string num(double v, int digits = 5) { return std::isfinite(v) ? fmt::format("{:.{}g}", v, digits) : ""; }

// A gnuplot script drawing every plot of the report into SVG files.
class PlotScript {
 public:
  PlotScript() {
    text_ << "set terminal svg size 960,320 dynamic noenhanced font 'DejaVu Sans,11' background rgb 'white'\n"
             "set grid\nset key noautotitle\nset style line 1 lc rgb '#1f4e9a' lw 2 pt 7 ps 0.8\n"
             // Reference lines (grand mean, zero, fits): orange and dashed, apart from the grey grid.
             "set style line 2 lc rgb '#d95f02' lw 1.5 dt 2\n"
             // A perceptually uniform colour map (viridis, sampled at nine points) for maps and fields.
             "set palette defined (0 '#440154', 1 '#472d7b', 2 '#3b528b', 3 '#2c728e', 4 '#21918c', 5 '#28ae80', 6 '#5ec962', "
             "7 '#addc30', 8 '#fde725')\n";
  }
  // Starts a plot written to plots/NAME.svg (NAME made file-safe and unique: two labels that
  // differ only in punctuation get two files); returns the relative path.
  std::string begin(const std::string& name, int width = 960, int height = 320) {
    const std::string stem = file_slug(name);
    std::string unique = stem;
    for (int k = 2; !files_.insert(unique).second; ++k) unique = fmt::format("{}_{}", stem, k);
    const std::string path = "plots/" + unique + ".svg";
    text_ << fmt::format("set terminal svg size {},{} dynamic noenhanced font 'DejaVu Sans,11' background rgb 'white'\n", width, height);
    text_ << "set output '" << path << "'\n";
    return path;
  }
  std::string block(const std::vector<std::vector<std::string>>& rows) {
    const std::string name = fmt::format("$d{}", blocks_++);
    text_ << name << " << EOD\n";
    for (const auto& r : rows) {
      for (std::size_t c = 0; c < r.size(); ++c) text_ << (c ? " " : "") << r[c];
      text_ << "\n";
    }
    text_ << "EOD\n";
    return name;
  }
  std::ostringstream& raw() { return text_; }
  void finish() { text_ << "unset output\n"; }
  std::string str() const { return text_.str(); }

 private:
  std::ostringstream text_;
  int blocks_ = 0;
  std::set<std::string> files_;
};

// Every label reaches gnuplot as a literal it reads back verbatim (never as data or code).
std::string quoted(const std::string& text) { return gnuplot_literal(text); }

std::string level_label(double v) { return quoted(fmt::format("{}", v)); }

// `set xtics` placing each label at 1, 2, ... (or 0, 1, ... from `first`).
std::string xtics(const std::vector<std::string>& labels, int first = 1) {
  std::vector<std::string> items;
  for (std::size_t i = 0; i < labels.size(); ++i) items.push_back(fmt::format("{} {}", quoted(labels[i]), static_cast<int>(i) + first));
  return fmt::format("set xtics ({})\n", fmt::join(items, ", "));
}

std::string main_effects(PlotScript& plot, const std::string& name, const std::vector<stats::LevelTable>& tables, double grand,
                         const std::string& ylabel, const stats::AnalysisInput& in) {
  // One panel per factor, about the size of an interaction plot, two to a row.
  const std::size_t columns = std::min<std::size_t>(2, std::max<std::size_t>(1, tables.size()));
  const std::size_t rows_of_panels = (tables.size() + columns - 1) / columns;
  const std::string path = plot.begin(name, static_cast<int>(480 * columns), static_cast<int>(340 * rows_of_panels + 30));
  auto& s = plot.raw();
  s << fmt::format("set multiplot layout {},{} title {}\nset ylabel {}\n", rows_of_panels, columns, quoted(ylabel), quoted(ylabel));
  double lo = grand, hi = grand;
  for (const auto& t : tables) {
    for (double m : t.means) {
      lo = std::min(lo, m);
      hi = std::max(hi, m);
    }
  }
  const double pad = (hi - lo) * 0.1 + 1e-12;
  s << fmt::format("set yrange [{}:{}]\n", lo - pad, hi + pad);
  for (std::size_t f = 0; f < tables.size(); ++f) {
    std::vector<std::vector<std::string>> rows;
    for (std::size_t l = 0; l < tables[f].means.size(); ++l) {
      rows.push_back({std::to_string(l + 1), fmt::format("{:.10g}", tables[f].means[l])});
    }
    std::vector<std::string> labels;
    for (double v : tables[f].level_values) labels.push_back(fmt::format("{}", v));
    const std::string data = plot.block(rows);
    s << fmt::format("set xlabel {}\nset xrange [0.5:{}]\n", quoted(in.factor_names[f] + " [" + in.factor_units[f] + "]"),
                     tables[f].means.size() + 0.5);
    s << xtics(labels);
    s << fmt::format("plot {} using 1:2 with linespoints ls 1, {} with lines ls 2\n", data, grand);
  }
  s << "unset multiplot\nset xrange [*:*]\nset yrange [*:*]\nunset xlabel\nunset ylabel\nset xtics autofreq\n";
  return path;
}

// A confirmation run's departure from the regression's prediction, in percent of it (none where
// there is no prediction, or it is 0).
std::optional<double> percent_deviation(const Confirmation& c, const std::string& response, double simulated) {
  const auto p = c.predicted.find(response);
  if (p == c.predicted.end() || p->second == 0.0) return std::nullopt;
  return 100.0 * (simulated - p->second) / p->second;
}

// A response table: the mean of each level of each factor, with Delta and Rank.
void level_table(Document& doc, const std::vector<stats::LevelTable>& tables) {
  std::vector<std::string> header = {"Level"};
  std::size_t levels = 0;
  for (const auto& t : tables) {
    header.push_back(t.factor);
    levels = std::max(levels, t.means.size());
  }
  std::vector<std::vector<std::string>> rows;
  for (std::size_t l = 0; l < levels; ++l) {
    std::vector<std::string> row = {std::to_string(l + 1)};
    for (const auto& t : tables) row.push_back(l < t.means.size() ? num(t.means[l]) : "");
    rows.push_back(row);
  }
  std::vector<std::string> delta = {"Delta"}, rank = {"Rank"};
  for (const auto& t : tables) {
    delta.push_back(num(t.delta));
    rank.push_back(t.rank > 0 ? std::to_string(t.rank) : "-");
  }
  rows.push_back(delta);
  rows.push_back(rank);
  doc.table(header, rows);
}

}  // namespace

ReportFiles write_report(const ReportInput& input, const fs::path& out_dir) {
  const stats::Analysis& a = *input.analysis;
  const stats::AnalysisInput& in = a.input;
  fs::create_directories(out_dir / "plots");
  Document doc;
  PlotScript plot;

  doc.heading(1, "Optimum-parameter report: " + input.title);
  doc.paragraph(fmt::format("Simulator {}, array {}, {} observations, data from {}.", input.simulator, input.array,
                            in.trial.size(), input.source));
  for (const auto& w : a.warnings) {
    if (w.starts_with("the design is not estimable")) doc.paragraph("Warning: " + w);
  }

  // The answer first: what matters, the optimum, how well the model fits, and where it is weak.
  {
    const auto summaries = stats::summarise(a);
    if (!summaries.empty()) {
      doc.heading(2, "Summary");
      std::vector<std::vector<std::string>> rows;
      std::vector<std::string> warnings;
      for (const auto& r : summaries) {
        std::vector<std::string> matters;
        for (const auto& f : r.dominant) {
          const std::string interval = f.contribution_interval.valid()
                                           ? fmt::format("95 % interval {:.0f}-{:.0f} %, ", f.contribution_interval.low, f.contribution_interval.high)
                                           : "";
          matters.push_back(std::isfinite(f.p) ? fmt::format("{} {:.0f} % ({}p = {:.2g}, {})", f.name, f.contribution_pct, interval, f.p, f.verdict)
                                               : fmt::format("{} {:.0f} % ({}{})", f.name, f.contribution_pct, interval, f.verdict));
        }
        rows.push_back({r.name + " [" + r.unit + "]", r.goal, fmt::format("{}", fmt::join(matters, "; ")), r.optimum,
                        r.has_prediction ? num(r.predicted) : "",
                        r.has_regression ? fmt::format("{:.0f} % ({:.0f} %)", 100.0 * r.r2, 100.0 * r.r2_adj) : "",
                        r.has_regression ? fmt::format("{:.0f} %", r.error_pct) : "",
                        (r.has_prediction && r.interval.valid() ? num(r.interval.low) + " to " + num(r.interval.high) + " (" + r.interval_kind + ")" : "") +
                            (r.has_additive ? "; additive model " + num(r.additive_predicted) +
                                                  (r.additive_interval.valid() ? ", " + num(r.additive_interval.low) + " to " + num(r.additive_interval.high) : "")
                                            : "")});
        warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
      }
      doc.table({"response", "goal", "what matters (share of the variation, its 95 % interval, its p, verdict)", "optimum", "predicted",
                 "R² (adjusted)", "error", "95 % interval of the prediction"},
                rows);
      for (const auto& w : warnings) doc.paragraph("Warning: " + w);
      if (warnings.empty()) doc.paragraph("No warning: every model fits well and names a significant factor.");
      // The answer across the responses, and whether the engine has confirmed the optima.
      for (const auto& w : a.weighted_means) {
        if (!w.optimum.available) continue;
        std::vector<std::string> levels;
        for (std::size_t f = 0; f < in.factor_names.size() && f < w.optimum.values.size(); ++f) {
          levels.push_back(stats::with_unit(in.factor_names[f], w.optimum.values[f], in.factor_units[f]));
        }
        std::vector<std::string> weighted;
        for (std::size_t c = 0; c < w.criteria.size() && c < w.fit.weights.size(); ++c) weighted.push_back(fmt::format("{:.2f} ({})", w.fit.weights[c], w.criteria[c]));
        doc.paragraph(fmt::format("Across the responses (the weighted mean of the normalised criteria, {}, that a straight line in {} "
                                  "explains best, R² {:.2f}): {}.",
                                  fmt::join(weighted, " + "), w.against, w.fit.line.r2, fmt::join(levels, ", ")));
      }
      if (!input.confirmations.empty()) {
        double worst = 0.0;
        std::string worst_what;
        for (const auto& c : input.confirmations) {
          for (const auto& [name, simulated] : c.simulated) {
            const auto deviation = percent_deviation(c, name, simulated);
            if (deviation && std::abs(*deviation) > std::abs(worst)) worst = *deviation, worst_what = c.label + ", " + name;
          }
        }
        doc.paragraph(worst_what.empty()
                          ? fmt::format("Confirmation runs: {} point(s), in the section below.", input.confirmations.size())
                          : fmt::format("Confirmation runs: {} point(s), in the section below; the largest departure from the "
                                        "regression's prediction is {:+.1f} % ({}).",
                                        input.confirmations.size(), worst, worst_what));
      } else if (!input.run_dir.empty()) {
        doc.paragraph("No confirmation runs yet: `doe confirm " + input.run_dir +
                      "` runs the engine at each response's optimum and adds the results to this report.");
      } else {
        doc.paragraph("No confirmation runs: the data come from a table; run the plan (`doe run`) and then `doe confirm DIR` to check the "
                      "optima on the engine.");
      }
    }
  }

  // The design with every observation.
  {
    doc.heading(2, "Design and results");
    std::vector<std::string> header = {"trial"};
    for (std::size_t f = 0; f < in.factor_names.size(); ++f) header.push_back(in.factor_names[f] + " [" + in.factor_units[f] + "]");
    for (const auto& r : in.responses) header.push_back(r.name + " [" + r.unit + "]");
    std::vector<std::vector<std::string>> rows;
    for (std::size_t i = 0; i < in.trial.size(); ++i) {
      std::vector<std::string> row = {std::to_string(in.trial[i])};
      for (Eigen::Index f = 0; f < in.factor_values.cols(); ++f) row.push_back(num(in.factor_values(static_cast<Eigen::Index>(i), f)));
      for (const auto& r : in.responses) row.push_back(num(r.values[i]));
      rows.push_back(row);
    }
    doc.table(header, rows);
  }

  // The optimum of every response in one table.
  {
    doc.heading(2, "Optimum levels");
    std::vector<std::string> header = {"response", "goal", "basis"};
    for (const auto& name : in.factor_names) header.push_back(name);
    header.push_back("predicted (additive)");
    header.push_back("predicted (regression)");
    header.push_back("95 % confidence interval (additive)");
    header.push_back("95 % prediction interval (regression)");
    auto interval = [](const stats::Interval& i) { return i.valid() ? num(i.low) + " to " + num(i.high) : std::string(); };
    std::vector<std::vector<std::string>> rows;
    for (const auto& r : a.responses) {
      if (!r.optimum.available) continue;
      std::vector<std::string> row = {r.name + " [" + r.unit + "]", r.goal, r.optimum.basis};
      for (double v : r.optimum.values) row.push_back(std::isnan(v) ? "not estimable" : num(v));
      row.push_back(num(r.optimum.predicted_additive));
      row.push_back(r.optimum.predicted_regression ? num(*r.optimum.predicted_regression) : "");
      row.push_back(interval(r.optimum.additive_interval));
      row.push_back(interval(r.optimum.regression_interval));
      rows.push_back(row);
    }
    for (const auto& w : a.weighted_means) {
      std::vector<std::string> row = {"weighted mean (" + w.against + " fit)", "smaller", "mean"};
      for (double v : w.optimum.values) row.push_back(std::isnan(v) ? "not estimable" : num(v));
      row.push_back(num(w.optimum.predicted_additive));
      row.push_back("");
      row.push_back("");
      row.push_back("");
      rows.push_back(row);
    }
    if (rows.empty()) doc.paragraph("No response has a goal (smaller, larger or nominal), so no optimum is sought.");
    else doc.table(header, rows);
  }

  if (!input.confirmations.empty()) {
    doc.heading(2, "Confirmation runs");
    doc.paragraph("The engine run at each point (a replicated plan's once per replicate, on that replicate's seed, the mean of the runs "
                  "shown); deviation = (simulated - predicted) / predicted, with the regression prediction.");
    std::vector<std::string> header = {"point"};
    for (const auto& name : in.factor_names) header.push_back(name);
    for (const char* name : {"response", "predicted", "simulated", "deviation"}) header.push_back(name);
    std::vector<std::vector<std::string>> rows;
    for (const auto& c : input.confirmations) {
      for (const auto& [name, simulated] : c.simulated) {
        std::vector<std::string> row = {c.runs > 1 ? fmt::format("{} (mean of {})", c.label, c.runs) : c.label};
        for (double v : c.factor_values) row.push_back(num(v));
        const auto p = c.predicted.find(name);
        row.push_back(name);
        row.push_back(p == c.predicted.end() ? "" : num(p->second));
        row.push_back(num(simulated));
        const auto deviation = percent_deviation(c, name, simulated);
        row.push_back(deviation ? fmt::format("{:+.2f}%", *deviation) : "");
        rows.push_back(row);
      }
      if (c.simulated.empty()) {
        std::vector<std::string> row = {c.label};
        for (double v : c.factor_values) row.push_back(num(v));
        row.insert(row.end(), {"", "", c.status, ""});
        rows.push_back(row);
      }
    }
    doc.table(header, rows);
  }

  if (!input.height_maps.empty()) {
    doc.heading(2, "Layer height maps");
    doc.paragraph("Height of the layer's surface above the substrate (um) over the sample, seen from above; the blade moved along +x.");
    for (const auto& m : input.height_maps) {
      const double width_um = static_cast<double>(m.columns - 1) * m.step * 1e6, depth_um = static_cast<double>(m.rows - 1) * m.step * 1e6;
      const int pixels_y = std::clamp(static_cast<int>(860.0 * depth_um / std::max(width_um, 1e-9)) + 90, 200, 900);
      const std::string path = plot.begin("height_map_" + m.label, 960, pixels_y);
      std::vector<std::vector<std::string>> rows;
      for (std::size_t j = 0; j < m.rows; ++j) {
        for (std::size_t i = 0; i < m.columns; ++i) {
          rows.push_back({num(static_cast<double>(i) * m.step * 1e6 - 0.5 * width_um, 6), num(static_cast<double>(j) * m.step * 1e6 - 0.5 * depth_um, 6),
                          num(m.values[j * m.columns + i] * 1e6, 4)});
        }
      }
      const std::string data = plot.block(rows);
      plot.raw() << "set size ratio -1\nset xlabel 'x [um]'\nset ylabel 'y [um]'\nset cblabel 'height [um]'\n"
                 << "unset grid\nset autoscale fix\nplot " << data << " using 1:2:3 with image\n"
                 << "set size noratio\nset grid\nunset cblabel\nunset xlabel\nunset ylabel\nset autoscale\n";
      doc.figure(path, "Height map: " + m.label);
    }
  }

  if (!input.point_fields.empty()) {
    doc.heading(2, "Fields");
    doc.paragraph("Fields the engine stored for the best and the worst trial, over the sample (mm), each point coloured by its value.");
    for (const auto& f : input.point_fields) {
      const std::string path = plot.begin("field_" + f.label, 900, 760);
      std::vector<std::vector<std::string>> rows;
      for (std::size_t k = 0; k + 2 < f.values.size(); k += 3) {
        rows.push_back({num(f.values[k] * 1e3, 6), num(f.values[k + 1] * 1e3, 6), num(f.values[k + 2], 4)});
      }
      const std::string data = plot.block(rows);
      plot.raw() << "set size ratio -1\nset offsets graph 0.04, graph 0.04, graph 0.04, graph 0.04\nset xlabel 'x [mm]'\n"
                 << "set ylabel 'y [mm]'\nset cblabel " << gnuplot_literal(f.quantity) << "\nplot " << data
                 << " using 1:2:3 with points pt 7 ps 1.6 palette notitle\nset size noratio\nset offsets 0, 0, 0, 0\nunset cblabel\nunset xlabel\nunset ylabel\n";
      doc.figure(path, "Field: " + f.label);
    }
  }

  for (const auto& r : a.responses) {
    doc.heading(2, fmt::format("{} [{}], goal {}", r.name, r.unit, r.goal));
    for (const auto& w : r.warnings) doc.paragraph("Warning: " + w);
    if (r.skipped) continue;
    const double grand = std::accumulate(r.values.begin(), r.values.end(), 0.0) / static_cast<double>(r.values.size());
    if (r.regression) {
      const auto& g = *r.regression;
      doc.heading(3, stats::regression_heading(r));
      std::vector<std::vector<std::string>> rows;
      auto add = [&](const stats::AnovaRow& x, bool tested, const stats::Interval& share) {
        rows.push_back({x.name, std::to_string(x.dof), num(x.seq_ss, 6), fmt::format("{:.2f}%", x.contribution_pct),
                        tested || x.name == "Error" ? num(x.adj_ss, 6) : "", tested || x.name == "Error" ? num(x.adj_ms, 6) : "",
                        tested ? num(x.f, 4) : "", tested ? num(x.p, 3) : "",
                        share.valid() ? fmt::format("{:.1f} to {:.1f}%", share.low, share.high) : ""});
      };
      add(g.regression, std::isfinite(g.regression.f), {});
      for (std::size_t k = 0; k < g.terms.size(); ++k) {
        add(g.terms[k], std::isfinite(g.terms[k].f), k < g.contribution_intervals.size() ? g.contribution_intervals[k] : stats::Interval{});
      }
      add(g.error, false, {});
      add(g.total, false, {});
      doc.table({"Source", "DF", "Seq SS", "Contribution", "Adj SS", "Adj MS", "F", "P", "Contribution, 95 % interval"}, rows);
      doc.paragraph(fmt::format("Regression equation: {}.  S = {}, R-sq = {:.2f}%, R-sq(adj) = {:.2f}%.", r.equation, num(g.s),
                                100.0 * g.r2, 100.0 * g.r2_adj));
      if (r.replicates) doc.paragraph(stats::replicate_scatter_text(*r.replicates, r.unit));
      // Contribution bars.
      {
        const std::string path = plot.begin(r.name + "_contributions", 760, 320);
        std::vector<std::vector<std::string>> data, bars;
        std::vector<std::string> labels;
        for (std::size_t k = 0; k < g.terms.size(); ++k) {
          data.push_back({fmt::format("{}", data.size()), fmt::format("{:.10g}", g.terms[k].contribution_pct)});
          labels.push_back(g.terms[k].name);
          if (k < g.contribution_intervals.size() && g.contribution_intervals[k].valid()) {
            const auto& ci = g.contribution_intervals[k];
            bars.push_back({data.back()[0], data.back()[1], fmt::format("{:.10g}", ci.low), fmt::format("{:.10g}", ci.high)});
          }
        }
        data.push_back({fmt::format("{}", data.size()), fmt::format("{:.10g}", g.error.contribution_pct)});
        labels.push_back("Error");
        const std::string block = plot.block(data);
        // Each term's 95 % interval (the residual bootstrap) as an error bar: is its share real or scatter?
        const std::string intervals = bars.empty() ? "" : ", " + plot.block(bars) + " using 1:2:3:4 with yerrorbars lc rgb '#000000' pt 0 ps 0 lw 1.5 notitle";
        plot.raw() << "set style fill solid 0.7\nset boxwidth 0.6\nunset xlabel\nset ylabel 'share of the total sum of squares (%)'\n" << xtics(labels, 0)
                   << "set xtics rotate by -30\nset yrange [0:*]\nplot " << block << " using 1:2 with boxes lc rgb '#1f4e9a' notitle" << intervals << "\n"
                   << "unset ylabel\nset xtics norotate autofreq\nset yrange [*:*]\n";
        doc.figure(path, r.name + (bars.empty() ? ": contribution of each term (sequential SS / total SS)"
                                                : ": contribution of each term (sequential SS / total SS), with its 95 % interval (residual bootstrap)"));
      }
      // Residuals against fitted values, and their normal probability plot.
      {
        const std::string path = plot.begin(r.name + "_residuals");
        std::vector<std::vector<std::string>> scatter;
        for (std::size_t i = 0; i < g.fitted.size(); ++i) {
          scatter.push_back({fmt::format("{:.10g}", g.fitted[i]), fmt::format("{:.10g}", g.residuals[i])});
        }
        std::vector<double> sorted = g.residuals;
        std::sort(sorted.begin(), sorted.end());
        const boost::math::normal standard;
        std::vector<std::vector<std::string>> probability;
        const double n = static_cast<double>(sorted.size());
        for (std::size_t i = 0; i < sorted.size(); ++i) {
          // Blom's plotting positions.
          const double q = boost::math::quantile(standard, (static_cast<double>(i) + 1.0 - 0.375) / (n + 0.25));
          probability.push_back({fmt::format("{:.10g}", sorted[i]), fmt::format("{:.10g}", q)});
        }
        const std::string a_block = plot.block(scatter);
        const std::string b_block = plot.block(probability);
        // Margins (5 % of each axis) so that no point sits on the frame.
        plot.raw() << "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\nset multiplot layout 1,2\n"
                   << "set xlabel " << quoted("fitted " + r.name + " [" + r.unit + "]") << "\nset ylabel " << quoted("residual [" + r.unit + "]")
                   << "\nplot " << a_block << " using 1:2 with points ls 1, 0 with lines ls 2\n"
                   << "set xlabel " << quoted("residual [" + r.unit + "]") << "\nset ylabel 'normal quantile'\n"
                   << fmt::format("plot {} using 1:2 with points ls 1, x / {} with lines ls 2\n", b_block, g.s > 0 ? g.s : 1.0)
                   << "unset multiplot\nunset xlabel\nunset ylabel\nset offsets 0, 0, 0, 0\n";
        doc.figure(path, r.name + ": residuals against fitted values, and normal probability plot (dashed: residual = S x quantile)");
      }
    }
    doc.heading(3, "Response table for means");
    level_table(doc, r.means);
    doc.figure(main_effects(plot, r.name + "_main_means", r.means, grand, "mean of " + r.name + " [" + r.unit + "]", in),
               r.name + ": main effects of the means (dashed: grand mean)");
    if (!r.sn.empty()) {
      doc.heading(3, "Response table for S/N ratios (" + r.sn_type + " is better)");
      level_table(doc, r.sn);
      const double sn_grand = std::accumulate(r.sn_by_row.begin(), r.sn_by_row.end(), 0.0) / static_cast<double>(r.sn_by_row.size());
      doc.figure(main_effects(plot, r.name + "_main_sn", r.sn, sn_grand, "S/N of " + r.name + " (dB)", in),
                 r.name + ": main effects of the S/N ratios (dashed: grand mean)");
    }
    for (const auto& im : r.interaction_means) {
      const std::string& fa = in.factor_names[static_cast<std::size_t>(im.first)];
      const std::string& fb = in.factor_names[static_cast<std::size_t>(im.second)];
      const std::string path = plot.begin(r.name + "_interaction_" + fa + "_" + fb, 640, 360);
      std::vector<std::vector<std::string>> rows;
      const auto& la = in.level_values[static_cast<std::size_t>(im.first)];
      const auto& lb = in.level_values[static_cast<std::size_t>(im.second)];
      for (std::size_t i = 0; i < la.size(); ++i) {
        std::vector<std::string> row = {std::to_string(i + 1)};
        for (std::size_t j = 0; j < lb.size(); ++j) row.push_back(fmt::format("{:.10g}", im.means[i][j]));
        rows.push_back(row);
      }
      std::vector<std::string> labels;
      for (double v : la) labels.push_back(fmt::format("{}", v));
      const std::string block = plot.block(rows);
      auto& s = plot.raw();
      s << fmt::format("set key outside right title {}\nset xlabel {}\nset ylabel {}\nset xrange [0.5:{}]\n", quoted(fb),
                       quoted(fa + " [" + in.factor_units[static_cast<std::size_t>(im.first)] + "]"),
                       quoted("mean of " + r.name + " [" + r.unit + "]"), la.size() + 0.5)
        << xtics(labels) << "plot ";
      for (std::size_t j = 0; j < lb.size(); ++j) {
        s << (j ? ", " : "") << fmt::format("{} using 1:{} with linespoints lw 2 pt 7 title {}", block, j + 2, level_label(lb[j]));
      }
      s << "\nset key noautotitle\nunset key\nunset xlabel\nunset ylabel\nset xrange [*:*]\nset xtics autofreq\n";
      doc.figure(path, fmt::format("{}: interaction of {} and {} (means)", r.name, fa, fb));
    }
    if (r.anova_means) {
      doc.heading(3, "Analysis of variance for means (factors as categories)");
      std::vector<std::vector<std::string>> rows;
      for (const auto& x : r.anova_means->rows) {
        rows.push_back({x.source + (x.pooled ? " (pooled)" : ""), std::to_string(x.dof), num(x.ss, 6), num(x.ms, 6), num(x.f, 4),
                        num(x.p, 3), fmt::format("{:.2f}%", x.contribution_pct)});
      }
      doc.table({"Source", "DF", "SS", "MS", "F", "P", "Contribution"}, rows);
      for (const auto& w : r.anova_means->warnings) doc.paragraph("Note: " + w);
    }
    if (r.optimum.available) {
      std::vector<std::string> settings;
      for (std::size_t f = 0; f < r.optimum.values.size(); ++f) {
        settings.push_back(stats::with_unit(in.factor_names[f], r.optimum.values[f], in.factor_units[f]));
      }
      doc.paragraph(fmt::format("Optimum by {}: {}. Predicted {}: {} (additive model){}.", r.optimum.basis, fmt::join(settings, ", "),
                                r.name, num(r.optimum.predicted_additive),
                                r.optimum.predicted_regression ? ", " + num(*r.optimum.predicted_regression) + " (regression)" : ""));
    }
  }

  if (!a.weighted_means.empty()) {
    doc.heading(2, "Weighted-mean fits");
    doc.paragraph("Each criterion is normalised to 0..1 over the trials; the weights (on a grid, summing to 1) whose "
                  "weighted mean is best explained by a straight line against the indicator are kept.");
    std::vector<std::vector<std::string>> rows;
    for (const auto& w : a.weighted_means) {
      std::vector<std::string> weights;
      for (std::size_t c = 0; c < w.criteria.size(); ++c) weights.push_back(fmt::format("{}: {:.2f}", w.criteria[c], w.fit.weights[c]));
      rows.push_back({w.against, fmt::format("{}", fmt::join(weights, ", ")), num(w.fit.line.slope, 4), num(w.fit.line.intercept, 4),
                      num(w.fit.line.r2, 4)});
      const std::string path = plot.begin("weighted_mean_" + w.against, 640, 400);
      std::vector<std::vector<std::string>> data;
      for (std::size_t i = 0; i < w.indicator.size(); ++i) {
        data.push_back({fmt::format("{:.10g}", w.indicator[i]), fmt::format("{:.10g}", w.fit.weighted_mean[i])});
      }
      const std::string block = plot.block(data);
      // The fitted line only where it is a number (gnuplot stops the whole script at "nan * x").
      const bool line = std::isfinite(w.fit.line.slope) && std::isfinite(w.fit.line.intercept);
      plot.raw() << fmt::format("set xlabel {}\nset ylabel 'weighted mean'\nplot {} using 1:2 with points ls 1{}\n", quoted(w.against), block,
                                line ? fmt::format(", {:.17g} * x + {:.17g} with lines ls 2", w.fit.line.slope, w.fit.line.intercept) : "")
                 << "unset xlabel\nunset ylabel\n";
      doc.figure(path, fmt::format("weighted mean against {}: WM = {:.4f} {} {:+.4f}, R^2 = {:.4f}", w.against, w.fit.line.slope,
                                   w.against, w.fit.line.intercept, w.fit.line.r2));
    }
    doc.table({"indicator", "weights", "slope", "intercept", "R^2"}, rows);
  }
  for (const auto& w : a.warnings) {
    if (w.rfind("no weighted-mean fit", 0) == 0) doc.paragraph("Warning: " + w);
  }

  plot.finish();
  const fs::path script = out_dir / "plots" / "plots.gp";
  stats::write_file_atomically(script, plot.str());
  const fs::path log = out_dir / "plots" / "gnuplot.log";
  if (run_gnuplot(script, out_dir, log) != 0) {
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    throw std::runtime_error(fmt::format("gnuplot failed on {} (its messages are in {}): {}", script.string(), log.string(), text.str()));
  }
  ReportFiles files{out_dir / "report.md", out_dir / "report.html", doc.figure_count()};
  stats::write_file_atomically(files.markdown, doc.markdown());
  stats::write_file_atomically(files.html, doc.html("Report: " + input.title, out_dir));
  return files;
}

}  // namespace ptdoe::reports
