# Both angles of the paper's powder over the two works of adhesion (issue 21): a first map, one seed
# a point unless said. Each run is `doe sim` of scenes/repose_large.yaml or scenes/drum_powder.yaml
# (threads: 1) with contact.work_of_adhesion and wall_contact.work_of_adhesion set as listed, at
# commit 9a1a0d4 (2026-12-18; the engine and both scenes are unchanged since), one core each on this
# machine's 2 cores shared with other work; wall times include that sharing. Angles in degrees.
repose_scene: scenes/repose_large.yaml   # 12 000 generated, 8 971 in the heap
drum_scene: scenes/drum_powder.yaml      # 1 397 particles, 1 mm drum, 30 rpm, 0.3 of a turn
measured: {repose_angle: 25.8, avalanche_angle: 36.7}
points:
  - gamma_particle_mJ_m2: 0.2
    gamma_steel_mJ_m2: 0.01
    seed: 1
    repose: {repose_angle: 20.94, fit_r2: 0.951, wall_s: 726}
    drum: {avalanche_angle: 29.59, rest_angle: 24.76, dynamic_angle: 27.25, avalanches: 8, wall_s: 1327}
  - gamma_particle_mJ_m2: 0.2
    gamma_steel_mJ_m2: 0.027
    seed: 1
    repose: {repose_angle: 24.68, fit_r2: 0.979, wall_s: 1628}
    drum: {avalanche_angle: 36.31, rest_angle: 30.33, dynamic_angle: 33.34, avalanches: 7, wall_s: 1335}
  - gamma_particle_mJ_m2: 0.2
    gamma_steel_mJ_m2: 0.027
    seed: 2
    repose: {repose_angle: 25.52, fit_r2: 0.967, wall_s: 733}
    drum: {avalanche_angle: 44.57, rest_angle: 39.39, dynamic_angle: 41.81, avalanches: 10, wall_s: 1641}
  - gamma_particle_mJ_m2: 0.25
    gamma_steel_mJ_m2: 0.027
    seed: 1
    repose: {repose_angle: 26.04, fit_r2: 0.923, wall_s: 1062}
    drum: {avalanche_angle: 39.31, rest_angle: 33.63, dynamic_angle: 36.47, avalanches: 7, wall_s: 1613}
  # Seeds 3 and up at (0.2, 0.027), 2026-12-18 (ninth session), commit 389156c's engine (unchanged
  # since for these scenes), one core each beside other work (the drum runs shared the machine
  # with builds and test suites; wall times include that):
  - gamma_particle_mJ_m2: 0.2
    gamma_steel_mJ_m2: 0.027
    seed: 3
    repose: {repose_angle: 20.55, fit_r2: 0.969, wall_s: 640}
    drum: {avalanche_angle: 37.27, rest_angle: 31.97, dynamic_angle: 35.03, avalanches: 6, wall_s: 1062}
  - gamma_particle_mJ_m2: 0.2
    gamma_steel_mJ_m2: 0.027
    seed: 4
    drum: {avalanche_angle: 36.23, rest_angle: 30.47, dynamic_angle: 33.07, avalanches: 6, wall_s: 1232}
  - gamma_particle_mJ_m2: 0.2
    gamma_steel_mJ_m2: 0.027
    seed: 5
    drum: {avalanche_angle: 41.08, rest_angle: 36.38, dynamic_angle: 38.67, avalanches: 7, wall_s: 1754}
  - gamma_particle_mJ_m2: 0.2
    gamma_steel_mJ_m2: 0.027
    seed: 6
    drum: {avalanche_angle: 37.35, rest_angle: 30.69, dynamic_angle: 34.27, avalanches: 7, wall_s: 1928}
  - gamma_particle_mJ_m2: 0.2
    gamma_steel_mJ_m2: 0.027
    seed: 4
    repose: {repose_angle: 22.65, fit_r2: 0.961, wall_s: 1309}
  - gamma_particle_mJ_m2: 0.2
    gamma_steel_mJ_m2: 0.027
    seed: 5
    repose: {repose_angle: 23.13, fit_r2: 0.963, wall_s: 1284}
# At (0.2, 0.027): drum seeds 1-6 36.31, 44.57, 37.27, 36.23, 41.08, 37.35 (mean 38.80, sd 3.34);
# repose seeds 1-5 24.68, 25.52, 20.55, 22.65, 23.13 (mean 23.31, sd 1.93).
# The defaults (0.2 / 0.05), from the engine page: repose 25.6 (mean of seeds 1 and 2), drum 45.9
# (seed 1: 6 avalanches, rest 39.0).
# EDEM's contact pair (issue 21's suspects: its rolling friction, the load its JKR friction sees),
# 2026-12-23, at (0.2, 0.027), seed 1, one core each beside other work: the scenes above with
# `rolling: edem` in both contacts and `jkr_load` as listed (the repulsive and effective runs with
# the binary of df339ec, the hertzian ones with that of 1684d15, which adds the choice and computes
# the others as before). The energies are (0.2, 0.027) unless listed.
edem_points:
  - rolling: edem
    jkr_load: repulsive   # max(F_JKR, 0): no friction nor rolling resistance at zero applied load
    seed: 1
    drum: {settled: false, note: "99 % of the particles still above 7.66 mm/s after 200 ms", wall_s: 234}
    repose: {settled: false, note: "99 % of the particles still above 7.83 mm/s after 300 ms", wall_s: 2632}
  - rolling: edem
    jkr_load: effective   # |F_JKR + 2 F_po|, the default
    seed: 1
    drum: {avalanche_angle: 51.31, rest_angle: 44.86, dynamic_angle: 49.00, avalanches: 3, wall_s: 1321}
    repose: {repose_angle: 90.0, note: "the column stood (heap radius the cylinder's, fit r2 0.28)", wall_s: 510}
  - rolling: edem
    jkr_load: hertzian    # the JKR force's repulsive term, 4 F_po at zero applied load (EDEM's reading)
    seed: 1
    drum: {avalanche_angle: 56.03, rest_angle: 52.13, dynamic_angle: 53.70, avalanches: 7, wall_s: 1385}
    repose: {repose_angle: 90.0, note: "the column stood (fit r2 0.32)", wall_s: 350}
  # EDEM's pair (rolling edem, jkr_load hertzian) at lower energies, seed 1:
  - rolling: edem
    jkr_load: hertzian
    gamma_particle_mJ_m2: 0.1
    gamma_steel_mJ_m2: 0.0135
    seed: 1
    repose: {repose_angle: 30.65, fit_r2: 0.962, heap_radius_mm: 0.906, wall_s: 483}
    drum: {avalanche_angle: 55.66, rest_angle: 46.41, dynamic_angle: 52.03, avalanches: 4, wall_s: 1240}
  - rolling: edem
    jkr_load: hertzian
    gamma_particle_mJ_m2: 0.05
    gamma_steel_mJ_m2: 0.00675
    seed: 1
    repose: {repose_angle: 22.85, fit_r2: 0.945, heap_radius_mm: 0.976, wall_s: 704}
