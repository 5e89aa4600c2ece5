# Table 6 row 25 (0.1 m/s, 2000 Hz, 1 um, 5 deg) at the standard preset (the paper's 1 x 1 mm scene,
# G = 10 MPa, step 33 ns), seeds 1 and 2 (two heaps), the default powder (0.2 / 0.05 mJ/m2, cdt mu_r 0.05):
# `doe sim` of scenes/spreading_trial9.yaml with u_tr 0.1 m/s and A_vib 1 um, one thread, 2026-12-25,
# the binary of 050a16e (the engine unchanged to 89fd26e), on one of the machine's 2 cores
# beside one other run: 19.9 min (heap 15.0, blade 4.9).
# Its heap is row 9's (spreading_trial9_standard.yaml, seed 1: the same 15 843 particles and
# 980 357 steps of the fall). The height map's ten bands along x (the pass's start first; covered
# share / mean height) say where the layer is missing.
commit: 050a16e
table6_row25: {LTD_um: -40.2, SCR_pct: 97.3, Sq_um: 21.3, PD_tr_pct: 67.3, Sa_um: 17.0, Ssk: -0.622, Sku: 3.169}
row25:
  - {run: row25_std_s1, LTD_um: -58.25, SCR_pct: 71.77, Sq_um: 33.61, PD_tr_pct: 68.11, Sa_um: 29.08, Ssk: 0.157, Sku: 1.805, particles_in_layer: 2143, particles_crushed: 6, particles_above_gap: 41, heap_s: 898, blade_s: 294, x_bands_cover_pct_height_um: "56%/24 35%/14 34%/13 55%/25 76%/38 89%/52 94%/62 97%/71 93%/66 84%/49"}
# Seed 2 (15 869 particles; 22.0 min on one core, beside the test suite for 5 of them): its start
# bare as seed 1's. Over the two heaps: LTD -57.2 um (sd 1.5), SCR 73.7 % (sd 2.8), Sq 33.3 um (sd 0.5).
  - {run: row25_std_s2, LTD_um: -56.06, SCR_pct: 75.68, Sq_um: 32.92, PD_tr_pct: 67.62, Sa_um: 28.13, Ssk: 0.082, Sku: 1.875, particles_in_layer: 2312, particles_crushed: 8, particles_above_gap: 51, heap_s: 894, blade_s: 424, x_bands_cover_pct_height_um: "51%/23 35%/14 61%/27 70%/32 85%/46 93%/58 96%/66 97%/73 91%/59 74%/38"}
