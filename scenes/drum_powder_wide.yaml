# The drum of scenes/drum_powder.yaml with its periodic slice twice as long along the axis (0.3 mm,
# about 3 000 particles): at (0.2, 0.027) mJ/m2 its avalanche angle agreed with the narrow slice's
# within 1.2 deg and scattered a third as much over seeds (sd 1.05 deg over three against 3.3 over
# six), so for a given standard error it takes a fifth of the narrow slice's run time
# (plans/reference-runs/powder_energy_map.yaml, drum_width_points). One thread: a calibration runs
# several at once (--jobs); the journal's keys leave `threads` out (the same bits on any count), so a
# last run may be given two. 16-24 min a run on one core.
simulator: dem.drum
seed: 1
scene:
  material: {shear_modulus: 1 MPa}
  contact: {cohesion: jkr, work_of_adhesion: 2e-4 J/m2}
  wall_contact: {cohesion: jkr, work_of_adhesion: 5e-5 J/m2}
  rotation: {speed: 30 rpm, revolutions: 0.3}
  threads: 1
  drum: {width: 0.3 mm}
