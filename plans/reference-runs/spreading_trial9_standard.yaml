# Trial 9 of the paper's L27 (0.01 m/s, 2000 Hz, 5 um, 5 deg) at the standard preset (the paper's
# 1 x 1 mm scene, G = 10 MPa, step 33 ns), seed 1, at the calibrated cohesion (0.2 / 0.05 mJ/m2),
# rolling cdt: `doe sim scenes/spreading_trial9.yaml --json out.json` with `threads: 2` in the
# scene, the binary of commit ec4b5ba, 2026-12-18. It ran alone on the machine's 2 cores: every
# build or test of that session stopped it (SIGSTOP) and the 53.4 min of pauses are taken off the
# 2 h 18 min of wall time (the engine's own wall times below include them).
commit: ec4b5ba
running_min: 85.0          # alone on 2 cores (goal of issue 20: 60; commit 4cb72e6: 150)
user_cpu_s: 10054.8
responses:                 # SI as the engine gives them; Table 6 row 9 beside
  LTD: {here: -3.4595e-05, table6: -21.5e-6}
  SCR: {here: 0.947158, table6: 0.993}
  Sq: {here: 2.54984e-05, table6: 16.4e-6}
  PD_tr: {here: 0.669231, table6: 0.678}
  Sa: {here: 2.03952e-05, table6: 12.3e-6}
  Ssk: {here: -0.864585, table6: -1.431}
  Sku: {here: 3.24836, table6: 6.232}
diagnostics:
  particles_generated: 15843
  particles_in_layer: 2908
  particles_above_gap: 41
  particles_crushed: 5
  heap_steps: 980357
  blade_steps: 6059279
  time_step_s: 3.317226570786762e-08
  heap_wall_time_s: 1647.2       # with pauses
  blade_wall_time_s: 6655.5      # with pauses; split: contacts 4386.7, integration 1726.5, walls 492.0, neighbour 33.8

# Run again with the binary of commit 5586104 (2026-12-18, twelfth session), same scene and seed,
# `threads: 2`, alone on the 2 cores but for 13.7 min of SIGSTOP pauses (builds and benchmarks),
# taken off its 61.8 min of wall time. The responses and diagnostics are the run above's to the
# last digit (the engine's changes keep every bit). The two runs are 9 hours apart on this shared
# machine, whose speed drifts by up to 40 %: same-run comparisons of the two binaries gave 1.09
# (the JKR bed on 2 threads) to 1.25 (quick trial 9 on one), so part of the difference is the
# machine's phase.
rerun:
  commit: 5586104
  running_min: 48.1        # alone on 2 cores (goal of issue 20: 60)
  user_cpu_s: 5704.0
  responses_equal_above: true
  heap_wall_time_s: 1403.5       # with pauses
  blade_wall_time_s: 2306.6      # with pauses; split: contacts 1510.1, integration 436.4, walls 312.0, neighbour 30.3