# With EDEM's pair the heap's 25.8 deg lies between a quarter and half of the cdt energies, while
# the drum stays near 56 deg at the two energies run (the quarter's drum run was stopped unfinished).
# EDEM's pair at half the cdt energies with lower rolling friction (mu_r in both contacts),
# 2026-12-24, the binary of 84bff70 (the same bits as 58b1071's for these scenes), one core each,
# the two cores shared by two such runs or by builds:
edem_rolling_points:
  - rolling: edem
    jkr_load: hertzian
    gamma_particle_mJ_m2: 0.1
    gamma_steel_mJ_m2: 0.0135
    rolling_friction: 0.025
    seed: 1
    drum: {avalanche_angle: 41.47, rest_angle: 31.22, dynamic_angle: 47.15, avalanches: 5, wall_s: 565}
    repose: {repose_angle: 23.86, fit_r2: 0.947, heap_radius_mm: 1.002, wall_s: 272}
  - rolling: edem
    jkr_load: hertzian
    gamma_particle_mJ_m2: 0.1
    gamma_steel_mJ_m2: 0.0135
    rolling_friction: 0.025
    seed: 2
    drum: {avalanche_angle: 47.81, rest_angle: 36.71, dynamic_angle: 47.64, avalanches: 3, wall_s: 560}
    repose: {repose_angle: 20.92, fit_r2: 0.979, heap_radius_mm: 1.000, wall_s: 247}
  - rolling: edem
    jkr_load: hertzian
    gamma_particle_mJ_m2: 0.1
    gamma_steel_mJ_m2: 0.0135
    rolling_friction: 0.025
    seed: 3
    drum: {avalanche_angle: 49.19, rest_angle: 45.06, dynamic_angle: 49.61, avalanches: 8, wall_s: 504}
  - rolling: edem
    jkr_load: hertzian
    gamma_particle_mJ_m2: 0.1
    gamma_steel_mJ_m2: 0.0135
    rolling_friction: 0.0125
    seed: 1
    drum: {avalanche_angle: 49.24, rest_angle: 41.98, dynamic_angle: 45.95, avalanches: 6, wall_s: 556}
  - rolling: edem
    jkr_load: hertzian
    gamma_particle_mJ_m2: 0.1
    gamma_steel_mJ_m2: 0.0135
    rolling_friction: 0.0125
    seed: 2
    drum: {avalanche_angle: 49.70, rest_angle: 42.75, dynamic_angle: 48.15, avalanches: 5, wall_s: 560}
  # The same with jkr_load effective (|F + 2 F_po|) in both contacts, mu_r 0.025, the binary of
  # 6db74dc (same bits as 58b1071's for these scenes):
  - rolling: edem
    jkr_load: effective
    gamma_particle_mJ_m2: 0.1
    gamma_steel_mJ_m2: 0.0135
    rolling_friction: 0.025
    seed: 1
    drum: {avalanche_angle: 42.08, rest_angle: 38.76, dynamic_angle: 40.61, avalanches: 4, wall_s: 600}
    repose: {repose_angle: 16.81, fit_r2: 0.933, heap_radius_mm: 1.022, wall_s: 367}
  - rolling: edem
    jkr_load: effective
    gamma_particle_mJ_m2: 0.1
    gamma_steel_mJ_m2: 0.0135
    rolling_friction: 0.025
    seed: 2
    drum: {avalanche_angle: 45.43, rest_angle: 40.43, dynamic_angle: 44.49, avalanches: 3, wall_s: 585}
  # cdt's rolling (mu_r 0.05) with EDEM's friction load (jkr_load hertzian) at the cdt energies
  # (0.2, 0.027), the binary of 6db74dc:
  - rolling: cdt
    jkr_load: hertzian
    gamma_particle_mJ_m2: 0.2
    gamma_steel_mJ_m2: 0.027
    rolling_friction: 0.05
    seed: 1
    drum: {avalanche_angle: 51.39, rest_angle: 45.96, dynamic_angle: 47.90, avalanches: 10, wall_s: 401}
    repose: {repose_angle: 22.69, fit_r2: 0.965, heap_radius_mm: 1.0, wall_s: 229}
# At (0.1, 0.0135) with EDEM's pair: mu_r 0.05 drum 55.66 (seed 1), heap 30.65; mu_r 0.025 drum
# seeds 1-3 41.47, 47.81, 49.19 (mean 46.16, sd 4.1), heap seeds 1-2 23.86, 20.92 (mean 22.39);
# mu_r 0.0125 drum seeds 1-2 49.24, 49.70 (mean 49.47). Halving mu_r from 0.05 takes about 9 deg
# off the drum and 8 off the heap; halving it again takes nothing more off the drum, which stays
# near 46-50 deg, 10 above the measured 36.7, while the heap lies at or below the measured 25.8.
# With jkr_load effective in place of hertzian (mu_r 0.025): drum seeds 1-2 42.08, 45.43 (mean
# 43.76, against 44.64 for hertzian's seeds 1-2), heap seed 1 16.81 (against 23.86): the load the
# friction sees moves the heap by 7 deg and the drum by less than its seeds scatter.
# With cdt's rolling at (0.2, 0.027), seed 1, hertzian in place of effective takes the drum from
# 36.31 to 51.39 and the heap from 24.68 to 22.69 (within the heap's seed scatter, sd 1.9): with
# cdt the friction load sets the drum, with EDEM's rolling at half the energies it does not.
# The drum's slice twice as long along the axis (drum: {width: 0.3 mm}, about 3 000 particles in
# place of 1 400; a "size" of the test), cdt + effective at (0.2, 0.027), seeds 1-3, 2026-12-24,
# the binary of 74aac9c, one core each beside other work:
drum_width_points:
  - drum_width_mm: 0.3
    gamma_particle_mJ_m2: 0.2
    gamma_steel_mJ_m2: 0.027
    seed: 1
    drum: {avalanche_angle: 37.35, rest_angle: 32.78, dynamic_angle: 35.03, avalanches: 7, particles: 2936, wall_s: 1006}
  - drum_width_mm: 0.3
    gamma_particle_mJ_m2: 0.2
    gamma_steel_mJ_m2: 0.027
    seed: 2
    drum: {avalanche_angle: 38.72, rest_angle: 34.60, dynamic_angle: 37.46, avalanches: 8, particles: 3140, wall_s: 1432}
  - drum_width_mm: 0.3
    gamma_particle_mJ_m2: 0.2
    gamma_steel_mJ_m2: 0.027
    seed: 3
    drum: {avalanche_angle: 36.66, rest_angle: 32.54, dynamic_angle: 34.96, avalanches: 7, particles: 2968, wall_s: 974}
# 0.3 mm slice, seeds 1-3: 37.35, 38.72, 36.66 (mean 37.58, sd 1.05); the 0.15 mm slice at the
# same point, seeds 1-6: mean 38.80, sd 3.34 (seeds 1-3: 36.31, 44.57, 37.27). The two widths agree
# within 1.2 deg (the difference's standard error 1.5), and the wider slice scatters a third as
# much at twice the cost a run: for a given standard error it costs a fifth of the narrow one's
# runs. The two-energy calibration uses it (its journal: plans/reference-runs/powder_calibration.jsonl).
# The heap's two estimators on the same five heaps (cdt + effective at (0.2, 0.027), seeds 1-5,
# 2026-12-24, the binary of 36633fa, one core each beside the calibration): repose_angle (the
# highest tops over every azimuth, as before: each value the same to the last digit as the runs
# above, made at 9a1a0d4 and 389156c) and repose_angle_sectors (eight sectors fitted on their own,
# averaged; sector_sd their spread within the heap):
heap_estimator_points:
  - {seed: 1, repose_angle: 24.68, repose_angle_sectors: 23.43, sector_sd: 1.79, fit_r2: 0.979, heap_radius_mm: 0.892, wall_s: 326}
  - {seed: 2, repose_angle: 25.52, repose_angle_sectors: 22.73, sector_sd: 3.97, fit_r2: 0.967, heap_radius_mm: 0.869, wall_s: 363}
  - {seed: 3, repose_angle: 20.55, repose_angle_sectors: 20.70, sector_sd: 2.38, fit_r2: 0.969, heap_radius_mm: 0.915, wall_s: 349}
  - {seed: 4, repose_angle: 22.65, repose_angle_sectors: 21.10, sector_sd: 3.17, fit_r2: 0.961, heap_radius_mm: 0.870, wall_s: 336}
  - {seed: 5, repose_angle: 23.13, repose_angle_sectors: 22.12, sector_sd: 2.30, fit_r2: 0.963, heap_radius_mm: 0.880, wall_s: 320}
# Envelope: mean 23.30, sd 1.93; sectors: mean 22.01, sd 1.13. The sector mean scatters about 40 %
# less over seeds (a third of the variance: for one standard error a third of the heaps), and lies
# 1.3 deg below the envelope, which follows each heap's highest side. Five heaps a side: the
# variance ratio 2.9 is suggestive, not yet proven (an F test at 4 and 4 degrees of freedom gives
# p = 0.16).
# The heap's size (2026-12-24, the binary of a048b78, one core each beside the calibration; wall
# times include that sharing): scenes/repose_wide.yaml (ring 0.6 mm, 2.4 mm high: 1.5 times
# repose_large.yaml in every length, 40 500 generated, about 30 700 kept) against repose_large.yaml
# at the same energies and seeds. cdt + effective (the defaults). Angles in degrees.
heap_size_points:
  - {ring_mm: 0.6, gamma_particle_mJ_m2: 0.26, gamma_steel_mJ_m2: 0.01, seed: 1, repose_angle: 18.85, repose_angle_sectors: 18.68, sector_sd: 1.79, fit_r2: 0.978, heap_radius_mm: 1.353, particles: 30668, wall_s: 1579}
  - {ring_mm: 0.6, gamma_particle_mJ_m2: 0.26, gamma_steel_mJ_m2: 0.01, seed: 2, repose_angle: 18.97, repose_angle_sectors: 19.65, sector_sd: 1.83, fit_r2: 0.935, heap_radius_mm: 1.363, particles: 30745, wall_s: 1597}
  - {ring_mm: 0.6, gamma_particle_mJ_m2: 0.26, gamma_steel_mJ_m2: 0.01, seed: 3, repose_angle: 21.57, repose_angle_sectors: 19.90, sector_sd: 3.07, fit_r2: 0.944, heap_radius_mm: 1.354, particles: 30706, wall_s: 1071}
