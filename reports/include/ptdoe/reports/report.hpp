#pragma once
// The optimum-parameter report: report.md and a self-contained report.html with plots drawn by
// gnuplot (main effects of means and S/N, interactions, contributions, residuals and normal
// probability, weighted-mean fits), all numbers taken from the same analysis as `doe analyze`.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ptdoe/stats/analysis.hpp"

namespace ptdoe::reports {

// A run of the engine at a chosen point, against what the analysis predicted there.
struct Confirmation {
  std::string label;                 // "optimum for SCR", "no vibration"
  std::vector<double> factor_values;  // in the factors' units
  std::map<std::string, double> simulated;  // response -> value (plan units); the mean of the runs done
  std::map<std::string, double> predicted;  // response -> regression prediction
  std::string status;  // done | failed: message (when no run of the point is done)
  int runs = 1;        // the point's runs done (one per replicate of a replicated plan)
};

// A layer's height field (a trial's `height_map` artifact), drawn as an image.
struct HeightMapFigure {
  std::string label;         // "trial 9 (smallest absLTD)"
  std::size_t rows = 0, columns = 0;  // along y and x
  double step = 0.0;         // node spacing [m]
  std::vector<double> values;  // heights [m], row-major
};

// A field over points of a trial (an artifact named field_<quantity> of shape [n, 3]: x, y in
// metres and a value), drawn as coloured points: the lattice engine's contact stress ratios, the
// seed's contour plots.
struct PointFieldFigure {
  std::string label;     // "trial 4 (best first_critical_strain): vertical_plane_stress_ratio"
  std::string quantity;  // the colour bar's label
  std::vector<double> values;  // x, y, value per point
};

struct ReportInput {
  std::string title;
  std::string simulator;
  std::string array;
  std::string source;  // where the data came from
  const stats::Analysis* analysis = nullptr;
  std::vector<Confirmation> confirmations;
  std::string run_dir;  // the run's directory where the data are a run's (empty for a table): for `doe confirm DIR`
  std::vector<HeightMapFigure> height_maps;
  std::vector<PointFieldFigure> point_fields;
};

struct ReportFiles {
  std::filesystem::path markdown;
  std::filesystem::path html;
  int figures = 0;
};

// Writes OUT/report.md, OUT/report.html and OUT/plots/*.svg; needs gnuplot on the PATH.
ReportFiles write_report(const ReportInput& input, const std::filesystem::path& out_dir);

}  // namespace ptdoe::reports
