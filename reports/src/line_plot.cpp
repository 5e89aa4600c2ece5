#include "ptdoe/reports/line_plot.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace ptdoe::reports {

void line_plot(const std::filesystem::path& dir, const std::string& name, const std::string& xlabel, const std::string& ylabel,
               const Series& series, bool logxy) {
  const std::filesystem::path data = dir / (name + ".dat");
  std::ofstream out(data);
  for (const auto& [title, points] : series) {
    out << "# " << title << '\n';
    for (const auto& [x, y] : points) out << x << ' ' << y << '\n';
    out << "\n\n";
  }
  out.close();
  std::string script = fmt::format(
      "set terminal svg size 640,420 font 'Helvetica,12'; set output '{}'; set xlabel '{}'; set ylabel '{}'; "
      "set key outside bottom center horizontal; set grid; {}plot ",
      (dir / (name + ".svg")).string(), xlabel, ylabel, logxy ? "set logscale xy; " : "");
  for (std::size_t i = 0; i < series.size(); ++i) {
    // Double-quoted titles: labels may carry apostrophes ("the thesis's walk").
    script += fmt::format("{}'{}' index {} with linespoints title \"{}\"", i ? ", " : "", data.string(), i, series[i].first);
  }
  FILE* gp = popen("gnuplot", "w");
  if (gp == nullptr) throw std::runtime_error("gnuplot not found");
  std::fputs(script.c_str(), gp);
  std::fputs("\n", gp);
  pclose(gp);
}

}  // namespace ptdoe::reports