# The 0.4 mm heap at the same point (the calibration's journal, seeds 1-4): 27.64, 29.21, 25.67,
# 23.29 (mean 26.45, sd 2.55). The 0.6 mm heap: mean 19.80, sd 1.54 (sectors 19.41, sd 0.65): 6.7
# deg lower, the difference's standard error 1.5 deg.
# The 0.6 mm heap at 0.36 / 0.01 mJ/m2, seed 1: more compact, no steeper.
  - {ring_mm: 0.6, gamma_particle_mJ_m2: 0.36, gamma_steel_mJ_m2: 0.01, seed: 1, repose_angle: 18.76, repose_angle_sectors: 18.88, sector_sd: 2.84, fit_r2: 0.936, heap_radius_mm: 1.165, wall_s: 1136}
# Without cohesion (Gamma 0 for particles and steel; `cohesion: none` in both contacts), seed 1:
  - {ring_mm: 0.4, cohesion: none, rolling: cdt, seed: 1, repose_angle: 2.55, repose_angle_sectors: 2.24, fit_r2: 0.576, heap_radius_mm: 1.840, particles: 8971, wall_s: 510}
  - {ring_mm: 0.4, cohesion: none, rolling: edem, seed: 1, repose_angle: 3.26, repose_angle_sectors: 3.18, fit_r2: 0.747, heap_radius_mm: 1.712, particles: 8971, wall_s: 564}
  - {ring_mm: 0.4, cohesion: none, rolling: cdt, rolling_friction: 0.2, seed: 1, repose_angle: 11.73, repose_angle_sectors: 10.70, fit_r2: 0.963, heap_radius_mm: 1.082, particles: 8971, wall_s: 261}
  - {ring_mm: 0.4, cohesion: none, rolling: cdt, rolling_friction: 0.4, seed: 1, repose_angle: 14.48, repose_angle_sectors: 14.14, fit_r2: 0.969, heap_radius_mm: 1.027, particles: 8971, wall_s: 453}
  - {ring_mm: 0.4, cohesion: none, rolling: cdt, lift_speed_mm_s: 10, seed: 1, repose_angle: 6.62, repose_angle_sectors: 5.80, fit_r2: 0.916, heap_radius_mm: 1.301, particles: 8971, wall_s: 450}
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.26, gamma_steel_mJ_m2: 0.01, lift_speed_mm_s: 10, seed: 1, repose_angle: 22.40, repose_angle_sectors: 22.70, fit_r2: 0.961, heap_radius_mm: 0.822, wall_s: 490}
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.26, gamma_steel_mJ_m2: 0.01, lift_speed_mm_s: 10, seed: 2, repose_angle: 23.68, repose_angle_sectors: 24.42, fit_r2: 0.926, heap_radius_mm: 0.781, wall_s: 473}
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.26, gamma_steel_mJ_m2: 0.01, lift_speed_mm_s: 10, seed: 3, repose_angle: 21.67, repose_angle_sectors: 22.21, fit_r2: 0.908, heap_radius_mm: 0.813, wall_s: 599}
# At 10 mm/s seeds 1-3: mean 22.58, sd 1.02; the same seeds at 50 mm/s (the journal): 27.64,
# 29.21, 25.67 (mean 27.51): 5.24, 5.53, 4.00 deg lower seed for seed.
# (rolling_friction set in both contacts; lift_speed 50 mm/s, the default, unless listed.) Without adhesion the powder runs out over the steel floor (heap radius 4.3-4.6 ring radii against
# 2.2 with it) with either rolling rule at mu_r = 0.05: in this model the heap's slope is cohesion's
# alone, and cohesion against weight is what a heap's size changes.
# The lift's speed and the heap's size together, rolling friction with little adhesion, and air
# drag (2026-12-24, eighteenth session; the binaries of 1b66801, and of 2348cf2 for air_drag, the
# same bits for these scenes; one core each, the two shared by two such runs and by builds and
# tests, so wall times are long). Scenes: repose_large.yaml / repose_wide.yaml with the keys listed
# (lift_speed, rolling_friction and cohesion in both contacts, air_drag); the drum:
# drum_powder_wide.yaml.
lift_and_size_points:
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.26, gamma_steel_mJ_m2: 0.01, lift_speed_mm_s: 5, seed: 1, repose_angle: 25.07, repose_angle_sectors: 25.07, sector_sd: 2.29, fit_r2: 0.976, heap_radius_mm: 0.808, particles: 8971, wall_s: 1239}
  - {ring_mm: 0.6, gamma_particle_mJ_m2: 0.26, gamma_steel_mJ_m2: 0.01, lift_speed_mm_s: 10, seed: 1, repose_angle: 20.39, repose_angle_sectors: 19.23, sector_sd: 2.01, fit_r2: 0.945, heap_radius_mm: 1.182, particles: 30668, wall_s: 3221}
  - {ring_mm: 0.4, cohesion: none, rolling_friction: 0.4, lift_speed_mm_s: 10, seed: 1, repose_angle: 15.81, repose_angle_sectors: 15.87, sector_sd: 1.66, fit_r2: 0.924, heap_radius_mm: 0.835, particles: 8971, wall_s: 616}
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.16, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.3, lift_speed_mm_s: 10, seed: 1, repose_angle: 31.72, repose_angle_sectors: 31.01, sector_sd: 3.74, fit_r2: 0.917, heap_radius_mm: 0.853, particles: 8971, wall_s: 611}
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.1, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.3, lift_speed_mm_s: 10, seed: 1, repose_angle: 30.91, repose_angle_sectors: 29.16, sector_sd: 1.92, fit_r2: 0.958, heap_radius_mm: 0.879, particles: 8971, wall_s: 395}
  - {drum_width_mm: 0.3, gamma_particle_mJ_m2: 0.16, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.3, seed: 1, avalanche_angle: 35.31, rest_angle: 30.74, dynamic_angle: 34.16, avalanches: 1, particles: 2936, wall_s: 1392}
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.26, gamma_steel_mJ_m2: 0.01, lift_speed_mm_s: 10, air_drag: true, rest_speed_mm_s: 5, seed: 1, repose_angle: 32.07, repose_angle_sectors: 22.08, sector_sd: 6.31, fit_r2: 0.103, heap_radius_mm: 0.664, particles: 8971, wall_s: 867}
  - {ring_mm: 0.6, gamma_particle_mJ_m2: 0.26, gamma_steel_mJ_m2: 0.01, lift_speed_mm_s: 10, seed: 2, repose_angle: 16.49, repose_angle_sectors: 17.17, sector_sd: 2.04, fit_r2: 0.965, heap_radius_mm: 1.178, particles: 30745, wall_s: 2861}
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.3, gamma_steel_mJ_m2: 0.017, lift_speed_mm_s: 10, seed: 1, repose_angle: 90.0, repose_angle_sectors: 90.0, sector_sd: 4.91, fit_r2: 0.374, heap_radius_mm: 0.397, particles: 8971, wall_s: 401, stand_in: true}
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.3, gamma_steel_mJ_m2: 0.017, lift_speed_mm_s: 10, seed: 2, repose_angle: 90.0, repose_angle_sectors: 90.0, sector_sd: 3.63, fit_r2: 0.089, heap_radius_mm: 0.397, particles: 8947, wall_s: 382, stand_in: true}
  - {ring_mm: 0.6, gamma_particle_mJ_m2: 0.26, gamma_steel_mJ_m2: 0.01, lift_speed_mm_s: 10, seed: 3, repose_angle: 18.72, repose_angle_sectors: 18.32, sector_sd: 1.47, fit_r2: 0.991, heap_radius_mm: 1.213, particles: 30706, wall_s: 2899}
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.05, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.15, lift_speed_mm_s: 10, seed: 1, repose_angle: 21.14, repose_angle_sectors: 20.97, fit_r2: 0.992, heap_radius_mm: 0.816, wall_s: 368}  # its JSON lost with the session's machine; figures from its log
# At 10 mm/s and 0.26 / 0.01: the 0.6 mm heap seeds 1-3 20.39, 16.49, 18.72 (mean 18.53, sd 1.96)
# against the 0.4 mm heap's 22.40, 23.68, 21.67 (mean 22.58, sd 1.02; heap_size_points): 4.05 deg
# lower (the difference's standard error 1.28), where at 50 mm/s it was 6.7. At 0.30 / 0.017 both
# 0.4 mm columns stood at 10 mm/s (stand-ins, 90 deg). At mu_r 0.3 the 0.4 mm heap barely moves
# with the particles' energy (30.91 at 0.10, 31.72 at 0.16 mJ/m2). The heap in air (air_drag) was
# measured while its fines still fell (rest speed 5 mm/s above their 2.87 mm/s terminal speed; fit
# R^2 0.10): not a result, and such a scene is now refused.
# Rolling friction 0.2 (both contacts, cdt) with little adhesion (0.07 / 0.01 mJ/m2), the heap's
# lift at 10 mm/s (2026-12-24, nineteenth session; the binary of 1f06a2b: the heap's flank fitted
# to the particles at rest, moving_left_out the grains left out; the drum's code is unchanged from
# 13fd8c8; one core each, the two shared by two or three such runs, so wall times are long).
# The drum: drum_powder_wide.yaml (0.3 mm slice, 0.3 of a turn) unless its radius is listed.
rolling_points:
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, lift_speed_mm_s: 10, seed: 1, repose_angle: 26.14, repose_angle_sectors: 24.56, sector_sd: 2.47, fit_r2: 0.975, heap_radius_mm: 0.84, particles: 8971, moving_left_out: 3, wall_s: 352}
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, lift_speed_mm_s: 10, seed: 2, repose_angle: 31.11, repose_angle_sectors: 27.74, sector_sd: 3.16, fit_r2: 0.988, heap_radius_mm: 0.822, particles: 8947, moving_left_out: 9, wall_s: 344}
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, lift_speed_mm_s: 10, seed: 3, repose_angle: 28.66, repose_angle_sectors: 27.12, sector_sd: 2.53, fit_r2: 0.966, heap_radius_mm: 0.846, particles: 8847, moving_left_out: 2, wall_s: 359}
  - {ring_mm: 0.6, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, lift_speed_mm_s: 10, seed: 2, repose_angle: 22.84, repose_angle_sectors: 22.68, sector_sd: 2.09, fit_r2: 0.991, heap_radius_mm: 1.169, particles: 30745, moving_left_out: 0, wall_s: 2375}
  - {drum_radius_mm: 0.5, drum_width_mm: 0.3, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, seed: 1, avalanche_angle: 35.18, rest_angle: 31.58, dynamic_angle: 33.3, avalanches: 7, first_avalanche: 36.26, particles: 2936, wall_s: 1058}
  - {drum_radius_mm: 0.5, drum_width_mm: 0.3, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, seed: 2, avalanche_angle: 43.17, rest_angle: null, dynamic_angle: 38.64, avalanches: 1, first_avalanche: 43.17, particles: 3140, wall_s: 1345}
  - {drum_radius_mm: 0.5, drum_width_mm: 0.3, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, seed: 3, avalanche_angle: 40.14, rest_angle: 35.32, dynamic_angle: 35.87, avalanches: 11, first_avalanche: 33.57, particles: 2968, wall_s: 905}
  - {drum_radius_mm: 0.75, drum_width_mm: 0.2, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, seed: 1, avalanche_angle: 34.96, rest_angle: 31.52, dynamic_angle: 33.1, avalanches: 5, first_avalanche: 33.95, particles: 4464, wall_s: 1335}
  - {drum_radius_mm: 0.75, drum_width_mm: 0.2, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, seed: 2, avalanche_angle: 29.51, rest_angle: 24.93, dynamic_angle: 28.06, avalanches: 6, first_avalanche: 4.26, particles: 4758, wall_s: 1679}
