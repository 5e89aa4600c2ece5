#include <chrono>
#include <cstdio>
#include <string>
#include "ptdoe/compaction_mc/engine.hpp"
using namespace ptdoe::compaction_mc;
int main(int argc, char** argv) {
  WalkSettings s;
  s.model = argc > 1 && std::string(argv[1]) == "sphere" ? ContactModel::Sphere : ContactModel::Irregular;
  s.mode = argc > 2 && std::string(argv[2]) == "faithful" ? Mode::Faithful : Mode::Stable;
  long walks = argc > 3 ? std::atol(argv[3]) : 10000;
  s.height = argc > 4 ? std::atof(argv[4]) * s.diameter : s.height;
  s.wall_friction = argc > 5 ? std::atof(argv[5]) : 0.15;
  auto feret = uniform_size_curve(200e-6, 300e-6);
  auto fil = sphere_chord_curve(feret);
  SectionSampler sampler(feret, fil);
  s.surface_spacing = surface_spacing(250e-6, 0.53);
  s.tensile = s.model == ContactModel::Sphere ? TensileContacts::Resample : TensileContacts::Reverse;
  auto t0 = std::chrono::steady_clock::now();
  s.top_reflects = !(argc > 6 && std::string(argv[6]) == "absorb");
  Tally t = run_walks(s, &sampler, 1, 0, walks, 1);
  double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Summary m = summarise(t, s);
  std::printf("walks %ld  %.3g walks/s  steps/walk %.1f  bottom %.4f +- %.4f wall %.4f top %.4f aband %.4f cons %.3g sub %.3g spread %.2f d  rej %ld sing %ld tens %ld returns %.2f underflow %.3f at %.4g m (%g steps)\n",
    t.walks, walks/sec, m.mean_steps, m.bottom_fraction, m.bottom_fraction_error, m.friction_loss_fraction, m.top_fraction, m.abandoned_fraction, m.conservation_error, m.subsystem_balance_error, m.lateral_spread/250e-6, t.rejected_sets, t.singular_sets, t.tensile_contacts, double(t.top_returns)/t.walks, m.underflow_fraction, m.underflow_depth, m.underflow_steps);
}
