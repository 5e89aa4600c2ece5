# The main job on less adhesive powders (issues 19 and 21), 2026-12-25: what the main job's answer
# owes to the powder. `doe run PLAN -o DIR --fidelity quick --replicates 4 --jobs 1` then `doe
# analyze DIR/results.h5 --json`, PLAN plans/spreading_l27.yaml with its `seed` as listed and its
# scene given `contact: {work_of_adhesion: 1e-4 J/m2}, wall_contact: {work_of_adhesion: 2.5e-5
# J/m2}` (half the default's) or `contact` and `wall_contact: {cohesion: none}`; the binary of
# 5647223, one core each (the other core busy), so run_s is one core's. Not the default powder:
# neither is calibrated (at 0.15 mJ/m2 the 0.4 mm heap already lies at 21.1 deg against 25.8, and a
# powder of alumina's fineness without adhesion is no real one). The default powder's runs are
# main_job_replicates.yaml's (seeds 2-4: u_tr 81.5 / 71.4 / 36.5, 52.3 / 63.1 / 46.7, 70.6 / 70.7 /
# 29.2 % of abs LTD / SCR / Sq; Sq's optimum 0.05 m/s at seeds 2 and 3). Per response: u_tr's share
# and the error's (percent of the row means' variation), the optimum's u_tr, the pure error S, the
# lack-of-fit p, and the means at the three speeds (0.01 / 0.05 / 0.1 m/s).
# Half the adhesion meets issue 19's bar (70 / 60 / 50 %) at seeds 2 and 4 and misses it at seed 3
# (68.2 and 46.1 %), ranks u_tr first and puts every optimum at 0.01 m/s at all three; without
# adhesion SCR's and Sq's shares are the paper's or more (76-94 %), abs LTD's 65-74 %: its mean no
# longer grows past 0.05 m/s (45.5 -> 45.1 um), which the linear model cannot follow (lack of fit
# p < 1e-6).
runs:
  - configuration: quick, 4 replicates, half the adhesion
    command: "the plan's seed 2"
    plan_seed: 2
    run_s: 802
    responses:
      absLTD: {u_tr_pct: 80.9, error_pct: 10.6, optimum_u_tr: 0.01, pure_error_s: 3.14, lack_of_fit_p: 0.052, u_tr_level_means: [35.35, 43.81, 47.25]}
      SCR: {u_tr_pct: 83.8, error_pct: 11.9, optimum_u_tr: 0.01, pure_error_s: 2.1, lack_of_fit_p: 0.063, u_tr_level_means: [93.17, 89.84, 85.79]}
      Sq: {u_tr_pct: 56.8, error_pct: 31.0, optimum_u_tr: 0.01, pure_error_s: 2.39, lack_of_fit_p: 0.069, u_tr_level_means: [26.12, 27.49, 30.31]}
  - configuration: quick, 4 replicates, half the adhesion
    command: "the plan's seed 3"
    plan_seed: 3
    run_s: 756
    responses:
      absLTD: {u_tr_pct: 68.2, error_pct: 22.4, optimum_u_tr: 0.01, pure_error_s: 3.17, lack_of_fit_p: 0.00082, u_tr_level_means: [36.72, 45.33, 46.50]}
      SCR: {u_tr_pct: 79.6, error_pct: 11.5, optimum_u_tr: 0.01, pure_error_s: 2.02, lack_of_fit_p: 0.42, u_tr_level_means: [92.56, 89.66, 86.94]}
      Sq: {u_tr_pct: 46.1, error_pct: 29.4, optimum_u_tr: 0.01, pure_error_s: 2.16, lack_of_fit_p: 0.19, u_tr_level_means: [26.34, 26.55, 29.45]}
  - configuration: quick, 4 replicates, half the adhesion
    command: "the plan's seed 4"
    plan_seed: 4
    run_s: 795
    responses:
      absLTD: {u_tr_pct: 84.4, error_pct: 8.7, optimum_u_tr: 0.01, pure_error_s: 3.04, lack_of_fit_p: 0.42, u_tr_level_means: [35.07, 41.27, 45.12]}
      SCR: {u_tr_pct: 86.4, error_pct: 5.8, optimum_u_tr: 0.01, pure_error_s: 2, lack_of_fit_p: 0.96, u_tr_level_means: [93.71, 91.63, 88.25]}
      Sq: {u_tr_pct: 57.6, error_pct: 21.2, optimum_u_tr: 0.01, pure_error_s: 1.9, lack_of_fit_p: 0.59, u_tr_level_means: [25.36, 26.26, 28.37]}
  - configuration: quick, 4 replicates, no adhesion
    command: "the plan's seed 2"
    plan_seed: 2
    run_s: 646
    responses:
      absLTD: {u_tr_pct: 65.4, error_pct: 34.2, optimum_u_tr: 0.01, pure_error_s: 3.54, lack_of_fit_p: 4.9e-12, u_tr_level_means: [30.03, 45.54, 45.15]}
      SCR: {u_tr_pct: 86.1, error_pct: 9.8, optimum_u_tr: 0.01, pure_error_s: 2.6, lack_of_fit_p: 0.69, u_tr_level_means: [96.99, 92.54, 89.79]}
      Sq: {u_tr_pct: 75.7, error_pct: 10.1, optimum_u_tr: 0.01, pure_error_s: 3.74, lack_of_fit_p: 0.99, u_tr_level_means: [22.48, 25.09, 29.05]}
  - configuration: quick, 4 replicates, no adhesion
    command: "the plan's seed 3"
    plan_seed: 3
    run_s: 623
    responses:
      absLTD: {u_tr_pct: 74.4, error_pct: 24.2, optimum_u_tr: 0.01, pure_error_s: 3.91, lack_of_fit_p: 5.4e-07, u_tr_level_means: [34.07, 47.96, 49.81]}
      SCR: {u_tr_pct: 94.4, error_pct: 2.9, optimum_u_tr: 0.01, pure_error_s: 2.65, lack_of_fit_p: 0.95, u_tr_level_means: [96.36, 90.90, 85.20]}
      Sq: {u_tr_pct: 77.0, error_pct: 10.5, optimum_u_tr: 0.01, pure_error_s: 4.09, lack_of_fit_p: 0.86, u_tr_level_means: [22.36, 25.01, 31.39]}
  # The two-angle pair with the paper's friction (0.27 / 0.017 mJ/m2, spreading_layer_sensitivity.yaml),
  # 2026-12-25, the binary of 19c3c3f, one core each (two such runs side by side): no nearer the bar
  # than the default powder (seed 2: 72.7 / 65.6 / 30.3 % against 81.5 / 71.4 / 36.5; seed 3: 47.8 /
  # 56.6 / 39.2 against 52.3 / 63.1 / 46.7), its slowest blade's layer barer (SCR 90.6 and 88.4 %
  # over the nine slowest rows, where the default powder's trial 9 covers 92.7 % over its four
  # heaps); seed 4 not run.
  - configuration: quick, 4 replicates, the two-angle pair (0.27 / 0.017 mJ/m2)
    command: "the plan's seed 2"
    plan_seed: 2
    run_s: 774
    responses:
      absLTD: {u_tr_pct: 72.7, error_pct: 12.7, optimum_u_tr: 0.01, pure_error_s: 3.7, lack_of_fit_p: 0.94, u_tr_level_means: [38.43, 42.87, 45.13]}
      SCR: {u_tr_pct: 65.6, error_pct: 7.9, optimum_u_tr: 0.01, pure_error_s: 2.65, lack_of_fit_p: 1, u_tr_level_means: [90.58, 88.59, 86.37]}
      Sq: {u_tr_pct: 30.3, error_pct: 21.4, optimum_u_tr: 0.01, pure_error_s: 1.62, lack_of_fit_p: 0.74, u_tr_level_means: [28.03, 28.29, 29.72]}
  - configuration: quick, 4 replicates, the two-angle pair (0.27 / 0.017 mJ/m2)
    command: "the plan's seed 3"
    plan_seed: 3
    run_s: 742
    responses:
      absLTD: {u_tr_pct: 47.8, error_pct: 28.8, optimum_u_tr: 0.01, pure_error_s: 3.22, lack_of_fit_p: 0.13, u_tr_level_means: [43.00, 45.57, 48.12]}
      SCR: {u_tr_pct: 56.6, error_pct: 28.2, optimum_u_tr: 0.01, pure_error_s: 2.43, lack_of_fit_p: 0.19, u_tr_level_means: [88.39, 87.19, 84.36]}
      Sq: {u_tr_pct: 39.2, error_pct: 29.7, optimum_u_tr: 0.01, pure_error_s: 1.65, lack_of_fit_p: 0.15, u_tr_level_means: [27.97, 28.14, 30.22]}
  # Rolling friction 0.15 in both contacts with 0.035 / 0.005 mJ/m2 (between the sets that put the
  # 0.4 mm heap on a base of its powder at 23.2 and 29.1 deg; powder_energy_map.yaml's floor_points;
  # not calibrated), 2026-12-25, the binary of c801fe1, one core each (two side by side): issue 19's
  # bar met at seeds 2 and 3 and after the rounding change, missed at seed 4 by Sq (46.8 %); u_tr
  # first and every optimum 0.01 m/s at all four; |LTD|'s mean stops growing past 0.05 m/s at seed 2
  # (lack of fit p 4e-7), as without adhesion.
  - configuration: quick, 4 replicates, rolling friction 0.15, 0.035 / 0.005 mJ/m2
    command: "the plan's seed 2"
    plan_seed: 2
    run_s: 802
    responses:
      absLTD: {u_tr_pct: 74.3, error_pct: 22.2, optimum_u_tr: 0.01, pure_error_s: 3.6, lack_of_fit_p: 4.4e-07, u_tr_level_means: [32.89, 46.22, 48.10]}
      SCR: {u_tr_pct: 85.1, error_pct: 9.7, optimum_u_tr: 0.01, pure_error_s: 2.04, lack_of_fit_p: 0.18, u_tr_level_means: [94.58, 89.85, 87.29]}
      Sq: {u_tr_pct: 74.0, error_pct: 15.7, optimum_u_tr: 0.01, pure_error_s: 1.65, lack_of_fit_p: 0.57, u_tr_level_means: [24.99, 26.10, 28.47]}
  - configuration: quick, 4 replicates, rolling friction 0.15, 0.035 / 0.005 mJ/m2
    command: "the plan's seed 3"
    plan_seed: 3
    run_s: 793
    responses:
      absLTD: {u_tr_pct: 81.1, error_pct: 12.4, optimum_u_tr: 0.01, pure_error_s: 3.04, lack_of_fit_p: 0.00083, u_tr_level_means: [36.21, 45.78, 49.75]}
      SCR: {u_tr_pct: 89.4, error_pct: 5.0, optimum_u_tr: 0.01, pure_error_s: 2.04, lack_of_fit_p: 0.9, u_tr_level_means: [93.82, 90.61, 87.00]}
      Sq: {u_tr_pct: 68.9, error_pct: 18.4, optimum_u_tr: 0.01, pure_error_s: 1.42, lack_of_fit_p: 0.48, u_tr_level_means: [25.01, 25.59, 27.76]}
  - configuration: quick, 4 replicates, rolling friction 0.15, 0.035 / 0.005 mJ/m2
    command: "the plan's seed 4"
    plan_seed: 4
    run_s: 768
    responses:
      absLTD: {u_tr_pct: 84.0, error_pct: 13.8, optimum_u_tr: 0.01, pure_error_s: 3.72, lack_of_fit_p: 0.03, u_tr_level_means: [32.80, 42.72, 45.93]}
      SCR: {u_tr_pct: 81.5, error_pct: 10.3, optimum_u_tr: 0.01, pure_error_s: 1.9, lack_of_fit_p: 0.62, u_tr_level_means: [95.11, 91.88, 89.95]}
      Sq: {u_tr_pct: 46.8, error_pct: 20.1, optimum_u_tr: 0.01, pure_error_s: 1.94, lack_of_fit_p: 0.75, u_tr_level_means: [24.17, 25.24, 26.79]}
  - configuration: quick, 4 replicates, rolling friction 0.15, 0.035 / 0.005 mJ/m2, step fraction 0.3000003 (moves only rounding)
    command: "the plan's seed 2, scene time_step_fraction: 0.3000003"
    plan_seed: 2
    run_s: 745
    responses:
      absLTD: {u_tr_pct: 75.2, error_pct: 20.5, optimum_u_tr: 0.01, pure_error_s: 3.9, lack_of_fit_p: 7.1e-05, u_tr_level_means: [33.82, 45.87, 48.35]}
      SCR: {u_tr_pct: 79.2, error_pct: 12.3, optimum_u_tr: 0.01, pure_error_s: 2.81, lack_of_fit_p: 0.29, u_tr_level_means: [94.04, 90.06, 86.04]}
      Sq: {u_tr_pct: 61.5, error_pct: 19.0, optimum_u_tr: 0.01, pure_error_s: 2.62, lack_of_fit_p: 0.75, u_tr_level_means: [25.39, 26.06, 29.51]}