# (seed 2's first peak, 4.26 deg, is the settled surface dropping 2 deg as the drum starts, counted
# as an avalanche: the other five average 34.56)
# The 0.4 mm heap at mu_r 0.3 and 0.10 / 0.01 mJ/m2 (lift_and_size_points) again, the flank fitted
# to the resting particles: the envelope the same to the last digit, the sectors 29.46 in place of
# 29.16 (39 grains left out).
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.1, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.3, lift_speed_mm_s: 10, seed: 1, repose_angle: 30.91, repose_angle_sectors: 29.46, sector_sd: 2.28, fit_r2: 0.958, heap_radius_mm: 0.879, particles: 8971, moving_left_out: 39, wall_s: 367}
# Without adhesion at mu_r 0.4 (cohesion: none in both contacts, lift 10 mm/s), both sizes; the 0.4
# mm heap again with the flank fitted to the resting particles (the same to the last digit as in
# lift_and_size_points, 9 grains left out):
  - {ring_mm: 0.4, cohesion: none, rolling_friction: 0.4, lift_speed_mm_s: 10, seed: 1, repose_angle: 15.81, repose_angle_sectors: 15.87, sector_sd: 1.66, fit_r2: 0.924, heap_radius_mm: 0.835, particles: 8971, moving_left_out: 9, wall_s: 379}
  - {ring_mm: 0.6, cohesion: none, rolling_friction: 0.4, lift_speed_mm_s: 10, seed: 1, repose_angle: 18.33, repose_angle_sectors: 17.70, sector_sd: 0.95, fit_r2: 0.987, heap_radius_mm: 1.236, particles: 30668, moving_left_out: 28, wall_s: 2160}
# At mu_r 0.2 and 0.07 / 0.01: the 0.4 mm heap seeds 1-3 26.14, 31.11, 28.66 (mean 28.64, sd 2.49;
# sectors 24.56, 27.74, 27.12: mean 26.47, sd 1.69) against 25.8 measured; the 0.6 mm heap 22.84
# (seed 2; seed 1 stopped to take the measurement's fix, not rerun): 5.8 deg lower. The 1 mm drum
# seeds 1-3 35.18, 43.17, 40.14 (mean 39.50, sd 4.03) against 36.7; the 1.5 mm drum 34.96 and 34.56
# (seeds 1-2, the second without its settling drop). Without adhesion (mu_r 0.4) the 0.6 mm heap
# lies 2.5 deg above the 0.4 mm one (18.33 against 15.81): with adhesion the larger heap is the
# flatter one, by more.
# At mu_r 0.2 with less adhesion, 0.05 / 0.01 mJ/m2 (seed 1, the same binary, each alone on a
# core): the 0.4 mm heap 4.6 deg lower than at 0.07 / 0.01, the drum 0.3 deg higher.
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.05, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, lift_speed_mm_s: 10, seed: 1, repose_angle: 21.5, repose_angle_sectors: 22.54, sector_sd: 2.93, fit_r2: 0.944, heap_radius_mm: 0.795, particles: 8971, moving_left_out: 0, wall_s: 350}
  - {drum_radius_mm: 0.5, drum_width_mm: 0.3, gamma_particle_mJ_m2: 0.05, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, seed: 1, avalanche_angle: 35.44, rest_angle: 33.0, dynamic_angle: 34.17, avalanches: 6, first_avalanche: 35.96, particles: 2936, wall_s: 877}
# The 0.6 mm heap (scenes/repose_wide.yaml) at mu_r 0.2 and 0.07 / 0.01 mJ/m2, seeds 1 and 3 (seed
# 1 stopped for the fit's fix before, made again; 42-44 min, one core beside one or two other runs):
# with seed 2's 22.84, the mean is 24.03 (sd 1.92; sectors 23.21).
  - {ring_mm: 0.6, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, lift_speed_mm_s: 10, seed: 1, repose_angle: 26.24, repose_angle_sectors: 23.86, sector_sd: 1.97, fit_r2: 0.99, heap_radius_mm: 1.181, particles: 30668, moving_left_out: 3, wall_s: 2667}
  - {ring_mm: 0.6, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, lift_speed_mm_s: 10, seed: 3, repose_angle: 23.0, repose_angle_sectors: 23.08, sector_sd: 1.49, fit_r2: 0.988, heap_radius_mm: 1.165, particles: 30706, moving_left_out: 1, wall_s: 2531}
# Without adhesion at mu_r 0.2 (cohesion: none in both contacts, lift 10 mm/s), the 0.4 mm heap:
# the limit the coarse-grained heaps below approach (a cohesionless heap is the same at any scale
# at the same Froude number; the moduli aside).
  - {ring_mm: 0.4, cohesion: none, rolling_friction: 0.2, lift_speed_mm_s: 10, seed: 1, repose_angle: 11.73, repose_angle_sectors: 11.93, sector_sd: 0.89, fit_r2: 0.925, heap_radius_mm: 0.902, particles: 8971, moving_left_out: 1, wall_s: 526}

