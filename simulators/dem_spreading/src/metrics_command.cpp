#include "ptdoe/dem_spreading/metrics_command.hpp"

#include <unistd.h>

#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ptdoe/stats/text.hpp"

namespace ptdoe::dem_spreading {

LayerSelection layer_from_table(const stats::CsvTable& table, const MetricSettings& settings) {
  std::vector<int> columns;
  for (const char* name : {"diameter", "x", "y", "z"}) {
    const int c = table.column(name);
    if (c < 0) throw stats::CsvError(fmt::format("{}: no column '{}' (a layer has columns id,diameter,x,y,z in metres)", table.file, name));
    columns.push_back(c);
  }
  std::vector<LayerRow> particles;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    particles.push_back({table.lines[r],
                         {table.number(r, columns[0]), table.number(r, columns[1]), table.number(r, columns[2]), table.number(r, columns[3])}});
  }
  LayerSelection selection;
  try {
    selection = select_layer(particles, settings);
  } catch (const LayerError& error) {
    throw stats::CsvError(fmt::format("{}:{}: {}", table.file, error.line, error.what()));
  }
  if (selection.layer.empty()) {
    throw stats::CsvError(fmt::format("{}: no particle centre lies over the {:g} x {:g} um sample centred at the origin ({} particle(s) in "
                                      "the table): check --square-um and that the table is in metres with the sample at the origin",
                                      table.file, settings.square * 1e6, settings.side_y() * 1e6, particles.size()));
  }
  return selection;
}

namespace {

int run_metrics(const std::map<std::string, std::string>& values, std::ostream& out) {
  auto number = [&](const char* name) { return std::stod(values.at(name)); };
  const double square_um = number("--square-um"), width_um = number("--width-um"), grid_um = number("--grid-um");
  MetricSettings settings;
  settings.square = square_um * 1e-6;
  settings.width = width_um * 1e-6;
  settings.grid = grid_um * 1e-6;
  settings.nominal_thickness = number("--h-th-um") * 1e-6;
  settings.density = number("--density");
  // The grid's memory, before any is taken: a too fine grid is refused with its figure.
  const double bytes = metrics_memory_bytes(settings);
  const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  if (bytes > 0.5 * memory) {
    throw sim::CommandLineError(fmt::format("a {:g} um grid over {:g} x {:g} um needs {:.3g} GB, more than half of this machine's {:.3g} GB: "
                                            "use a coarser --grid-um",
                                            grid_um, square_um, settings.side_y() * 1e6, bytes * 1e-9, memory * 1e-9));
  }
  try {
    grid_shape(settings);
  } catch (const std::invalid_argument& error) {
    throw sim::CommandLineError(fmt::format("--grid-um {:g}, --square-um {:g}: {}", grid_um, square_um, error.what()));
  }
  const LayerSelection selection = layer_from_table(stats::read_csv(values.at("LAYER")), settings);
  const std::vector<LayerParticle>& layer = selection.layer;
  if (selection.outside > 0) {
    out << fmt::format("note: {} of {} particles ({:.1f} % of the volume) have their centres outside the sample: they are not part of the "
                       "layer (its heights and the mass behind PD_tr count only the particles over the sample)\n",
                       selection.outside, layer.size() + selection.outside, 100.0 * selection.outside_volume_share);
  }
  const auto start = std::chrono::steady_clock::now();
  const SurfaceMetrics m = surface_metrics(layer, settings);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::vector<std::pair<std::string, double>> metrics = {
      {"mean_height_um", m.mean_height * 1e6}, {"LTD_um", m.ltd * 1e6}, {"SCR_pct", m.scr * 100.0}, {"Sq_um", m.sq * 1e6},
      {"Sa_um", m.sa * 1e6}, {"Ssk", m.ssk}, {"Sku", m.sku}, {"PD_tr_pct", m.pd_tr * 100.0}};
  // Two columns, the names right-aligned as doe's tables are.
  std::size_t width = std::string("metric").size();
  for (const auto& [name, value] : metrics) width = std::max(width, name.size());
  out << fmt::format("{:>{}}  value\n", "metric", width);
  for (const auto& [name, value] : metrics) out << fmt::format("{:>{}}  {:.6g}\n", name, width, value);
  out << fmt::format("{} particles in the layer, layer mass {:.4g} kg, {} x {} nodes in {:.3f} s\n", layer.size(), m.layer_mass, m.nodes_x,
                     m.nodes_y, seconds);
  const auto json_path = values.find("--json");
  if (json_path != values.end()) {
    nlohmann::json json = nlohmann::json::object();
    for (const auto& [name, value] : metrics) json[name] = value;
    json["particles"] = layer.size();
    json["particles_outside"] = selection.outside;
    json["layer_mass_kg"] = m.layer_mass;
    json["nodes_x"] = m.nodes_x;
    json["nodes_y"] = m.nodes_y;
    stats::write_file_atomically(json_path->second, json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  }
  return 0;
}

}  // namespace

sim::EngineCommand metrics_command() {
  sim::EngineCommand command;
  command.name = "metrics";
  command.summary = "surface metrics of a spread layer (LTD, SCR, Sq, Sa, Ssk, Sku, PD_tr)";
  command.options = {
      {"LAYER",
       "particle table: columns diameter,x,y,z in metres (id and others ignored), the sample centred at the origin and the substrate at "
       "z = 0; the layer is the particles whose centres lie over the sample: its heights and the mass behind PD_tr count only them",
       "", false, true},
      {"--square-um", "side of the sample square [um] (along x for a rectangle)", "1000", true},
      {"--width-um", "the sample's side along y when it is a rectangle [um]", "0", true},
      {"--grid-um", "grid step [um]", "1", true},
      {"--h-th-um", "nominal layer thickness h_th [um]", "100", true},
      {"--density", "solid density [kg/m3]", "3820", true},
      {"--json", "also write the metrics as JSON", ""},
  };
  command.run = run_metrics;
  return command;
}

}  // namespace ptdoe::dem_spreading