# Row 9 (seed 1, from spreading_trial9_standard.yaml) against row 25 on the same heap, and Table 6:
# row 25 - row 9: |LTD| +23.6 um (Table 6 +18.7), SCR -22.9 points (-2.0), Sq +8.1 um (+4.9).
row_difference_25_minus_9: {absLTD_um: 23.6, SCR_pct: -22.9, Sq_um: 8.1, table6: {absLTD_um: 18.7, SCR_pct: -2.0, Sq_um: 4.9}}
# What leaves row 25's layer thin: the same scene at G = 1 MPa (3.2 times the step: 6 min a run),
# seed 1, one change a row, and the quick strip (`--fidelity quick`) for comparison. The missing
# layer lies in the first 0.4 mm of the pass (cover 16-61 %); from 0.5 to 0.9 mm every variant
# covers 82-99 % at 46-73 um, near Table 6's fast rows (97 %, about 60 um). Neither the shear modulus, nor the
# adhesion (none at all leaves the start barer), nor the steel's friction (0.34 for 0.2, the
# substrate included), nor the blade's length (0.25 mm for 1) removes that start; the quick strip
# (0.4 x 0.2 mm, periodic) has none. Row 9 at G = 1 MPa has only a slight one (81-88 % in the first
# 0.2 mm). Periodic in y for the side plates keeps the start; the quick strip's bed (250 um from a
# 0.6 mm box) thins it (49-77 % in the first half); the square 0.4 mm long (the 1 mm width, the
# plates, the standard's bed) has none (85-95 % in every band but the last): the start's gap grows
# with the length of bed the blade meets. The compact build (the powder generated from the substrate
# up, a short fall) keeps the start as the fall's heap does. By length (the bands a tenth of it):
# 0.4, 0.6, 0.8 and 1 mm give SCR 89.4, 85.6, 77.5 and 78.7 % and LTD -41.3, -45.1, -52.1 and
# -52.2 um; the bare start appears at 0.6 mm (65-70 % over its first 0.12 mm) and is whole at 0.8.
diagnostics_g1:
  - {run: row9_std_g1_s1, LTD_um: -36.88, SCR_pct: 92.68, Sq_um: 26.76, PD_tr_pct: 67.24, Sa_um: 21.57, Ssk: -0.863, Sku: 3.010, particles_in_layer: 2715, particles_crushed: 23, particles_above_gap: 16, heap_s: 252, blade_s: 999, x_bands_cover_pct_height_um: "81%/48 88%/56 92%/61 91%/56 91%/61 96%/69 95%/66 97%/73 97%/69 91%/66"}
  - {run: row25_std_g1_s1, LTD_um: -52.17, SCR_pct: 78.73, Sq_um: 31.89, PD_tr_pct: 66.33, Sa_um: 27.25, Ssk: -0.220, Sku: 1.843, particles_in_layer: 2234, particles_crushed: 45, particles_above_gap: 31, heap_s: 251, blade_s: 113, x_bands_cover_pct_height_um: "61%/28 37%/15 55%/25 81%/45 89%/55 88%/52 93%/62 94%/66 96%/68 88%/58"}
  - {run: row25_std_g1_nocoh_s1, LTD_um: -58.87, SCR_pct: 72.39, Sq_um: 32.63, PD_tr_pct: 73.19, Sa_um: 28.62, Ssk: 0.075, Sku: 1.675, particles_in_layer: 2781, particles_crushed: 57, particles_above_gap: 12, heap_s: 378, blade_s: 74, x_bands_cover_pct_height_um: "52%/14 16%/4 22%/8 54%/20 90%/45 98%/60 98%/67 99%/70 98%/68 91%/51"}
  - {run: row25_std_g1_r02_s1, LTD_um: -61.20, SCR_pct: 66.72, Sq_um: 33.58, PD_tr_pct: 68.65, Sa_um: 29.88, Ssk: 0.170, Sku: 1.614, particles_in_layer: 2085, particles_crushed: 70, particles_above_gap: 15, heap_s: 268, blade_s: 98, x_bands_cover_pct_height_um: "48%/18 25%/8 9%/2 36%/15 78%/39 94%/57 95%/63 97%/69 96%/63 86%/51"}
  - {run: row25_std_g1_wmu034_s1, LTD_um: -56.03, SCR_pct: 76.02, Sq_um: 31.90, PD_tr_pct: 66.30, Sa_um: 27.47, Ssk: -0.027, Sku: 1.816, particles_in_layer: 2064, particles_crushed: 70, particles_above_gap: 38, heap_s: 270, blade_s: 106, x_bands_cover_pct_height_um: "61%/28 43%/16 51%/23 69%/33 77%/43 90%/54 95%/62 92%/60 93%/64 84%/54"}
  - {run: row25_std_g1_blade025_s1, LTD_um: -51.78, SCR_pct: 78.38, Sq_um: 32.41, PD_tr_pct: 66.30, Sa_um: 27.76, Ssk: -0.210, Sku: 1.830, particles_in_layer: 2241, particles_crushed: 53, particles_above_gap: 38, heap_s: 249, blade_s: 101, x_bands_cover_pct_height_um: "61%/28 37%/16 55%/25 81%/44 88%/55 88%/53 94%/63 95%/67 96%/69 84%/58"}
  - {run: row25_quick_s1, LTD_um: -37.36, SCR_pct: 92.13, Sq_um: 26.29, PD_tr_pct: 68.34, Sa_um: 20.57, Ssk: -0.877, Sku: 3.211, particles_in_layer: 231, particles_crushed: 8, particles_above_gap: 3, heap_s: 10, blade_s: 2, x_bands_cover_pct_height_um: "87%/51 92%/62 92%/59 92%/61 89%/59 94%/68 92%/61 98%/73 93%/61 88%/64"}
  - {run: row25_std_g1_periodic_s1, LTD_um: -54.70, SCR_pct: 77.63, Sq_um: 31.28, PD_tr_pct: 67.28, Sa_um: 26.70, Ssk: -0.134, Sku: 1.828, particles_in_layer: 2126, particles_crushed: 34, particles_above_gap: 26, heap_s: 237, blade_s: 107, x_bands_cover_pct_height_um: "60%/29 37%/14 56%/29 75%/38 87%/51 89%/52 93%/57 95%/64 96%/66 85%/51"}
  - {run: row25_std_g1_quickbed_s1, LTD_um: -54.02, SCR_pct: 77.58, Sq_um: 31.98, PD_tr_pct: 66.57, Sa_um: 27.17, Ssk: -0.089, Sku: 1.896, particles_in_layer: 2054, particles_crushed: 41, particles_above_gap: 38, heap_s: 172, blade_s: 100, x_bands_cover_pct_height_um: "59%/28 49%/24 75%/38 77%/41 71%/35 82%/46 93%/59 97%/71 95%/69 72%/45"}
  - {run: row25_std_g1_len04_s1, LTD_um: -41.25, SCR_pct: 89.44, Sq_um: 29.44, PD_tr_pct: 65.93, Sa_um: 24.22, Ssk: -0.550, Sku: 2.421, particles_in_layer: 1053, particles_crushed: 30, particles_above_gap: 32, heap_s: 96, blade_s: 21, x_bands_cover_pct_height_um: "85%/52 92%/58 94%/61 93%/63 95%/69 94%/65 94%/63 86%/51 84%/56 66%/39"}
  - {run: row25_std_g1_compact_s1, LTD_um: -53.25, SCR_pct: 77.30, Sq_um: 32.81, PD_tr_pct: 66.44, Sa_um: 28.13, Ssk: -0.086, Sku: 1.849, particles_in_layer: 2135, particles_crushed: 52, particles_above_gap: 39, heap_s: 325, blade_s: 111, x_bands_cover_pct_height_um: "63%/31 39%/16 46%/21 81%/42 87%/49 92%/60 94%/63 96%/73 92%/65 78%/45"}
  - {run: row25_std_g1_len06_s1, LTD_um: -45.05, SCR_pct: 85.64, Sq_um: 31.45, PD_tr_pct: 66.22, Sa_um: 26.32, Ssk: -0.367, Sku: 2.117, particles_in_layer: 1466, particles_crushed: 38, particles_above_gap: 39, heap_s: 157, blade_s: 42, x_bands_cover_pct_height_um: "70%/34 65%/32 78%/49 93%/59 96%/67 95%/66 96%/69 90%/63 87%/56 80%/50"}
  - {run: row25_std_g1_len08_s1, LTD_um: -52.10, SCR_pct: 77.45, Sq_um: 32.76, PD_tr_pct: 66.28, Sa_um: 28.19, Ssk: -0.208, Sku: 1.771, particles_in_layer: 1813, particles_crushed: 43, particles_above_gap: 26, heap_s: 199, blade_s: 71, x_bands_cover_pct_height_um: "48%/22 28%/11 53%/26 83%/51 90%/55 94%/63 96%/65 95%/62 94%/64 87%/57"}