# Coarse-grained heaps (issue 21, 2026-12-24): the 0.4 mm heap (scenes/repose_large.yaml, 12 000
# generated) at mu_r 0.2 in both contacts and the powder's 0.07 / 0.01 mJ/m2, every length of it
# (ring, diameters, skin) k times and the works of adhesion k times (what `coarse_grain: k` does),
# with the lift speed, the rest speed (5 mm/s), rest_time (5 ms) and the settling times sqrt(k)
# times (the same Froude number). The runs wrote the scaled keys out (before the key existed;
# `coarse_grain: k` runs the same scene, test ACoarseGrainedHeapIsTheScaledPowder); a seed places
# the grains as at k = 1, scaled. Binary of d4c3178 / a5edf16 (the same bits for the heap), one
# core each beside one or two other runs. k = 1 is the rolling_points rows above (seeds 1-3:
# 26.14, 31.11, 28.66). Means (sd): k 1.5 24.15 (1.81), 2.5 19.32 (0.84), 5 16.04 (0.84), 10 14.97
# (0.64, two seeds); the excess over the cohesionless 11.73 falls as about 16.1 k^-0.74.
coarse_grained_points:
  - {coarse_grain: 1.5, ring_mm: 0.6, lift_speed_mm_s: 12.2474, seed: 1, repose_angle: 25.18, repose_angle_sectors: 22.85, sector_sd: 2.53, fit_r2: 0.965, heap_radius_mm: 1.219, particles: 8971, moving_left_out: 0, wall_s: 467}
  - {coarse_grain: 1.5, ring_mm: 0.6, lift_speed_mm_s: 12.2474, seed: 2, repose_angle: 22.06, repose_angle_sectors: 21.86, sector_sd: 2.01, fit_r2: 0.941, heap_radius_mm: 1.194, particles: 8947, moving_left_out: 1, wall_s: 349}
  - {coarse_grain: 1.5, ring_mm: 0.6, lift_speed_mm_s: 12.2474, seed: 3, repose_angle: 25.20, repose_angle_sectors: 23.63, sector_sd: 2.14, fit_r2: 0.966, heap_radius_mm: 1.260, particles: 8847, moving_left_out: 0, wall_s: 331}
  - {coarse_grain: 2.5, ring_mm: 1, lift_speed_mm_s: 15.8114, seed: 1, repose_angle: 19.98, repose_angle_sectors: 19.46, sector_sd: 1.62, fit_r2: 0.966, heap_radius_mm: 2.059, particles: 8971, moving_left_out: 2, wall_s: 300}
  - {coarse_grain: 2.5, ring_mm: 1, lift_speed_mm_s: 15.8114, seed: 2, repose_angle: 18.37, repose_angle_sectors: 18.06, sector_sd: 2.44, fit_r2: 0.966, heap_radius_mm: 2.051, particles: 8947, moving_left_out: 0, wall_s: 283}
  - {coarse_grain: 2.5, ring_mm: 1, lift_speed_mm_s: 15.8114, seed: 3, repose_angle: 19.61, repose_angle_sectors: 18.18, sector_sd: 2.15, fit_r2: 0.982, heap_radius_mm: 2.097, particles: 8847, moving_left_out: 0, wall_s: 286}
  - {coarse_grain: 5, ring_mm: 2, lift_speed_mm_s: 22.3607, seed: 1, repose_angle: 15.63, repose_angle_sectors: 15.16, sector_sd: 1.00, fit_r2: 0.974, heap_radius_mm: 4.298, particles: 8971, moving_left_out: 0, wall_s: 248}
  - {coarse_grain: 5, ring_mm: 2, lift_speed_mm_s: 22.3607, seed: 2, repose_angle: 17.00, repose_angle_sectors: 15.35, sector_sd: 1.24, fit_r2: 0.960, heap_radius_mm: 4.251, particles: 8947, moving_left_out: 0, wall_s: 209}
  - {coarse_grain: 5, ring_mm: 2, lift_speed_mm_s: 22.3607, seed: 3, repose_angle: 15.48, repose_angle_sectors: 14.78, sector_sd: 1.15, fit_r2: 0.956, heap_radius_mm: 4.243, particles: 8847, moving_left_out: 2, wall_s: 193}
  - {coarse_grain: 10, ring_mm: 4, lift_speed_mm_s: 31.6228, seed: 1, repose_angle: 15.43, repose_angle_sectors: 14.27, sector_sd: 1.45, fit_r2: 0.966, heap_radius_mm: 8.708, particles: 8971, moving_left_out: 0, wall_s: 185}
  - {coarse_grain: 10, ring_mm: 4, lift_speed_mm_s: 31.6228, seed: 2, repose_angle: 14.52, repose_angle_sectors: 13.56, sector_sd: 1.26, fit_r2: 0.977, heap_radius_mm: 8.751, particles: 8947, moving_left_out: 0, wall_s: 183}
  # k = 10 lifted at 10 mm/s, not the Froude number's 31.6 (a lift 10 times slower in its terms):
  - {coarse_grain: 10, ring_mm: 4, lift_speed_mm_s: 10, seed: 1, repose_angle: 18.50, repose_angle_sectors: 17.89, sector_sd: 1.51, fit_r2: 0.966, heap_radius_mm: 7.463, particles: 8971, moving_left_out: 0, wall_s: 445}
# Without adhesion at mu_r 0.2, the 0.6 mm heap (scenes/repose_wide.yaml, lift 10 mm/s, seed 1; 40
# min on one core beside another run): 1.8 deg above the 0.4 mm heap's 11.73, the grain count's.
cohesionless_size_points:
  - {ring_mm: 0.6, cohesion: none, rolling_friction: 0.2, lift_speed_mm_s: 10, seed: 1, repose_angle: 13.54, repose_angle_sectors: 13.04, sector_sd: 0.69, fit_r2: 0.976, heap_radius_mm: 1.338, particles: 30668, moving_left_out: 10, wall_s: 2370}
# scenes/repose_laboratory.yaml (coarse_grain 25: a 10 mm ring, 40 mm high, the 0.4 mm heap's
# 12 000 particles; the key itself, binary of 454bdd8 and later), lifted at 10 mm/s (a Froude number
# 25 times below the 0.4 mm heap's at 10 mm/s) and at 50 mm/s (the same Froude number), and without
# adhesion at 10 mm/s; 2-8 min a run on one core.
laboratory_heap_points:
  - {coarse_grain: 25, ring_mm: 10, lift_speed_mm_s: 50, seed: 1, repose_angle: 13.82, repose_angle_sectors: 12.90, sector_sd: 1.92, fit_r2: 0.979, heap_radius_mm: 22.27, particles: 8971, moving_left_out: 2, wall_s: 128}
  - {coarse_grain: 25, ring_mm: 10, lift_speed_mm_s: 10, seed: 1, repose_angle: 21.08, repose_angle_sectors: 20.37, sector_sd: 2.79, fit_r2: 0.984, heap_radius_mm: 18.47, particles: 8971, moving_left_out: 2, wall_s: 449}
  - {coarse_grain: 25, ring_mm: 10, lift_speed_mm_s: 10, seed: 2, repose_angle: 20.23, repose_angle_sectors: 18.72, sector_sd: 1.56, fit_r2: 0.964, heap_radius_mm: 18.65, particles: 8947, moving_left_out: 5, wall_s: 470}
  - {coarse_grain: 25, ring_mm: 10, lift_speed_mm_s: 10, seed: 3, repose_angle: 21.29, repose_angle_sectors: 20.25, sector_sd: 1.15, fit_r2: 0.963, heap_radius_mm: 18.96, particles: 8847, moving_left_out: 5, wall_s: 416}
  # rolling friction 0.4 in both contacts in place of 0.2:
  - {coarse_grain: 25, ring_mm: 10, rolling_friction: 0.4, lift_speed_mm_s: 10, seed: 1, repose_angle: 18.85, repose_angle_sectors: 19.01, sector_sd: 1.66, fit_r2: 0.938, heap_radius_mm: 18.34, particles: 8971, moving_left_out: 4, wall_s: 427}
  - {coarse_grain: 25, ring_mm: 10, cohesion: none, lift_speed_mm_s: 10, seed: 1, repose_angle: 17.64, repose_angle_sectors: 18.02, sector_sd: 1.35, fit_r2: 0.934, heap_radius_mm: 19.04, particles: 8971, moving_left_out: 2, wall_s: 403}
