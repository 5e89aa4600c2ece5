#include "ptdoe/reports/line_plot.hpp"

#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "ptdoe/reports/gnuplot.hpp"

namespace ptdoe::reports {

void line_plot(const std::filesystem::path& dir, const std::string& name, const std::string& xlabel, const std::string& ylabel,
               const Series& series, bool logxy) {
  const std::string stem = file_slug(name);
  const std::filesystem::path data = dir / (stem + ".dat");
  {
    std::ofstream out(data);
    for (const auto& [title, points] : series) {
      out << "# series\n";  // titles go into the script as literals, never into the data
      for (const auto& [x, y] : points) out << x << ' ' << y << '\n';
      out << "\n\n";
    }
  }
  std::string script = fmt::format(
      "set terminal svg size 640,420 noenhanced font 'Helvetica,12'\nset output {}\nset xlabel {}\nset ylabel {}\n"
      "set key outside bottom center horizontal\nset grid\n{}plot ",
      gnuplot_literal((dir / (stem + ".svg")).string()), gnuplot_literal(xlabel), gnuplot_literal(ylabel),
      logxy ? "set logscale xy\n" : "");
  for (std::size_t i = 0; i < series.size(); ++i) {
    script += fmt::format("{}{} index {} with linespoints title {}", i ? ", " : "", gnuplot_literal(data.string()), i,
                          gnuplot_literal(series[i].first));
  }
  const std::filesystem::path script_path = dir / (stem + ".gp");
  { std::ofstream(script_path) << script << '\n'; }
  if (run_gnuplot(script_path, dir, dir / (stem + ".gnuplot.log")) != 0) {
    throw std::runtime_error(fmt::format("gnuplot failed on {}; see {}", script_path.string(), (dir / (stem + ".gnuplot.log")).string()));
  }
}

}  // namespace ptdoe::reports
