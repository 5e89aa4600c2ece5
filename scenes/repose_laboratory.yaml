# Angle of repose on a heap of the laboratory's size, coarse-grained: the 0.4 mm heap's 12 000
# particles (scenes/repose_large.yaml) in a 10 mm ring, 40 mm high, each grain standing for 25^3 of
# the paper's powder (`coarse_grain: 25`: diameters and the work of adhesion 25 times, the powder's
# cohesive strength kept), lifted at 10 mm/s. The rest speed and the times are the 0.4 mm heap's
# times 5 (sqrt 25), so that the coarse grains count as at rest as the fine ones do there. At the
# sub-millimetre heaps' best pair (mu_r 0.2, 0.07 / 0.01 mJ/m2) the angle falls with the heap's
# size toward that of the heap without adhesion; this heap gave 21.08, 20.23 and 21.29 deg (seeds
# 1-3; 17.64 without adhesion, 13.82 lifted at 50 mm/s), 2-8 min a run on one core (DEM page,
# "Coarse-grained heaps"; `plans/reference-runs/powder_energy_map.yaml`, `laboratory_heap_points`).
simulator: dem.repose
seed: 1
scene:
  coarse_grain: 25
  cylinder: {radius: 10 mm, height: 40 mm}
  particles: {count: 12000}
  material: {shear_modulus: 1 MPa}
  time_step_fraction: 0.3
  contact: {cohesion: jkr, work_of_adhesion: 0.07 mJ/m2, rolling_friction: 0.2}
  wall_contact: {cohesion: jkr, work_of_adhesion: 0.01 mJ/m2, rolling_friction: 0.2}
  lift_speed: 10 mm/s
  rest_time: 25 ms
  settle: {min_time: 10 ms, max_time: 1.5 s, rest_speed: 25 mm/s}
