// The layer reader of doe metrics: a particle table becomes a layer (then rasterised onto a grid,
// where a particle at any position must stay inside the height map) or a CsvError.

#include <cmath>
#include <cstdint>
#include <string>

#include "expected.hpp"
#include "ptdoe/dem_spreading/surface_metrics.hpp"
#include "ptdoe/dem_spreading/metrics_command.hpp"
#include "ptdoe/stats/csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ptdoe::dem_spreading::MetricSettings settings;
  settings.square = 200e-6;
  settings.grid = 5e-6;
  try {
    const ptdoe::stats::CsvTable table = ptdoe::stats::parse_csv(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    const auto selection = ptdoe::dem_spreading::layer_from_table(table, settings);
    const auto metrics = ptdoe::dem_spreading::surface_metrics(selection.layer, settings);
    if (!std::isfinite(metrics.mean_height) || !std::isfinite(metrics.sq) || metrics.scr < 0.0 || metrics.scr > 1.0) std::abort();
  } catch (const ptdoe::stats::CsvError&) {
  } catch (const std::exception& error) {
    ptdoe::fuzz::unexpected(error);
  }
  return 0;
}
