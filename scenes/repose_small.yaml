# Angle of repose on a small heap: the paper's powder (lognormal, 5-75 um) at G = 1 MPa, 1 500
# particles generated in a 0.2 mm ring (about 1 060 kept), about 1.5 min a run on one core.
# The calibration of the particles' work of adhesion against the measured 25.8 deg:
#   doe calibrate scenes/repose_small.yaml --parameter contact.work_of_adhesion \
#     --response repose_angle --target "25.8 deg" --low "1e-4 J/m2" --high "1e-3 J/m2" --tolerance "2e-5 J/m2"
# (the wall's stays at half the particles' starting value). A heap this small holds its column up
# at 1 mJ/m2 (reported as 90 deg); what it calibrates is this heap's Gamma, not yet a size-free one.
simulator: dem.repose
seed: 1
scene:
  cylinder: {radius: 0.2 mm, height: 0.8 mm}
  particles: {count: 1500}
  material: {shear_modulus: 1 MPa}
  time_step_fraction: 0.3
  contact: {cohesion: jkr, work_of_adhesion: 1e-4 J/m2}
  wall_contact: {cohesion: jkr, work_of_adhesion: 5e-5 J/m2}