# Coarse-grained drums: the 1 mm drum of scenes/drum_powder_wide.yaml (0.3 mm slice, 30 rpm, 0.3 of
# a turn) at the same powder, radius, slice and diameters k times, the works of adhesion k times,
# the rotation rate divided by sqrt(k) and the settling times, rest speed and measuring interval
# times sqrt(k) (the same Froude number), avalanches counted from the drum's first lift (a5edf16);
# `doe sim --artifacts` kept each angle history (not committed). k = 1 is rolling_points (seeds 1-3:
# 35.18, 43.17, 40.14). Means: k 2.5 33.58 (sd 1.04).
coarse_grained_drums:
  - {coarse_grain: 2.5, drum_radius_mm: 1.25, drum_width_mm: 0.75, rotation_rpm: 18.97, seed: 1, avalanche_angle: 34.45, rest_angle: 31.24, dynamic_angle: 32.90, avalanches: 3, first_avalanche: 33.36, particles: 2936, wall_s: 686}
  - {coarse_grain: 2.5, drum_radius_mm: 1.25, drum_width_mm: 0.75, rotation_rpm: 18.97, seed: 2, avalanche_angle: 33.85, rest_angle: null, dynamic_angle: 32.91, avalanches: 1, first_avalanche: 33.85, particles: 3140, wall_s: 725}
  - {coarse_grain: 2.5, drum_radius_mm: 1.25, drum_width_mm: 0.75, rotation_rpm: 18.97, seed: 3, avalanche_angle: 32.44, rest_angle: 28.56, dynamic_angle: 30.38, avalanches: 2, first_avalanche: 32.45, particles: 2968, wall_s: 652}
  - {coarse_grain: 5, drum_radius_mm: 2.5, drum_width_mm: 1.5, rotation_rpm: 13.42, seed: 1, avalanches: 0, steepest_angle: 32.4, initial_angle: 2.9, wall_s: 497}  # no avalanche in 0.3 of a turn: the run stopped so (require_avalanche)
# The shear modulus (issue 21's suspect: the calibration at G = 1 MPa, the paper's trials at 10 MPa),
# 2026-12-25, the binary of 050a16e (the engine unchanged to 89fd26e), one core each beside one
# other run. The 0.4 mm heap (scenes/repose_large.yaml, lift 10 mm/s) at G = 10 MPa in place of 1
# (step 3.3 times shorter: about 2 million steps, 18-21 min a run); k = 1 rows of `rolling_points`
# are the same scene at 1 MPa (seeds 1-2: 26.14, 31.11). At the same energies the stiffer grains'
# heap lies 3.3 and 5.3 deg flatter (seeds 1-2, paired; mean 24.3 against 28.6); the energies times
# 10^0.4 = 2.51 (the rule that keeps JKR's work of separation, Gamma^(5/3) R^(4/3) / E*^(2/3)) put
# it 10 deg above the 1 MPa heap (36.34): the angle at 10 MPa follows neither the same energies nor
# that rule, so the standard preset's powder needs its own calibration at its own G.
shear_modulus_points:
  - {shear_modulus_MPa: 10, ring_mm: 0.4, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, lift_speed_mm_s: 10.0, seed: 1, repose_angle: 22.85, repose_angle_sectors: 22.64, sector_sd: 3.43, fit_r2: 0.943, heap_radius_mm: 0.841, particles: 8971, moving_left_out: 6, wall_s: 1262}
  - {shear_modulus_MPa: 10, ring_mm: 0.4, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, lift_speed_mm_s: 10.0, seed: 2, repose_angle: 25.82, repose_angle_sectors: 24.56, sector_sd: 1.64, fit_r2: 0.967, heap_radius_mm: 0.852, particles: 8947, moving_left_out: 12, wall_s: 1146}
  - {shear_modulus_MPa: 10, ring_mm: 0.4, gamma_particle_mJ_m2: 0.1758, gamma_steel_mJ_m2: 0.0251, rolling_friction: 0.2, lift_speed_mm_s: 10.0, seed: 1, repose_angle: 36.34, repose_angle_sectors: 33.63, sector_sd: 4.14, fit_r2: 0.929, heap_radius_mm: 0.867, particles: 8971, moving_left_out: 86, wall_s: 1241}
  # The 1 mm drum (scenes/drum_powder_wide.yaml, 0.3 mm slice, 0.3 of a turn) at 10 MPa, seed 1 (45
  # min on one core): 1.8 deg above the 1 MPa drum's 35.18 at seed 1, within the drum's seed scatter
  # there (sd 4.0): the stiffness moves the heap, hardly the drum.
  - {shear_modulus_MPa: 10, drum_radius_mm: 0.5, drum_width_mm: 0.3, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, seed: 1, avalanche_angle: 36.98, rest_angle: 32.67, dynamic_angle: 36.11, avalanches: 5, first_avalanche: 36.51, particles: 2936, wall_s: 2682}
  # The paper's fixed friction (cdt mu_r 0.05 in both contacts, 0.34 / 0.2) at 0.2 / 0.027 mJ/m2,
  # both moduli, lift 10 mm/s, seed 1: 2.0 deg flatter at 10 MPa.
  - {shear_modulus_MPa: 1, ring_mm: 0.4, gamma_particle_mJ_m2: 0.2, gamma_steel_mJ_m2: 0.027, rolling_friction: 0.05, lift_speed_mm_s: 10.0, seed: 1, repose_angle: 21.31, repose_angle_sectors: 22.08, sector_sd: 3.11, fit_r2: 0.959, heap_radius_mm: 0.85, particles: 8971, moving_left_out: 52, wall_s: 409}
  - {shear_modulus_MPa: 10, ring_mm: 0.4, gamma_particle_mJ_m2: 0.2, gamma_steel_mJ_m2: 0.027, rolling_friction: 0.05, lift_speed_mm_s: 10.0, seed: 1, repose_angle: 19.28, repose_angle_sectors: 19.26, sector_sd: 1.13, fit_r2: 0.951, heap_radius_mm: 0.959, particles: 8971, moving_left_out: 76, wall_s: 1106}
# The laboratory heap (scenes/repose_laboratory.yaml, coarse_grain 25, lift 10 mm/s) at the
# paper's fixed friction (mu_r 0.05) and 0.2 / 0.027 mJ/m2 (times 25 by the key), seed 1: 18.28
# deg, where the 0.4 mm heap at that set lies at 21.3 (above): the paper's set too falls short of
# 25.8 at the laboratory's size. Sliding friction 0.5 in both contacts stopped twice with two
# grains pressed half a radius into each other (at step fractions 0.3 and 0.15, t = 0.07 and 0.02
# s): at k = 25 and G = 1 MPa the weight of the fill (a ring 40 mm high) on the small grains'
# force chains (a 0.13 mm grain under a few mN) is near that overlap by Hertz alone, so the
# laboratory heap's G should grow with k (k times keeps the overlaps' share of a grain) before
# friction is tried there.
laboratory_paper_friction_points:
  - {coarse_grain: 25, ring_mm: 10.0, gamma_particle_mJ_m2: 0.2, gamma_steel_mJ_m2: 0.027, rolling_friction: 0.05, lift_speed_mm_s: 10.0, seed: 1, repose_angle: 18.28, repose_angle_sectors: 18.76, sector_sd: 1.77, fit_r2: 0.956, heap_radius_mm: 20.27, particles: 8971, moving_left_out: 0, wall_s: 447}
# The two-angle pair of the calibration's six points (0.27 / 0.017 mJ/m2: its drum reaches 36.7 at
# the steel's 0.017, its heap 25.8 near 0.27; interpolated, not fitted), the paper's friction, the
# 0.4 mm heap at 50 mm/s as in the calibration (2026-12-25, the binary of 19c3c3f, one core each
# beside another run): 29.30 and 17.39 deg at seeds 1-2 (sectors 26.60 and 22.83, the second heap
# lopsided: sector sd 6.9): near the energies at which the columns stand the heap scatters by 12 deg.
two_angle_pair_points:
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.27, gamma_steel_mJ_m2: 0.017, rolling_friction: 0.05, lift_speed_mm_s: 50, floor: steel, seed: 1, repose_angle: 29.30, repose_angle_sectors: 26.60, sector_sd: 4.60, fit_r2: 0.956, heap_radius_mm: 0.786, particles: 8971, moving_left_out: 88, wall_s: 282}
  - {ring_mm: 0.4, gamma_particle_mJ_m2: 0.27, gamma_steel_mJ_m2: 0.017, rolling_friction: 0.05, lift_speed_mm_s: 50, floor: steel, seed: 2, repose_angle: 17.39, repose_angle_sectors: 22.83, sector_sd: 6.85, fit_r2: 0.917, heap_radius_mm: 0.754, particles: 8947, moving_left_out: 88, wall_s: 396}
