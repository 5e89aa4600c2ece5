# The main job replicated (issue 19): each array row spread on N independent heaps (each replicate its
# own, drawn from the plan's seed), the regression ANOVA fitted to each row's mean (analysis.replicates:
# mean in plans/spreading_l27.yaml). 2026-12-25, this machine's 2 cores (AMD EPYC), the engine of
# commit c234556 (the runs' analysis by the replicate analysis committed with this file). Per response:
# u_tr's share and the error's (percent of the row means' variation), the optimum's u_tr, the pure
# error S (one trial's scatter about its row mean, less its replicate's offset) and the blade speed's
# effect (mean at 0.1 m/s minus mean at 0.01 m/s). Trial 9 and 25 of the main job: mean and sd over its
# four heaps. The quick strip twice as wide on half the heaps costs the same and was not adopted: its
# shares scatter more from seed to seed (the heap decides the speed's effect; more heaps average it).
runs:
  - configuration: quick, 4 replicates
    command: "doe run plans/spreading_l27.yaml -o DIR --fidelity quick --replicates 4 (the main job)"
    plan_seed: 2
    run_s: 383
    responses:
      absLTD: {u_tr_pct: 81.5, error_pct: 11.7, optimum_u_tr: 0.01, pure_error_s: 2.65, fast_minus_slow: 9.54}
      SCR: {u_tr_pct: 71.4, error_pct: 17.0, optimum_u_tr: 0.01, pure_error_s: 1.8, fast_minus_slow: -5.62}
      Sq: {u_tr_pct: 36.5, error_pct: 36.7, optimum_u_tr: 0.05, pure_error_s: 1.88, fast_minus_slow: 2.17}
  - configuration: quick, 4 replicates
    command: "the same with the plan's seed: 3"
    plan_seed: 3
    run_s: 385
    responses:
      absLTD: {u_tr_pct: 52.3, error_pct: 19.9, optimum_u_tr: 0.01, pure_error_s: 3.3, fast_minus_slow: 4.89}
      SCR: {u_tr_pct: 63.1, error_pct: 22.4, optimum_u_tr: 0.01, pure_error_s: 2.26, fast_minus_slow: -4.52}
      Sq: {u_tr_pct: 46.7, error_pct: 29.2, optimum_u_tr: 0.05, pure_error_s: 2.11, fast_minus_slow: 2.99}
  - configuration: quick, 4 replicates
    command: "the same with the plan's seed: 4 (a build ran beside it)"
    plan_seed: 4
    run_s: 412
    responses:
      absLTD: {u_tr_pct: 70.6, error_pct: 9.8, optimum_u_tr: 0.01, pure_error_s: 3.68, fast_minus_slow: 5.69}
      SCR: {u_tr_pct: 70.7, error_pct: 12.2, optimum_u_tr: 0.01, pure_error_s: 2.05, fast_minus_slow: -3.88}
      Sq: {u_tr_pct: 29.2, error_pct: 28.9, optimum_u_tr: 0.01, pure_error_s: 3.42, fast_minus_slow: 3.18}
  - configuration: quick, 4 replicates
    command: "the main job with its scene's step fraction moved by 1e-6 of itself (rounding only)"
    plan_seed: 2
    scene_change: "time_step_fraction: 0.3000003"
    run_s: 392
    responses:
      absLTD: {u_tr_pct: 73.7, error_pct: 18.2, optimum_u_tr: 0.01, pure_error_s: 3.06, fast_minus_slow: 8.33}
      SCR: {u_tr_pct: 79.5, error_pct: 9.4, optimum_u_tr: 0.01, pure_error_s: 2.12, fast_minus_slow: -5.06}
      Sq: {u_tr_pct: 35.0, error_pct: 34.0, optimum_u_tr: 0.01, pure_error_s: 2.38, fast_minus_slow: 2.46}
  - configuration: quick widened to 0.4 x 0.4 mm, 2 replicates
    command: "the plan with scene sample: {width: 0.4 mm}, --fidelity quick --replicates 2"
    plan_seed: 2
    run_s: 402
    responses:
      absLTD: {u_tr_pct: 69.9, error_pct: 19.5, optimum_u_tr: 0.01, pure_error_s: 2.32, fast_minus_slow: 6.70}
      SCR: {u_tr_pct: 79.5, error_pct: 11.5, optimum_u_tr: 0.01, pure_error_s: 1.11, fast_minus_slow: -3.71}
      Sq: {u_tr_pct: 62.8, error_pct: 26.2, optimum_u_tr: 0.01, pure_error_s: 1.11, fast_minus_slow: 2.81}
  - configuration: quick widened to 0.4 x 0.4 mm, 2 replicates
    command: "the same, plan seed 3"
    plan_seed: 3
    run_s: 397
    responses:
      absLTD: {u_tr_pct: 67.9, error_pct: 26.3, optimum_u_tr: 0.01, pure_error_s: 2.78, fast_minus_slow: 7.37}
      SCR: {u_tr_pct: 61.9, error_pct: 29.9, optimum_u_tr: 0.01, pure_error_s: 1.71, fast_minus_slow: -4.77}
      Sq: {u_tr_pct: 53.5, error_pct: 33.4, optimum_u_tr: 0.01, pure_error_s: 1.17, fast_minus_slow: 2.76}
  - configuration: quick widened to 0.4 x 0.4 mm, 2 replicates
    command: "the same, plan seed 4 (the suite ran beside its end)"
    plan_seed: 4
    run_s: 437
    responses:
      absLTD: {u_tr_pct: 37.1, error_pct: 29.6, optimum_u_tr: 0.01, pure_error_s: 1.96, fast_minus_slow: 3.43}
      SCR: {u_tr_pct: 51.6, error_pct: 28.6, optimum_u_tr: 0.01, pure_error_s: 1.2, fast_minus_slow: -2.38}
      Sq: {u_tr_pct: 25.9, error_pct: 43.7, optimum_u_tr: 0.05, pure_error_s: 1.08, fast_minus_slow: 1.65}
