# Angle of repose on the 0.4 mm heap of scenes/repose_large.yaml standing on a base of its own
# powder (`floor: powder`: a plane of the particles' material and contact law), lifted at 10 mm/s,
# with rolling friction 0.15 in both contacts and 0.035 / 0.005 mJ/m2 (particles / steel). On the
# paper's steel (friction 0.2) the heap's base slides out and its angle follows its size; on its
# powder this heap gave 26.65, 27.36 and 27.51 deg (seeds 1-3) and the 0.6 mm heap of
# scenes/repose_wide.yaml on its powder 27.25 (seed 1): the two sizes agree (DEM page, "The heap on
# its powder at two real sizes"; plans/reference-runs/powder_energy_map.yaml, powder_floor_points).
# 5-10 min a run on one core. The rolling friction against the measured 25.8 deg, both contacts
# moved together, answered 0.1245 +- 0.0079 (three seeds a point, 9 runs, 51 min on 2 cores):
#   doe calibrate scenes/repose_powder_floor.yaml \
#     --parameter contact.rolling_friction,wall_contact.rolling_friction --low 0.1 --high 0.15 \
#     --response repose_angle --target "25.8 deg" --seeds 3 --max-runs 3 \
#     --journal plans/reference-runs/powder_floor_calibration.jsonl
simulator: dem.repose
seed: 1
scene:
  floor: powder
  cylinder: {radius: 0.4 mm, height: 1.6 mm}
  particles: {count: 12000}
  material: {shear_modulus: 1 MPa}
  time_step_fraction: 0.3
  lift_speed: 10 mm/s
  contact: {cohesion: jkr, work_of_adhesion: 0.035 mJ/m2, rolling_friction: 0.15}
  wall_contact: {cohesion: jkr, work_of_adhesion: 0.005 mJ/m2, rolling_friction: 0.15}