# Where the start's layer goes (2026-12-25): row 25 at G = 1 MPa (seed 1 unless named), the binary of
# 94cac66 (the engine's results those of 050a16e: r25g1_base_s1 and r25std_base_s1 repeat
# row25_std_g1_s1 and row25_std_s1 above to every digit), which reports `substrate_slide` (the median
# slide along x of the grains resting on the substrate as the blade starts; a grain removed beyond the
# far plate counts as reaching the far end) and `substrate_slid_fraction` (moved more than d50 = 21 um
# or left). snap25_g1_s1 is r25g1_base_s1 with snapshots every 0.5 ms (the same results; binary of
# 24889e4): half a millisecond in, with the blade 50 um on, the bed from 0.1 to 0.9 mm ahead of it
# moves at 10-80 mm/s, its bottom grains sliding on the steel (their contact points slip at 70-100 %
# of their speed), and the grains below the gap over the square's second to fifth tenths end 220-260
# um further on (median); those that lay on the steel stay in the layer (5 of 713 removed), pushed
# together toward the far plate (those of the second to sixth tenths 170-220 um on, of the first and
# last tenths none). Runs without the slide fields are of that older binary. One or two runs at a
# time on the 2 cores; heap_s and blade_s are their wall times.
substrate_slide_g1:
  # by seed (0.1 m/s, the 1 mm square), and seed 1 at the standard preset's G = 10 MPa
  - {run: r25g1_base_s1, LTD_um: -52.17, SCR_pct: 78.73, Sq_um: 31.89, PD_tr_pct: 66.33, Sa_um: 27.25, Ssk: -0.220, Sku: 1.843, particles_in_layer: 2234, particles_crushed: 45, particles_above_gap: 31, substrate_slide_um: 150.5, substrate_slid_pct: 82.2, heap_s: 245, blade_s: 109, x_bands_cover_pct_height_um: "61%/28 37%/15 55%/25 81%/45 89%/55 88%/52 93%/62 94%/66 96%/68 88%/58"}
  - {run: r25g1_base_s2, LTD_um: -56.49, SCR_pct: 75.89, Sq_um: 31.63, PD_tr_pct: 67.03, Sa_um: 26.87, Ssk: 0.003, Sku: 1.880, particles_in_layer: 2138, particles_crushed: 53, particles_above_gap: 32, substrate_slide_um: 173.9, substrate_slid_pct: 80.5, heap_s: 408, blade_s: 110, x_bands_cover_pct_height_um: "54%/25 44%/19 64%/31 70%/32 75%/39 81%/43 91%/54 94%/65 96%/70 86%/53"}
  - {run: r25g1_base_s3, LTD_um: -54.51, SCR_pct: 74.65, Sq_um: 33.36, PD_tr_pct: 66.96, Sa_um: 28.97, Ssk: -0.075, Sku: 1.718, particles_in_layer: 2060, particles_crushed: 66, particles_above_gap: 39, substrate_slide_um: 158.9, substrate_slid_pct: 79.7, heap_s: 311, blade_s: 237, x_bands_cover_pct_height_um: "52%/24 27%/11 44%/19 76%/44 88%/50 89%/54 94%/63 96%/69 95%/68 81%/51"}
  - {run: r25std_base_s1, LTD_um: -58.25, SCR_pct: 71.77, Sq_um: 33.61, PD_tr_pct: 68.11, Sa_um: 29.08, Ssk: 0.157, Sku: 1.805, particles_in_layer: 2143, particles_crushed: 6, particles_above_gap: 41, substrate_slide_um: 161.1, substrate_slid_pct: 79.4, heap_s: 1263, blade_s: 376, x_bands_cover_pct_height_um: "56%/24 35%/14 34%/13 55%/25 76%/38 89%/52 94%/62 97%/71 93%/66 84%/49"}
  # by the square's length (0.4 mm: two heaps), and the quick strip (0.4 x 0.2 mm, periodic in y) at both speeds
  - {run: r25g1_len04_s1, LTD_um: -41.25, SCR_pct: 89.44, Sq_um: 29.44, PD_tr_pct: 65.93, Sa_um: 24.22, Ssk: -0.550, Sku: 2.421, particles_in_layer: 1053, particles_crushed: 30, particles_above_gap: 32, substrate_slide_um: -0.5, substrate_slid_pct: 6.3, heap_s: 92, blade_s: 22, x_bands_cover_pct_height_um: "85%/52 92%/58 94%/61 93%/63 95%/69 94%/65 94%/63 86%/51 84%/56 66%/39"}
  - {run: r25g1_len04_s2, LTD_um: -46.47, SCR_pct: 86.16, Sq_um: 30.74, PD_tr_pct: 66.19, Sa_um: 25.67, Ssk: -0.294, Sku: 2.143, particles_in_layer: 988, particles_crushed: 31, particles_above_gap: 26, substrate_slide_um: 0.0, substrate_slid_pct: 19.6, heap_s: 128, blade_s: 20, x_bands_cover_pct_height_um: "73%/34 71%/37 88%/60 96%/62 97%/66 96%/69 93%/61 91%/54 80%/46 69%/40"}
  - {run: r25g1_len06_s1, LTD_um: -45.05, SCR_pct: 85.64, Sq_um: 31.45, PD_tr_pct: 66.22, Sa_um: 26.32, Ssk: -0.367, Sku: 2.117, particles_in_layer: 1466, particles_crushed: 38, particles_above_gap: 39, substrate_slide_um: 29.3, substrate_slid_pct: 55.0, heap_s: 263, blade_s: 70, x_bands_cover_pct_height_um: "70%/34 65%/32 78%/49 93%/59 96%/67 95%/66 96%/69 90%/63 87%/56 80%/50"}
  - {run: r25g1_len08_s1, LTD_um: -52.10, SCR_pct: 77.45, Sq_um: 32.76, PD_tr_pct: 66.28, Sa_um: 28.19, Ssk: -0.208, Sku: 1.771, particles_in_layer: 1813, particles_crushed: 43, particles_above_gap: 26, substrate_slide_um: 94.2, substrate_slid_pct: 78.4, heap_s: 333, blade_s: 110, x_bands_cover_pct_height_um: "48%/22 28%/11 53%/26 83%/51 90%/55 94%/63 96%/65 95%/62 94%/64 87%/57"}
  - {run: q25_base_s1, LTD_um: -37.36, SCR_pct: 92.13, Sq_um: 26.29, PD_tr_pct: 68.34, Sa_um: 20.57, Ssk: -0.877, Sku: 3.211, particles_in_layer: 231, particles_crushed: 8, particles_above_gap: 3, substrate_slide_um: -0.1, substrate_slid_pct: 5.5, heap_s: 10, blade_s: 2, x_bands_cover_pct_height_um: "87%/51 92%/62 92%/59 92%/61 89%/59 94%/68 92%/61 98%/73 93%/61 88%/64"}
  - {run: q9_base_s1, LTD_um: -31.15, SCR_pct: 92.77, Sq_um: 26.42, PD_tr_pct: 68.94, Sa_um: 20.30, Ssk: -1.249, Sku: 3.936, particles_in_layer: 243, particles_crushed: 3, particles_above_gap: 5, substrate_slide_um: -2.3, substrate_slid_pct: 1.8, heap_s: 10, blade_s: 15, x_bands_cover_pct_height_um: "89%/61 98%/78 96%/74 94%/66 98%/77 94%/69 97%/73 87%/58 90%/69 80%/59"}
  # by the blade's speed on the 1 mm square: 0.01 m/s (row 9: 2000 Hz, 5 um) and 0.05 m/s (row 25's vibration)
  - {run: r9g1_base_s1, LTD_um: -36.88, SCR_pct: 92.68, Sq_um: 26.76, PD_tr_pct: 67.24, Sa_um: 21.57, Ssk: -0.863, Sku: 3.010, particles_in_layer: 2715, particles_crushed: 23, particles_above_gap: 16, substrate_slide_um: 33.2, substrate_slid_pct: 62.4, heap_s: 390, blade_s: 1525, x_bands_cover_pct_height_um: "81%/48 88%/56 92%/61 91%/56 91%/61 96%/69 95%/66 97%/73 97%/69 91%/66"}
  - {run: r25g1_u005_s1, LTD_um: -50.38, SCR_pct: 83.27, Sq_um: 29.47, PD_tr_pct: 66.88, Sa_um: 24.60, Ssk: -0.370, Sku: 2.070, particles_in_layer: 2344, particles_crushed: 29, particles_above_gap: 12, substrate_slide_um: 91.3, substrate_slid_pct: 74.3, heap_s: 394, blade_s: 314, x_bands_cover_pct_height_um: "71%/37 65%/37 72%/39 76%/39 84%/47 85%/50 95%/59 95%/62 95%/62 90%/61"}
  # a blade that speeds up from rest (blade.ramp 0.2 and 0.5 mm; the quick strip at 0.2 mm), a bed left
  # 80 ms to rest (heap.min_settle_time; 29 ms otherwise)
  - {run: r25g1_ramp02_s1, LTD_um: -57.95, SCR_pct: 73.58, Sq_um: 31.95, PD_tr_pct: 66.38, Sa_um: 27.47, Ssk: 0.047, Sku: 1.826, particles_in_layer: 2018, particles_crushed: 40, particles_above_gap: 33, substrate_slide_um: 152.8, substrate_slid_pct: 79.4, heap_s: 246, blade_s: 126, x_bands_cover_pct_height_um: "65%/34 44%/17 53%/25 44%/19 79%/41 90%/53 93%/62 92%/55 89%/59 83%/53"}
  - {run: r25g1_ramp05_s1, LTD_um: -54.44, SCR_pct: 76.30, Sq_um: 31.99, PD_tr_pct: 66.14, Sa_um: 27.47, Ssk: -0.139, Sku: 1.788, particles_in_layer: 2128, particles_crushed: 32, particles_above_gap: 23, substrate_slide_um: 117.8, substrate_slid_pct: 79.2, heap_s: 312, blade_s: 241, x_bands_cover_pct_height_um: "65%/34 60%/29 59%/32 58%/26 70%/38 80%/44 88%/56 97%/67 97%/69 85%/56"}
  - {run: q25_ramp02_s1, LTD_um: -39.55, SCR_pct: 90.15, Sq_um: 27.36, PD_tr_pct: 68.03, Sa_um: 21.30, Ssk: -0.804, Sku: 2.988, particles_in_layer: 228, particles_crushed: 7, particles_above_gap: 4, substrate_slide_um: -0.1, substrate_slid_pct: 0.0, heap_s: 17, blade_s: 5, x_bands_cover_pct_height_um: "84%/53 99%/81 94%/71 91%/58 86%/60 87%/50 88%/58 84%/50 96%/57 88%/60"}
  - {run: r25g1_rest80_s1, LTD_um: -54.46, SCR_pct: 77.18, Sq_um: 31.57, PD_tr_pct: 66.45, Sa_um: 27.16, Ssk: -0.155, Sku: 1.782, particles_in_layer: 2165, particles_crushed: 66, particles_above_gap: 23, substrate_slide_um: 152.0, substrate_slid_pct: 81.2, heap_s: 747, blade_s: 251, x_bands_cover_pct_height_um: "58%/27 34%/13 61%/29 74%/40 87%/50 87%/49 87%/52 96%/66 96%/68 86%/57"}
  # a substrate that grips harder (both rerun on 94cac66 for their slides: the same metrics to the
  # digit), rolling friction 0.2 on the steel, EDEM's pair (rolling edem, jkr_load hertzian, both
  # contacts), and the snapshot run
  - {run: r25g1_wmu08_s1, LTD_um: -56.51, SCR_pct: 78.19, Sq_um: 30.37, PD_tr_pct: 66.98, Sa_um: 25.85, Ssk: -0.045, Sku: 1.895, particles_in_layer: 2123, particles_crushed: 103, particles_above_gap: 21, substrate_slide_um: 104.3, substrate_slid_pct: 80.7, heap_s: 259, blade_s: 110, x_bands_cover_pct_height_um: "69%/35 56%/23 63%/27 65%/29 75%/37 80%/45 89%/52 94%/59 95%/63 90%/62"}
  - {run: r25g1_wgam02_s1, LTD_um: -54.25, SCR_pct: 77.95, Sq_um: 31.53, PD_tr_pct: 65.49, Sa_um: 26.90, Ssk: -0.129, Sku: 1.847, particles_in_layer: 2156, particles_crushed: 50, particles_above_gap: 30, substrate_slide_um: 102.4, substrate_slid_pct: 78.6, heap_s: 299, blade_s: 124, x_bands_cover_pct_height_um: "65%/32 59%/27 59%/28 67%/31 75%/40 74%/40 90%/58 96%/68 97%/68 91%/63"}
  - {run: r25g1_wmur02_s1, LTD_um: -60.75, SCR_pct: 69.60, Sq_um: 32.14, PD_tr_pct: 67.05, Sa_um: 28.09, Ssk: 0.121, Sku: 1.693, particles_in_layer: 1985, particles_crushed: 51, particles_above_gap: 11, heap_s: 258, blade_s: 137, x_bands_cover_pct_height_um: "65%/29 29%/12 31%/14 49%/25 72%/37 85%/48 81%/44 93%/58 95%/61 90%/61"}
  - {run: r25g1_edempair_s1, LTD_um: -58.60, SCR_pct: 70.91, Sq_um: 32.23, PD_tr_pct: 64.84, Sa_um: 28.15, Ssk: -0.011, Sku: 1.673, particles_in_layer: 2011, particles_crushed: 88, particles_above_gap: 10, heap_s: 240, blade_s: 142, x_bands_cover_pct_height_um: "53%/26 30%/15 40%/20 56%/30 80%/47 82%/44 89%/52 92%/57 95%/61 89%/58"}
  - {run: snap25_g1_s1, LTD_um: -52.17, SCR_pct: 78.73, Sq_um: 31.89, PD_tr_pct: 66.33, Sa_um: 27.25, Ssk: -0.220, Sku: 1.843, particles_in_layer: 2234, particles_crushed: 45, particles_above_gap: 31, heap_s: 242, blade_s: 110, x_bands_cover_pct_height_um: "61%/28 37%/15 55%/25 81%/45 89%/55 88%/52 93%/62 94%/66 96%/68 88%/58"}
  # a heap in front of the blade (heap.footprint 0.5, binary of 881c1e1: the powder dropped over the
  # first half from a 2 mm box); the first run's heap had not come to rest by the 40 ms limit (99 %
  # slower than 13 mm/s), the second's settled in 44 ms (settle_time 100 ms)
  - {run: r25g1_foot05_s1, LTD_um: -56.25, SCR_pct: 74.32, Sq_um: 32.49, PD_tr_pct: 66.52, Sa_um: 28.03, Ssk: -0.018, Sku: 1.783, particles_in_layer: 1942, particles_crushed: 54, particles_above_gap: 22, substrate_slide_um: 150.2, substrate_slid_pct: 76.9, heap_s: 462, blade_s: 147, x_bands_cover_pct_height_um: "57%/26 40%/18 55%/23 61%/31 83%/48 87%/53 93%/59 95%/67 92%/61 76%/48"}
  - {run: r25g1_foot05s_s1, LTD_um: -53.37, SCR_pct: 76.60, Sq_um: 33.07, PD_tr_pct: 66.80, Sa_um: 28.42, Ssk: -0.092, Sku: 1.794, particles_in_layer: 2031, particles_crushed: 57, particles_above_gap: 52, substrate_slide_um: 140.0, substrate_slid_pct: 76.8, heap_s: 522, blade_s: 166, x_bands_cover_pct_height_um: "56%/25 42%/18 57%/25 65%/31 83%/51 93%/59 94%/64 97%/74 94%/67 80%/49"}
  # half the time step (time_step_fraction 0.1 for the preset's 0.2; the engine of c234556, run
  # 2026-12-25, 739 s on one core): the slide is not the integration's
  - {run: r25g1_dt01_s1, LTD_um: -54.96, SCR_pct: 76.56, Sq_um: 31.90, PD_tr_pct: 67.02, particles_in_layer: 2174, particles_crushed: 39, particles_above_gap: 30, substrate_slide_um: 157.2, substrate_slid_pct: 80.6, heap_s: 539, blade_s: 200}
  # Schiller-Naumann drag in still air (air_drag true, heap.rest_speed 2 mm/s as the drag requires; the
  # heap had reached 99 % slower than 5.65 mm/s by the 40 ms limit; 643 s on one core): the air does
  # not hold the bed either
  - {run: r25g1_drag_s1, LTD_um: -53.57, SCR_pct: 77.29, Sq_um: 31.98, PD_tr_pct: 66.84, particles_in_layer: 1902, particles_crushed: 55, particles_above_gap: 23, substrate_slide_um: 150.3, substrate_slid_pct: 79.9, heap_s: 500, blade_s: 143}
  # the steel contact at extremes (2026-12-25, one core each): a work of adhesion to steel of 2 mJ/m2
  # (40 times) holds the bottom (30 um) and leaves the layer as thin, its start better covered and its
  # middle thinner; friction 5 on steel still slides 101 um
  - {run: r25g1_wgam2_s1, LTD_um: -55.76, SCR_pct: 81.17, Sq_um: 30.62, PD_tr_pct: 67.43, particles_in_layer: 2114, particles_crushed: 89, particles_above_gap: 27, substrate_slide_um: 29.6, substrate_slid_pct: 56.2, heap_s: 291, blade_s: 130, x_bands_cover_pct_height_um: "76%/41 65%/26 72%/31 77%/37 78%/37 78%/34 85%/43 86%/51 95%/66 94%/72"}
  - {run: r25g1_wmu5_s1, LTD_um: -57.52, SCR_pct: 75.27, Sq_um: 31.75, PD_tr_pct: 66.99, particles_in_layer: 2017, particles_crushed: 313, particles_above_gap: 30, substrate_slide_um: 100.8, substrate_slid_pct: 75.6, heap_s: 251, blade_s: 103}