# The heap's base (2026-12-25, twenty-fifth session; the binaries of 19c3c3f and, for floor:
# powder, c801fe1, which gives the steel floor's bits unchanged: the 0.4 mm heap at 0.2 / 0.027
# mJ/m2, seed 1, 24.68 / 23.43 deg as in heap_estimator_points; one core each beside one to three
# other runs). steel_friction is wall_contact.friction (the floor's and the cylinder's); floor:
# powder rests the heap on a plane with the particles' own material and contact law. The coarse
# heaps are coarse_grained_points' scene (k = 2.5: ring 1 mm, lift, rest speed and times sqrt(k)).
# Cohesionless at mu_r 0.2 (lift 10 mm/s): 11.73 on the steel's 0.2 (rolling_points), 10.89 with
# epsd2's spring, 12.23 with the grains' friction 0.5, 19.47 with the steel's 0.5, 17.61 on the
# powder. At 0.07 / 0.01 mJ/m2, mu_r 0.2, the 0.4 mm heap against its copy 2.5 times larger
# (seeds 1-2): on the steel's 0.2 28.6 against 19.2 (rolling_points, coarse_grained_points: 9.4
# apart), on the steel's 0.5 33.05 against 28.21 (4.9), on the powder 31.33 against 30.81 (0.5;
# sectors 31.32 against 29.97). On the powder, one seed: 0.035 / 0.005 mJ/m2 at mu_r 0.2 29.06
# against 25.83, at mu_r 0.1 23.19 against 19.29; the paper's mu_r 0.05 at 0.1 / 0.025 mJ/m2 25.69
# against 17.85. The laboratory heap (k = 25, 10 mm/s) on the powder at 0.07 / 0.01: 22.93 (20.9 on
# steel over three seeds).
floor_points:
  - {ring_mm: 0.4, cohesion: none, rolling: epsd2, rolling_friction: 0.2, lift_speed_mm_s: 10, floor: steel, seed: 1, repose_angle: 10.89, repose_angle_sectors: 11.34, sector_sd: 0.96, fit_r2: 0.961, heap_radius_mm: 0.900, particles: 8971, moving_left_out: 2, wall_s: 536}
  - {ring_mm: 0.4, cohesion: none, rolling_friction: 0.2, friction: 0.5, lift_speed_mm_s: 10, floor: steel, seed: 1, repose_angle: 12.23, repose_angle_sectors: 12.54, sector_sd: 0.90, fit_r2: 0.993, heap_radius_mm: 0.888, particles: 8971, moving_left_out: 4, wall_s: 473}
  - {ring_mm: 0.4, cohesion: none, rolling_friction: 0.2, steel_friction: 0.5, lift_speed_mm_s: 10, floor: steel, seed: 1, repose_angle: 19.47, repose_angle_sectors: 18.66, sector_sd: 3.11, fit_r2: 0.954, heap_radius_mm: 0.724, particles: 8971, moving_left_out: 1, wall_s: 393}
  - {coarse_grain: 1, ring_mm: 0.4, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, steel_friction: 0.5, lift_speed_mm_s: 10, floor: steel, seed: 1, repose_angle: 33.54, repose_angle_sectors: 31.02, sector_sd: 2.94, fit_r2: 0.984, heap_radius_mm: 0.766, particles: 8971, moving_left_out: 6, wall_s: 363}
  - {coarse_grain: 2.5, ring_mm: 1, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, steel_friction: 0.5, lift_speed_mm_s: 15.8114, floor: steel, seed: 1, repose_angle: 30.36, repose_angle_sectors: 27.29, sector_sd: 2.64, fit_r2: 0.982, heap_radius_mm: 1.835, particles: 8971, moving_left_out: 0, wall_s: 252}
  - {coarse_grain: 1, ring_mm: 0.4, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, steel_friction: 0.5, lift_speed_mm_s: 10, floor: steel, seed: 2, repose_angle: 32.56, repose_angle_sectors: 31.53, sector_sd: 3.02, fit_r2: 0.990, heap_radius_mm: 0.767, particles: 8947, moving_left_out: 23, wall_s: 399}
  - {coarse_grain: 2.5, ring_mm: 1, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, steel_friction: 0.5, lift_speed_mm_s: 15.8114, floor: steel, seed: 2, repose_angle: 26.05, repose_angle_sectors: 25.53, sector_sd: 2.97, fit_r2: 0.973, heap_radius_mm: 1.861, particles: 8947, moving_left_out: 8, wall_s: 276}
  - {coarse_grain: 1, ring_mm: 0.4, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, lift_speed_mm_s: 10, floor: powder, seed: 1, repose_angle: 29.46, repose_angle_sectors: 30.01, sector_sd: 3.40, fit_r2: 0.984, heap_radius_mm: 0.744, particles: 8971, moving_left_out: 13, wall_s: 351}
  - {coarse_grain: 2.5, ring_mm: 1, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, lift_speed_mm_s: 15.8114, floor: powder, seed: 1, repose_angle: 31.01, repose_angle_sectors: 29.83, sector_sd: 2.08, fit_r2: 0.976, heap_radius_mm: 1.796, particles: 8971, moving_left_out: 3, wall_s: 250}
  - {coarse_grain: 1, ring_mm: 0.4, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, lift_speed_mm_s: 10, floor: powder, seed: 2, repose_angle: 33.20, repose_angle_sectors: 32.63, sector_sd: 2.31, fit_r2: 0.989, heap_radius_mm: 0.751, particles: 8947, moving_left_out: 1, wall_s: 392}
  - {coarse_grain: 2.5, ring_mm: 1, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, lift_speed_mm_s: 15.8114, floor: powder, seed: 2, repose_angle: 30.61, repose_angle_sectors: 30.11, sector_sd: 2.40, fit_r2: 0.965, heap_radius_mm: 1.757, particles: 8947, moving_left_out: 7, wall_s: 255}
  - {coarse_grain: 25, ring_mm: 10, gamma_particle_mJ_m2: 0.07, gamma_steel_mJ_m2: 0.01, rolling_friction: 0.2, lift_speed_mm_s: 10, floor: powder, shear_modulus_MPa: 1, seed: 1, repose_angle: 22.93, repose_angle_sectors: 24.93, sector_sd: 2.09, fit_r2: 0.977, heap_radius_mm: 15.522, particles: 8971, moving_left_out: 5, wall_s: 453}
  - {coarse_grain: 1, ring_mm: 0.4, gamma_particle_mJ_m2: 0.1, gamma_steel_mJ_m2: 0.025, rolling_friction: 0.05, lift_speed_mm_s: 10, floor: powder, seed: 1, repose_angle: 25.69, repose_angle_sectors: 24.44, sector_sd: 1.93, fit_r2: 0.989, heap_radius_mm: 0.777, particles: 8971, moving_left_out: 2, wall_s: 523}
  - {coarse_grain: 1, ring_mm: 0.4, cohesion: none, rolling_friction: 0.2, lift_speed_mm_s: 10, floor: powder, seed: 1, repose_angle: 17.61, repose_angle_sectors: 16.79, sector_sd: 2.37, fit_r2: 0.967, heap_radius_mm: 0.752, particles: 8971, moving_left_out: 4, wall_s: 538}
  - {coarse_grain: 1, ring_mm: 0.4, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.2, lift_speed_mm_s: 10, floor: powder, seed: 1, repose_angle: 29.06, repose_angle_sectors: 27.84, sector_sd: 1.55, fit_r2: 0.993, heap_radius_mm: 0.724, particles: 8971, moving_left_out: 3, wall_s: 394}
  - {coarse_grain: 2.5, ring_mm: 1, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.2, lift_speed_mm_s: 15.8114, floor: powder, seed: 1, repose_angle: 25.83, repose_angle_sectors: 24.44, sector_sd: 1.73, fit_r2: 0.955, heap_radius_mm: 1.775, particles: 8971, moving_left_out: 4, wall_s: 257}
  - {coarse_grain: 1, ring_mm: 0.4, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.1, lift_speed_mm_s: 10, floor: powder, seed: 1, repose_angle: 23.19, repose_angle_sectors: 21.57, sector_sd: 2.12, fit_r2: 0.952, heap_radius_mm: 0.741, particles: 8971, moving_left_out: 3, wall_s: 402}
  - {coarse_grain: 2.5, ring_mm: 1, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.1, lift_speed_mm_s: 15.8114, floor: powder, seed: 1, repose_angle: 19.29, repose_angle_sectors: 19.30, sector_sd: 1.75, fit_r2: 0.969, heap_radius_mm: 1.888, particles: 8971, moving_left_out: 1, wall_s: 406}
  - {coarse_grain: 2.5, ring_mm: 1, gamma_particle_mJ_m2: 0.1, gamma_steel_mJ_m2: 0.025, rolling_friction: 0.05, lift_speed_mm_s: 15.8114, floor: powder, seed: 1, repose_angle: 17.85, repose_angle_sectors: 18.33, sector_sd: 2.47, fit_r2: 0.965, heap_radius_mm: 1.924, particles: 8971, moving_left_out: 1, wall_s: 390}
  # The main job's mu_r 0.15 powder (main_job_powder.yaml) on the powder, seed 1: 26.65 against 20.48.
  - {coarse_grain: 1, ring_mm: 0.4, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.15, lift_speed_mm_s: 10, floor: powder, seed: 1, repose_angle: 26.65, repose_angle_sectors: 26.02, sector_sd: 1.33, fit_r2: 0.930, heap_radius_mm: 0.733, particles: 8971, moving_left_out: 3, wall_s: 367}
  - {coarse_grain: 2.5, ring_mm: 1, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.15, lift_speed_mm_s: 15.8114, floor: powder, seed: 1, repose_angle: 20.48, repose_angle_sectors: 21.06, sector_sd: 1.97, fit_r2: 0.982, heap_radius_mm: 1.826, particles: 8971, moving_left_out: 8, wall_s: 257}
