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

# A second heap (seed 2: 15 869 particles generated, 14 231 in the heap), the same scene and powder,
# `threads: 1`, the binary of 7943a48 (the engine unchanged since 050a16e for this scene), 2026-12-25,
# on one of the machine's 2 cores beside other runs and builds: 70.5 min (user 3954 s; heap 14.8
# min for 1.06 million steps, blade 55.7 min for 6.06 million). The two heaps agree within a few per
# cent, so the gap to Table 6 is not the heap's: over seeds 1 and 2, LTD -34.4 um (Table 6 -21.5),
# SCR 94.8 % (99.3), Sq 25.2 um (16.4), PD_tr 67.2 % (67.8).
second_heap:
  seed: 2
  running_min: 70.5        # one core, shared
  user_cpu_s: 3954.1
  responses: {LTD: -3.41749e-05, SCR: 0.948067, Sq: 2.49454e-05, PD_tr: 0.674275, Sa: 1.99315e-05, Ssk: -1.01196, Sku: 3.43563}
  diagnostics: {particles_generated: 15869, particles_in_layer: 3062, particles_above_gap: 5, particles_crushed: 4,
                heap_steps: 1061326, blade_steps: 6059279, substrate_slide_um: 34.8, substrate_slid_pct: 63.1}
  x_bands_cover_pct_height_um: "86%/58 92%/61 94%/65 94%/62 95%/65 96%/66 96%/64 96%/68 98%/71 93%/72"
  time_split_s: {heap: 890.2, blade: 3341.7, contacts: 2267.0, walls: 537.3, integration: 478.7, neighbour: 44.0}
