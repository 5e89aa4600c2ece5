#pragma once
// Particle statistics of de Silva's force-transmission model (seed 000, sections 2.5 and 3.3):
// tabulated cumulative curves, the chord-length laws that derive them from spheres, and the
// sectioned distributions from which contact points are drawn.

#include <cstdint>
#include <vector>

namespace ptdoe::compaction_mc {

// A cumulative (undersize) number curve: fraction of items smaller than `size[i]` is
// `cumulative[i]`; sizes in metres, strictly increasing; cumulative non-decreasing from 0 to 1.
struct CumulativeCurve {
  std::vector<double> size;
  std::vector<double> cumulative;

  // Throws std::invalid_argument with a sentence when the table is not a valid curve.
  void validate(const char* what) const;
  // The size below which a fraction u of the items lie (linear interpolation, as the thesis's
  // GENERATOR does on its 11-point tables).
  double quantile(double u) const;
  // Mean size of the number distribution (the curve is piecewise-linear in the CDF).
  double mean() const;
};

// A uniform number distribution of sizes on [d_min, d_max] (d_min == d_max: one size).
CumulativeCurve uniform_size_curve(double d_min, double d_max);

// The number distribution of chords cut by isotropic random lines through a random packing of
// spheres whose diameters follow `diameters`: a line meets a sphere with a probability
// proportional to D^2 and its chord then has P(l < x) = (x / D)^2 (so the mean chord of one size
// is 2D/3, Cauchy's 4V/S). These are Scarlett's random filaments for spheres.
CumulativeCurve sphere_chord_curve(const CumulativeCurve& diameters, int points = 201);

// Fast inverse-CDF sampling of the two sectioned distributions that place a contact (section 3.3.3):
//  axial   OB: a Feret diameter x drawn by number, cut at a uniform point, g(y) ~ int_y f(x)/x dx;
//  radial  BA: a filament drawn by length (a random point falls on a filament with probability
//              proportional to its length), cut at a uniform point, h(y) ~ int_y f(x) dx.
class SectionSampler {
 public:
  SectionSampler(const CumulativeCurve& feret, const CumulativeCurve& filament, int table_points = 1025);
  // u1..u4 uniform in [0, 1).
  double axial(double u_size, double u_cut) const { return lookup(feret_, u_size) * u_cut; }
  double radial(double u_size, double u_cut) const { return lookup(filament_by_length_, u_size) * u_cut; }
  double mean_feret() const { return mean_feret_; }

 private:
  double lookup(const std::vector<double>& table, double u) const;
  std::vector<double> feret_;               // number quantiles of the Feret diameter
  std::vector<double> filament_by_length_;  // length-weighted quantiles of the filament length
  double mean_feret_ = 0.0;
};

}  // namespace ptdoe::compaction_mc
