#pragma once
// Surface-quality metrics of a spread layer (seed 002, section 2.3; DESIGN section 7): the height
// of the highest sphere top (or the substrate) at the nodes of a square grid over the sample
// square, then LTD, SCR, Sq, Sa, Ssk, Sku by the trapezoid rule and the true packing density.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace ptdoe::dem_spreading {

struct LayerParticle {
  double diameter;  // all SI
  double x, y, z;
};

struct MetricSettings {
  double square = 1e-3;       // side of the sample square along x, centred at the origin
  double width = 0.0;         // its side along y when the sample is a rectangle (0: a square)
  double side_y() const { return width > 0.0 ? width : square; }
  double grid = 1e-6;         // node spacing
  double nominal_thickness = 100e-6;  // h_th, for LTD
  double density = 3820.0;    // solid density, for the layer mass
};

struct SurfaceMetrics {
  double mean_height = 0.0;   // trapezoid mean of the height field [m]
  double ltd = 0.0;           // mean height - h_th [m]
  double scr = 0.0;           // covered nodes / all nodes (fraction)
  double sq = 0.0, sa = 0.0;  // root-mean-square and arithmetic mean deviation [m]
  double ssk = 0.0, sku = 0.0;
  double pd_tr = 0.0;         // particle volume / (area x mean height) (fraction)
  double layer_mass = 0.0;    // [kg]
  long nodes_x = 0, nodes_y = 0;  // grid nodes along x and y
};

// The grid's node counts; throws std::invalid_argument unless the step divides both sides, or
// when the grid has more nodes than any machine holds (kMostGridNodes).
struct GridShape {
  long nx = 0, ny = 0;
  std::size_t size() const { return static_cast<std::size_t>(nx * ny); }
};
inline constexpr double kMostGridNodes = 4e9;  // 36 GB of heights and coverage flags
GridShape grid_shape(const MetricSettings& settings);
// Memory the metrics of a grid take (heights and coverage flags), in bytes; no allocation, and
// finite for any grid (nodes counted in floating point).
double metrics_memory_bytes(const MetricSettings& settings);

// A particle table checked as a layer: what was measured, and what was left out. Lengths are in
// metres; a table whose diameters or coordinates are implausible for metres (a powder particle
// over 1 cm, a position over 1 m from the sample) is refused as likely being in micrometres, and a
// particle whose centre lies below the substrate (z < 0) is refused. Particles whose centres lie
// outside the sample are not part of the layer (as in the spreading engine): left out of the
// heights and the mass behind PD_tr, and counted.
struct LayerRow {
  int line = 0;  // in the source file, for messages
  LayerParticle particle;
};
struct LayerSelection {
  std::vector<LayerParticle> layer;
  std::size_t outside = 0;
  double outside_volume_share = 0.0;  // of all particles' volume
};
class LayerError : public std::invalid_argument {
 public:
  LayerError(int line_, const std::string& what) : std::invalid_argument(what), line(line_) {}
  int line;
};
// Throws LayerError for the first implausible row.
LayerSelection select_layer(const std::vector<LayerRow>& rows, const MetricSettings& settings);

// The height field (row-major, nx * ny values, row = y index; -1 where no particle covers a node)
// by rasterising each particle's disc onto the nodes it covers: cost ~ sum of disc areas, not
// nodes x particles.
std::vector<double> height_map(const std::vector<LayerParticle>& particles, const MetricSettings& settings);

// The same by casting one vertical ray per node against every particle (the slow reference).
std::vector<double> height_map_by_rays(const std::vector<LayerParticle>& particles, const MetricSettings& settings);

// Metrics of a height field; `covered` marks nodes under some particle.
SurfaceMetrics metrics_of(const std::vector<double>& heights, const std::vector<unsigned char>& covered,
                          const std::vector<LayerParticle>& particles, const MetricSettings& settings);

// Everything at once (rasterised).
SurfaceMetrics surface_metrics(const std::vector<LayerParticle>& particles, const MetricSettings& settings);

}  // namespace ptdoe::dem_spreading