# The 1 mm drum (drum_powder_wide.yaml, steel wall) at 0.035 / 0.005 mJ/m2 and mu_r 0.2, seed 1:
# 34.36 deg (6.4 % under 36.7; at 0.07 / 0.01 the same seed gave 35.18, the three seeds' mean 39.5).
floor_drum_points:
  - {drum_radius_mm: 0.5, drum_width_mm: 0.3, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.2, seed: 1, avalanche_angle: 34.36, rest_angle: 31.39, dynamic_angle: 32.90, avalanches: 6, first_avalanche: 33.37, particles: 2936, wall_s: 940}
# The heap on its powder at two real sizes, and a powder near both angles (2026-12-25, twenty-sixth
# session; the binary of ca86953, one core each, two or three runs on the 2 cores). Rolling friction
# 0.15 in both contacts (cdt), 0.035 / 0.005 mJ/m2 (particles / steel), lift 10 mm/s; the 0.4 mm
# heap is scenes/repose_powder_floor.yaml, the 0.6 mm one scenes/repose_wide.yaml with the same keys
# (3.4 times the particles), the coarse copy k = 1.5 the 0.4 mm heap scaled as in
# coarse_grained_points (ring, lift, rest speed and times by sqrt(k)). Seed 1 of the 0.4 mm heap is
# floor_points' 26.65.
powder_floor_points:
  - {ring_mm: 0.6, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.15, lift_speed_mm_s: 10, floor: powder, seed: 1, repose_angle: 27.25, repose_angle_sectors: 26.06, sector_sd: 1.51, fit_r2: 0.991, heap_radius_mm: 1.038, particles: 30668, moving_left_out: 3, wall_s: 2418}
  - {coarse_grain: 1, ring_mm: 0.4, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.15, lift_speed_mm_s: 10, floor: powder, seed: 2, repose_angle: 27.36, repose_angle_sectors: 28.39, sector_sd: 3.19, fit_r2: 0.967, heap_radius_mm: 0.716, particles: 8947, moving_left_out: 3, wall_s: 449}
  - {coarse_grain: 1, ring_mm: 0.4, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.15, lift_speed_mm_s: 10, floor: powder, seed: 3, repose_angle: 27.51, repose_angle_sectors: 27.50, sector_sd: 1.91, fit_r2: 0.977, heap_radius_mm: 0.719, particles: 8847, moving_left_out: 2, wall_s: 413}
  - {coarse_grain: 1.5, ring_mm: 0.6, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.15, lift_speed_mm_s: 12.2474, floor: powder, seed: 1, repose_angle: 24.71, repose_angle_sectors: 25.31, sector_sd: 1.95, fit_r2: 0.970, heap_radius_mm: 1.084, particles: 8971, moving_left_out: 1, wall_s: 364}
# The rolling friction (both contacts, tied) calibrated against 25.8 deg on this 0.4 mm heap, three
# seeds a point (`doe calibrate` as in the scene's header; its journal
# plans/reference-runs/powder_floor_calibration.jsonl, 9 runs, commit ca86953 plus the calibration's
# ties, 51 min on the 2 cores beside a drum): mu_r 0.10 gave 23.93 deg (sd 0.93; 23.19, 23.62,
# 24.98), 0.15 gave 27.17 (the runs above, the same bits), 0.1288 gave 26.12 (sd 1.15; 25.80, 25.18,
# 27.40); the answer 0.1245 +- 0.0079 from the seeds' scatter. Sectors: 22.99, 27.30, 24.74.
# The drums (scenes/drum_powder_wide.yaml, steel wall, with the keys listed; the 1.5 mm drum its
# radius 0.75 mm and slice 0.2 mm as in rolling_points) and one drum lined with the powder (its wall
# given the particles' material, G 1 MPa, and contact law: friction 0.34, restitution 0.5, 0.035
# mJ/m2): the bed turned with the wall.
powder_floor_drum_points:
  - {drum_radius_mm: 0.5, drum_width_mm: 0.3, wall: steel, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.15, seed: 1, avalanche_angle: 35.87, rest_angle: 30.58, dynamic_angle: 34.80, avalanches: 4, first_avalanche: 34.69, particles: 2936, wall_s: 1032}
  - {drum_radius_mm: 0.5, drum_width_mm: 0.3, wall: steel, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.15, seed: 2, avalanche_angle: 36.31, rest_angle: 33.16, dynamic_angle: 34.81, avalanches: 6, first_avalanche: 36.16, particles: 3140, wall_s: 1315}
  - {drum_radius_mm: 0.5, drum_width_mm: 0.3, wall: steel, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.15, seed: 3, avalanche_angle: 31.32, rest_angle: 27.82, dynamic_angle: 29.60, avalanches: 6, first_avalanche: 31.10, particles: 2968, wall_s: 1253}
  - {drum_radius_mm: 0.75, drum_width_mm: 0.2, wall: steel, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.15, seed: 1, avalanche_angle: 33.80, rest_angle: 30.50, dynamic_angle: 32.37, avalanches: 5, first_avalanche: 32.87, particles: 4464, wall_s: 1625}
  - {drum_radius_mm: 0.5, drum_width_mm: 0.3, wall: powder, gamma_particle_mJ_m2: 0.035, rolling_friction: 0.15, seed: 1, avalanche_angle: 55.33, rest_angle: 49.57, dynamic_angle: 55.92, avalanches: 9, first_avalanche: 50.08, particles: 2936, wall_s: 1077}
# At the heap's calibrated rolling friction (0.125, both contacts), the 1 mm drum, seeds 1-2:
  - {drum_radius_mm: 0.5, drum_width_mm: 0.3, wall: steel, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.125, seed: 1, avalanche_angle: 32.36, rest_angle: 29.22, dynamic_angle: 30.72, avalanches: 6, first_avalanche: 31.48, particles: 2936, wall_s: 1177}
  - {drum_radius_mm: 0.5, drum_width_mm: 0.3, wall: steel, gamma_particle_mJ_m2: 0.035, gamma_steel_mJ_m2: 0.005, rolling_friction: 0.125, seed: 2, avalanche_angle: 33.80, rest_angle: 30.57, dynamic_angle: 32.44, avalanches: 5, first_avalanche: 33.27, particles: 3140, wall_s: 1247}
# The paper's rolling friction 0.05 with half the default energies (0.1 / 0.025 mJ/m2) on the powder:
# the 0.4 mm heap, seeds 2-3 (seed 1, 25.69, in floor_points), and the 1 mm drum (steel wall), seed 1.
paper_rolling_powder_floor_points:
  - {coarse_grain: 1, ring_mm: 0.4, gamma_particle_mJ_m2: 0.1, gamma_steel_mJ_m2: 0.025, rolling_friction: 0.05, lift_speed_mm_s: 10, floor: powder, seed: 2, repose_angle: 23.06, repose_angle_sectors: 23.08, sector_sd: 2.64, fit_r2: 0.979, heap_radius_mm: 0.783, particles: 8947, moving_left_out: 6, wall_s: 361}
  - {coarse_grain: 1, ring_mm: 0.4, gamma_particle_mJ_m2: 0.1, gamma_steel_mJ_m2: 0.025, rolling_friction: 0.05, lift_speed_mm_s: 10, floor: powder, seed: 3, repose_angle: 26.67, repose_angle_sectors: 24.62, sector_sd: 2.22, fit_r2: 0.983, heap_radius_mm: 0.814, particles: 8847, moving_left_out: 0, wall_s: 407}
  - {drum_radius_mm: 0.5, drum_width_mm: 0.3, wall: steel, gamma_particle_mJ_m2: 0.1, gamma_steel_mJ_m2: 0.025, rolling_friction: 0.05, seed: 1, avalanche_angle: 39.01, rest_angle: 33.78, dynamic_angle: 36.60, avalanches: 7, first_avalanche: 39.38, particles: 2936, wall_s: 936}
