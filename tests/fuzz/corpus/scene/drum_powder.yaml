# Avalanche angle of the paper's powder (lognormal, 5-75 um; about 1 560 particles) in a 1 mm drum,
# at the material and the work of adhesion that scenes/repose_large.yaml calibrates against the
# measured angle of repose (G = 1 MPa, Gamma 0.2 mJ/m2 between particles, 0.05 against steel).
# The experiment's avalanche angle is 36.7 deg. 30 rpm keeps the run near 20 min on 2 cores; the
# drum still turns only about a degree in the time an avalanche takes.
simulator: dem.drum
seed: 1
scene:
  material: {shear_modulus: 1 MPa}
  contact: {cohesion: jkr, work_of_adhesion: 2e-4 J/m2}
  wall_contact: {cohesion: jkr, work_of_adhesion: 5e-5 J/m2}
  rotation: {speed: 30 rpm, revolutions: 0.3}
  threads: 2
