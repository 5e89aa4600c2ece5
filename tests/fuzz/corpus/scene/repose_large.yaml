# Angle of repose on a heap twice the small one's size: the paper's powder (lognormal, 5-75 um) at
# G = 1 MPa, 12 000 particles generated in a 0.4 mm ring (about 8 950 kept), about 13 min a run on
# one core. Two seeds a point gave 21.1 deg at 0.15 mJ/m2, 25.6 deg at 0.2 mJ/m2 (this file's
# value, the spreading scene's default), 26.3 deg at 0.22 and standing columns at 0.3 mJ/m2
# (README). The calibration (wall Gamma held at 0.05 mJ/m2; a bracket whose upper end still
# leaves a slope) answered 0.213 +- 0.013 mJ/m2 in 20 min with --max-runs 2:
#   doe calibrate scenes/repose_large.yaml --parameter contact.work_of_adhesion \
#     --response repose_angle --target "25.8 deg" --low "1.5e-4 J/m2" --high "2.2e-4 J/m2" --seeds 2 --max-runs 2
simulator: dem.repose
seed: 1
scene:
  cylinder: {radius: 0.4 mm, height: 1.6 mm}
  particles: {count: 12000}
  material: {shear_modulus: 1 MPa}
  time_step_fraction: 0.3
  contact: {cohesion: jkr, work_of_adhesion: 2e-4 J/m2}
  wall_contact: {cohesion: jkr, work_of_adhesion: 5e-5 J/m2}
