# Trial 9 of the paper's L27 (its Table 6): 0.01 m/s, 2000 Hz, 5 um, 5 deg. `doe sim` runs it at
# the standard fidelity (the paper's scene, hours); `--fidelity quick` runs the small strip in about a minute.
simulator: dem.spreading
seed: 1
scene:
  u_tr: 0.01 m/s
  f_vib: 2000 Hz
  A_vib: 5 um
  theta_rel: 5 deg
