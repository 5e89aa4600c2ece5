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
