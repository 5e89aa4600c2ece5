#include "ptdoe/compaction_mc/profiles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ptdoe::compaction_mc {

namespace {

// Mean and standard error of a ratio estimated per batch.
std::pair<double, double> batch_error(const std::vector<double>& numerator, const std::vector<double>& walks) {
  std::vector<double> values;
  for (std::size_t b = 0; b < walks.size(); ++b) {
    if (walks[b] > 0.0) values.push_back(numerator[b] / walks[b]);
  }
  if (values.size() < 2) return {values.empty() ? 0.0 : values.front(), std::numeric_limits<double>::quiet_NaN()};
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double ss = 0.0;
  for (double v : values) ss += (v - mean) * (v - mean);
  const double n = static_cast<double>(values.size());
  return {mean, std::sqrt(ss / (n - 1.0) / n)};
}

}  // namespace

Summary summarise(const Tally& t, const WalkSettings& settings) {
  Summary s;
  // Stable quanta keep their weight, so fractions are of the load put in. The faithful scheme's
  // carried force drifts by orders of magnitude, so, as the thesis did (section 3.6.2), its
  // diagram is normalised by what arrived at the boundaries.
  const double in = settings.mode == Mode::Faithful ? t.deposited : t.injected;
  const double walks = static_cast<double>(std::max(1L, t.walks));
  s.bottom_fraction = t.bottom_load / in;
  s.top_fraction = t.top_load / in;
  s.abandoned_fraction = static_cast<double>(t.abandoned) / walks;
  double wall_total = 0.0;
  for (double w : t.wall_absorbed) wall_total += w;
  s.friction_loss_fraction = wall_total / in;
  s.conservation_error = std::abs((t.bottom_load + t.top_load + wall_total) - t.injected) / t.injected;
  if (settings.mode == Mode::Stable) {
    s.bottom_fraction_error = batch_error(t.batch_bottom, t.batch_walks).second;
    s.friction_loss_error = batch_error(t.batch_wall, t.batch_walks).second;
  } else {
    s.bottom_fraction_error = s.friction_loss_error = std::numeric_limits<double>::quiet_NaN();
  }
  s.lateral_spread = t.bottom > 0 ? std::sqrt(t.spread_sq / static_cast<double>(t.bottom)) : 0.0;
  s.mean_steps = static_cast<double>(t.steps) / walks;
  s.underflow_fraction = static_cast<double>(t.underflowed) / walks;
  s.underflow_depth = t.underflowed > 0 ? t.underflow_depth_sum / static_cast<double>(t.underflowed)
                                        : std::numeric_limits<double>::quiet_NaN();
  s.underflow_steps = t.underflowed > 0 ? static_cast<double>(t.underflow_steps_sum) / static_cast<double>(t.underflowed)
                                        : std::numeric_limits<double>::quiet_NaN();

  const int slices = settings.profile_slices;
  const double dz = settings.height / slices;
  double below = t.bottom_load;  // load ending below the plane, built from the bottom up
  std::vector<double> transmitted(static_cast<std::size_t>(slices));
  for (int k = slices - 1; k >= 0; --k) {
    transmitted[static_cast<std::size_t>(k)] = below;
    below += t.wall_absorbed[static_cast<std::size_t>(k)];
  }
  double above = 0.0;
  for (int k = 0; k < slices; ++k) {
    const auto i = static_cast<std::size_t>(k);
    above += t.wall_absorbed[i];
    s.profile.depth.push_back((k + 1) * dz);
    s.profile.transmitted.push_back(transmitted[i] / in);
    s.profile.friction_loss.push_back(above / in);
    // p_wall / p0 = (N / (pi D dz)) / (F / (pi R^2)) per unit carried load.
    s.profile.wall_pressure.push_back(t.wall_normal[i] / in * settings.diameter / (4.0 * dz));
    s.subsystem_balance_error =
        std::max(s.subsystem_balance_error, std::abs(t.plane_net_crossings[i] - transmitted[i]) / in);
  }
  return s;
}

double wall_pressure_at(const Summary& summary, const WalkSettings& settings, double depth) {
  const auto& p = summary.profile.wall_pressure;
  const int slices = static_cast<int>(p.size());
  const double dz = settings.height / slices;
  const double x = depth / dz - 0.5;
  if (x <= 0.0) return p.front();
  if (x >= slices - 1) return p.back();
  const int i = static_cast<int>(x);
  const double f = x - i;
  return p[static_cast<std::size_t>(i)] * (1.0 - f) + p[static_cast<std::size_t>(i + 1)] * f;
}

}  // namespace ptdoe::compaction_mc
