# Angle of repose on a heap 1.5 times the large one's size (scenes/repose_large.yaml) in every
# length: the paper's powder (lognormal, 5-75 um) at G = 1 MPa, 40 500 particles generated in a
# 0.6 mm ring, 2.4 mm high (about 30 700 kept), about 26 min a run on one core. With the large heap
# it tests whether a calibrated angle is the powder's or the heap's size (issue 21): at 0.26 / 0.01
# mJ/m2 (particles / steel) this heap's flank lies far below the large heap's (DEM page,
# `plans/reference-runs/powder_energy_map.yaml`, `heap_size_points`).
simulator: dem.repose
seed: 1
scene:
  cylinder: {radius: 0.6 mm, height: 2.4 mm}
  particles: {count: 40500}
  material: {shear_modulus: 1 MPa}
  time_step_fraction: 0.3
  contact: {cohesion: jkr, work_of_adhesion: 2e-4 J/m2}
  wall_contact: {cohesion: jkr, work_of_adhesion: 5e-5 J/m2}
