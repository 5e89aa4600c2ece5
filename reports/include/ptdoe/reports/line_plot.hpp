#pragma once
// A line plot drawn by gnuplot into DIR/NAME.svg (data in DIR/NAME.dat), for the benchmarks'
// reports: each series a titled list of (x, y) points.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace ptdoe::reports {

using Series = std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>>;

// Titles and labels reach gnuplot as literals (see gnuplot.hpp). Throws std::runtime_error when
// gnuplot cannot be started or fails.
void line_plot(const std::filesystem::path& dir, const std::string& name, const std::string& xlabel, const std::string& ylabel,
               const Series& series, bool logxy = false);

}  // namespace ptdoe::reports
