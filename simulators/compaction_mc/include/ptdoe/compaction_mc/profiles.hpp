#pragma once
// What a set of walks says about the die: the three curves of the thesis (side-wall pressure,
// transmitted pressure and wall friction loss against depth), the DoE responses, their
// statistical errors and the conservation checks.

#include <vector>

#include "ptdoe/compaction_mc/transmission.hpp"

namespace ptdoe::compaction_mc {

struct DepthProfile {
  std::vector<double> depth;             // m, at the bottom of each slice
  std::vector<double> transmitted;       // fraction of the applied load crossing that depth
  std::vector<double> friction_loss;     // fraction taken by wall friction above that depth
  std::vector<double> wall_pressure;     // side-wall pressure / applied pressure, in the slice
};

// Fractions are of the load put in (stable) or, for the faithful scheme, of the force that arrived
// at the boundaries (the thesis's first normalisation).
struct Summary {
  double bottom_fraction = 0.0;
  double bottom_fraction_error = 0.0;    // standard error from the batches
  double friction_loss_fraction = 0.0;
  double friction_loss_error = 0.0;
  double top_fraction = 0.0;
  double abandoned_fraction = 0.0;
  double conservation_error = 0.0;       // |load out at the boundaries - load in| / load in
  double subsystem_balance_error = 0.0;  // worst over depths: net crossings vs loads ending below
  double lateral_spread = 0.0;           // rms horizontal travel of the quanta reaching the bottom, m
  double mean_steps = 0.0;               // particles per walk
  double underflow_fraction = 0.0;       // faithful: walks whose force underflowed
  double underflow_depth = 0.0;          // faithful: mean depth where it happened (NaN if never)
  double underflow_steps = 0.0;
  DepthProfile profile;
};

Summary summarise(const Tally& tally, const WalkSettings& settings);

// Linear interpolation of the wall-pressure profile at a depth (slice centres).
double wall_pressure_at(const Summary& summary, const WalkSettings& settings, double depth);

}  // namespace ptdoe::compaction_mc
