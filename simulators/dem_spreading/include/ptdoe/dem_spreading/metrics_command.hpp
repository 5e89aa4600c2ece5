#pragma once
// `doe metrics LAYER.csv`: the surface metrics of a layer given as a particle table (columns
// id,diameter,x,y,z in metres, the sample centred at the origin, the substrate at z = 0; EDEM's
// exports in that layout work), registered by the spreading engine as a command of its own.

#include "ptdoe/dem_spreading/surface_metrics.hpp"
#include "ptdoe/sim/simulator.hpp"
#include "ptdoe/stats/csv.hpp"

namespace ptdoe::dem_spreading {

// The layer of a particle table: the particles whose centres lie over the sample, as the engine
// measures its own. Tables implausible for metres, particles below the substrate and an empty
// sample are refused with stats::CsvError naming file and line.
LayerSelection layer_from_table(const stats::CsvTable& table, const MetricSettings& settings);

// The command as the registry lists it.
sim::EngineCommand metrics_command();

}  // namespace ptdoe::dem_spreading