main_job_trials:  # mean (sd) over the main job's four heaps, with Table 6's row
  9: {absLTD: [34.6, 4.8], SCR: [92.7, 2.0], Sq: [26.7, 1.7], PD_tr: [69.7, 1.1], table6: {absLTD: 21.5, SCR: 99.3, Sq: 16.4, PD_tr: 67.8}}
  25: {absLTD: [46.8, 4.5], SCR: [85.4, 3.6], Sq: [29.9, 2.8], PD_tr: [67.1, 1.9], table6: {absLTD: 40.2, SCR: 97.3, Sq: 21.3, PD_tr: 67.3}}
pure_error_by_speed:  # the main job (plan seed 2): S with its dof, about the row and replicate means of each speed's 9 rows x 4 heaps
  '0.01': {dof: 24, absLTD: 2.512, SCR: 0.9158, Sq: 0.7123}
  '0.05': {dof: 24, absLTD: 3.143, SCR: 1.646, Sq: 1.027}
  '0.1': {dof: 24, absLTD: 2.18, SCR: 1.911, Sq: 2.801}
pure_error_at_the_fastest_blade:  # S (24 DF) of the 9 rows at 0.1 m/s x 4 heaps, in each of the four replicated main jobs above
  plan_seed_2: {absLTD: 2.18, SCR: 1.911, Sq: 2.801}
  plan_seed_3: {absLTD: 2.6, SCR: 2.677, Sq: 3.03}
  plan_seed_4: {absLTD: 3.45, SCR: 2.47, Sq: 4.959}
  plan_seed_2_rounding: {absLTD: 2.775, SCR: 2.773, Sq: 3.735}
confirmation:  # doe confirm on the main job (plan seed 2): 5 points x 4 heaps, 125 s on 2 cores; predicted (regression on row means) and the mean of the four runs
  optimum_absLTD: {u_tr: 0.01, f_vib: 2000, A_vib: 5, theta_rel: 0, absLTD: [35.43, 32.04], SCR: [93.45, 94.01], Sq: [25.65, 25.70]}
  optimum_SCR: {u_tr: 0.01, f_vib: 2000, A_vib: 5, theta_rel: 10, absLTD: [36.45, 35.04], SCR: [93.16, 92.77], Sq: [25.75, 26.57]}
