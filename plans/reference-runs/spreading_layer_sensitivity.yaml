# What the quick layer follows (issues 19 and 21), 2026-12-25: Table 6's trial 9 settings (2000 Hz,
# 5 um, 5 deg) on heaps 1-6 at the slowest and the fastest blade, each heap at both speeds, one
# change to the quick preset's powder or contact law a candidate:
#   build/simulators/dem_spreading/spreading_bench DIR --noise 6 --candidate "NAME=YAML" ...
# with the YAML of each candidate's `scene` below; the binaries of 7943a48 (quick to EDEM load),
# 81d0e67 (EDEM stiffness and pair: jkr_stiffness is new there) and 5647223 (no rolling, which runs
# only from it, and the adhesion's fractions); the plain quick candidate is
# spreading_quick_suspects.yaml's heaps to the bit. One core each, the machine's 2 cores shared with one other run and builds. Responses in um
# and %; r is the fast-minus-slow effect over the pooled heap-to-heap sd; within_heap_sd the scatter
# the main job's regression sees (sd(fast - slow on one heap) / sqrt 2).
# Table 6, for comparison (level means of its slowest and fastest blade): |LTD| 24.2 -> 39.9 um,
# SCR 99.1 -> 96.8 %, Sq 17.6 -> 23.0 um.
# What it says: neither the blade's contact (below) nor EDEM's contact-law details (the load its
# friction sees, its stiffness from the overlap, its rolling friction) bring the layer toward the
# paper's beyond a heap's scatter; the powder's adhesion does, and only all of it: without adhesion
# the slow blade covers 97.4 % at Sq 21.5 um and the fast one 92.0 % at 26.5 um, the speed's effect
# on Sq 6.1 heap sds (1.0 with the default powder), 318 particles in the layer for 219. Half or a
# quarter of the adhesion improve the slow blade's layer (SCR 95.4-95.7 %, Sq 23.8-23.9) but not the
# fast one's (87-90 %, 27-28 um): its long-tailed heaps stay. Three times the adhesion, or rolling
# friction 0.3, make both worse; less sliding friction (0.1) helps both.
heaps: 6
speeds: [0.01, 0.1]
candidates:
  quick:
    scene: "fidelity: quick"
    particles_in_layer: 219.4
    blade_core_s: {slow: 30.6, fast: 3.8}
    absLTD:
      slow: [30.61, 37.09, 35.63, 34.54, 31.98, 36.05]
      fast: [39.78, 44.05, 43.25, 51.40, 44.56, 42.89]
      r: 3.08
      within_heap_sd: 2.82
    SCR:
      slow: [95.16, 93.29, 92.51, 92.40, 94.50, 92.92]
      fast: [91.78, 90.99, 90.97, 81.13, 85.21, 88.53]
      r: 1.75
      within_heap_sd: 2.81
    Sq:
      slow: [25.73, 25.45, 27.85, 26.69, 26.17, 25.45]
      fast: [26.32, 24.69, 26.73, 31.24, 31.95, 29.34]
      r: 1.00
      within_heap_sd: 2.09
  Gamma x3:
    scene: "fidelity: quick\ncontact: {work_of_adhesion: 6e-4}"
    particles_in_layer: 204.9
    blade_core_s: {slow: 30.4, fast: 4.3}
    absLTD:
      slow: [37.01, 40.47, 35.05, 32.60, 43.24, 40.79]
      fast: [41.80, 41.46, 49.33, 39.88, 46.99, 33.02]
      r: 0.79
      within_heap_sd: 5.14
    SCR:
      slow: [91.67, 91.49, 91.89, 93.38, 87.18, 87.81]
      fast: [89.70, 87.00, 84.39, 90.08, 79.73, 89.19]
      r: 1.16
      within_heap_sd: 2.41
    Sq:
      slow: [27.24, 26.07, 28.38, 25.58, 29.59, 28.79]
      fast: [27.91, 28.74, 28.87, 27.54, 33.87, 30.91]
      r: 1.00
      within_heap_sd: 0.99
  friction 0.1:
    scene: "fidelity: quick\ncontact: {friction: 0.1}"
    particles_in_layer: 228.5
    blade_core_s: {slow: 36.7, fast: 4.4}
    absLTD:
      slow: [28.78, 32.62, 28.59, 31.56, 26.61, 34.41]
      fast: [33.94, 40.29, 39.10, 39.20, 44.99, 37.73]
      r: 2.68
      within_heap_sd: 3.75
    SCR:
      slow: [95.34, 95.93, 96.47, 95.87, 96.02, 94.81]
      fast: [94.28, 86.81, 86.38, 91.27, 88.46, 93.33]
      r: 2.34
      within_heap_sd: 2.74
    Sq:
      slow: [24.93, 22.86, 23.36, 23.71, 24.91, 24.57]
      fast: [24.08, 34.30, 32.42, 30.71, 28.55, 28.55]
      r: 2.20
      within_heap_sd: 3.10
  rolling 0.3:
    scene: "fidelity: quick\ncontact: {rolling_friction: 0.3}"
    particles_in_layer: 204.5
    blade_core_s: {slow: 25.6, fast: 3.7}
    absLTD:
      slow: [34.42, 35.60, 42.13, 33.64, 44.66, 38.97]
      fast: [44.60, 42.07, 42.81, 55.94, 64.53, 41.89]
      r: 1.41
      within_heap_sd: 6.30
    SCR:
      slow: [91.72, 93.27, 88.56, 91.80, 90.27, 91.12]
      fast: [87.69, 88.46, 88.77, 78.63, 68.48, 89.79]
      r: 1.23
      within_heap_sd: 5.94
    Sq:
      slow: [26.81, 25.36, 29.21, 27.47, 26.51, 26.90]
      fast: [27.63, 28.56, 27.73, 29.90, 29.44, 28.46]
      r: 1.43
      within_heap_sd: 1.23
  no cohesion:
    scene: "fidelity: quick\ncontact: {cohesion: none}\nwall_contact: {cohesion: none}"
    particles_in_layer: 317.6
    blade_core_s: {slow: 25.5, fast: 2.2}
    absLTD:
      slow: [33.75, 34.88, 29.16, 26.15, 31.35, 34.20]
      fast: [39.39, 42.25, 45.74, 48.27, 50.88, 39.54]
      r: 3.10
      within_heap_sd: 5.32
    SCR:
      slow: [97.35, 97.58, 97.48, 97.92, 96.95, 96.93]
      fast: [92.84, 91.66, 92.83, 91.07, 89.98, 93.64]
      r: 5.40
      within_heap_sd: 1.03
    Sq:
      slow: [20.67, 21.29, 20.48, 21.27, 23.62, 21.39]
      fast: [26.38, 26.81, 26.26, 26.71, 25.99, 26.73]
      r: 6.07
      within_heap_sd: 0.93
  friction 0.2:
    scene: "fidelity: quick\ncontact: {friction: 0.2}"
    particles_in_layer: 224.9
    blade_core_s: {slow: 33.3, fast: 4.2}
    absLTD:
      slow: [31.24, 32.19, 39.84, 30.97, 37.93, 35.31]
      fast: [41.16, 39.37, 42.40, 44.65, 45.89, 41.16]
      r: 2.50
      within_heap_sd: 2.66
    SCR:
      slow: [92.86, 93.79, 92.08, 94.84, 93.23, 93.15]
      fast: [90.22, 90.56, 89.68, 87.42, 89.18, 91.92]
      r: 2.80
      within_heap_sd: 1.51
    Sq:
      slow: [26.50, 24.93, 25.61, 24.83, 26.79, 26.51]
      fast: [28.45, 28.12, 27.99, 30.50, 27.24, 26.34]
      r: 1.94
      within_heap_sd: 1.48
  EDEM load:
    scene: "fidelity: quick\ncontact: {jkr_load: hertzian}\nwall_contact: {jkr_load: hertzian}"
    particles_in_layer: 213.3
    blade_core_s: {slow: 33.5, fast: 4.5}
    absLTD:
      slow: [33.10, 33.59, 33.00, 33.02, 34.48, 32.35]
      fast: [42.39, 41.23, 48.56, 47.76, 47.28, 49.03]
      r: 5.27
      within_heap_sd: 2.56
    SCR:
      slow: [93.95, 94.97, 92.65, 93.32, 93.79, 94.65]
      fast: [88.09, 89.82, 86.93, 82.14, 79.97, 85.86]
      r: 3.12
      within_heap_sd: 2.48
    Sq:
      slow: [25.43, 24.24, 27.00, 25.96, 25.85, 24.69]
      fast: [29.67, 27.90, 27.98, 30.92, 37.69, 29.17]
      r: 1.87
      within_heap_sd: 2.56
  EDEM stiffness:
    scene: "fidelity: quick\ncontact: {jkr_stiffness: overlap}\nwall_contact: {jkr_stiffness: overlap}"
    particles_in_layer: 219.2
    blade_core_s: {slow: 31.3, fast: 3.7}
    absLTD:
      slow: [37.54, 37.25, 37.25, 34.37, 32.32, 34.67]
      fast: [38.03, 42.90, 38.07, 37.67, 44.06, 39.84]
      r: 1.85
      within_heap_sd: 2.92
    SCR:
      slow: [92.48, 93.47, 93.54, 92.84, 94.32, 93.30]
      fast: [91.24, 91.38, 82.67, 91.20, 85.00, 91.42]
      r: 1.60
      within_heap_sd: 3.09
    Sq:
      slow: [26.52, 24.68, 25.53, 25.93, 25.57, 26.04]
      fast: [29.72, 26.28, 42.81, 28.50, 32.30, 28.08]
      r: 1.31
      within_heap_sd: 4.26
  EDEM pair:
    scene: "fidelity: quick\ncontact: {jkr_stiffness: overlap, jkr_load: hertzian, rolling: edem}\nwall_contact: {jkr_stiffness: overlap, jkr_load: hertzian, rolling: edem}"
    particles_in_layer: 210.2
    blade_core_s: {slow: 31.9, fast: 4.0}
    absLTD:
      slow: [31.74, 37.67, 32.81, 33.82, 39.12, 37.52]
      fast: [45.16, 42.43, 52.90, 48.91, 53.70, 39.47]
      r: 2.54
      within_heap_sd: 4.86
    SCR:
      slow: [94.41, 91.71, 92.29, 91.04, 92.42, 91.10]
      fast: [87.08, 91.31, 83.04, 85.00, 84.17, 88.52]
      r: 2.41
      within_heap_sd: 2.44
    Sq:
      slow: [24.78, 26.92, 27.89, 27.64, 28.23, 27.85]
      fast: [28.22, 25.84, 28.27, 29.91, 27.73, 29.03]
      r: 0.71
      within_heap_sd: 1.21
  no rolling:
    scene: "fidelity: quick\ncontact: {rolling: none}\nwall_contact: {rolling: none}"
    particles_in_layer: 245.9
    blade_core_s: {slow: 34.9, fast: 3.8}
    absLTD:
      slow: [26.59, 30.48, 36.00, 29.35, 37.65, 29.98]
      fast: [39.85, 39.24, 42.37, 37.73, 62.03, 41.53]
      r: 1.71
      within_heap_sd: 4.59
    SCR:
      slow: [96.03, 94.86, 95.69, 94.13, 93.58, 96.27]
      fast: [90.97, 89.97, 92.14, 91.76, 71.12, 92.38]
      r: 1.18
      within_heap_sd: 5.39
    Sq:
      slow: [23.96, 25.40, 22.63, 27.87, 26.02, 23.79]
      fast: [29.08, 32.14, 25.73, 30.74, 31.77, 25.09]
      r: 1.64
      within_heap_sd: 1.45
  half the adhesion:
    scene: "fidelity: quick\ncontact: {work_of_adhesion: 1e-4}\nwall_contact: {work_of_adhesion: 2.5e-5}"
    particles_in_layer: 230.6
    blade_core_s: {slow: 30.1, fast: 3.4}
    absLTD:
      slow: [27.92, 31.48, 40.11, 31.23, 32.59, 34.14]
      fast: [41.90, 42.29, 41.74, 52.28, 48.27, 41.86]
      r: 2.75
      within_heap_sd: 4.76
    SCR:
      slow: [95.95, 96.40, 92.80, 96.14, 95.37, 95.64]
      fast: [93.15, 90.51, 91.65, 85.26, 87.20, 89.16]
      r: 2.61
      within_heap_sd: 2.50
    Sq:
      slow: [23.24, 22.71, 25.94, 22.91, 24.05, 23.79]
      fast: [23.77, 27.22, 26.32, 27.67, 28.14, 31.55]
      r: 1.86
      within_heap_sd: 1.99
  a quarter of the adhesion:
    scene: "fidelity: quick\ncontact: {work_of_adhesion: 5e-5}\nwall_contact: {work_of_adhesion: 1.25e-5}"
    particles_in_layer: 248.2
    blade_core_s: {slow: 27.7, fast: 3.0}
    absLTD:
      slow: [30.21, 28.73, 33.80, 32.66, 34.72, 28.24]
      fast: [44.92, 42.42, 54.84, 50.48, 55.60, 46.48]
      r: 4.14
      within_heap_sd: 2.16
    SCR:
      slow: [95.80, 96.73, 95.51, 94.12, 95.61, 96.38]
      fast: [92.46, 91.32, 83.09, 81.16, 82.91, 91.96]
      r: 2.26
      within_heap_sd: 3.25
    Sq:
      slow: [23.45, 22.74, 23.07, 25.83, 24.72, 23.42]
      fast: [24.64, 24.76, 31.49, 34.89, 27.32, 25.26]
      r: 1.35
      within_heap_sd: 2.52
  # 2026-12-25 (twenty-fifth session), the binary of 19c3c3f, one core each beside one other run:
  # the sub-millimetre tests' best pair at rolling friction 0.2 (0.07 / 0.01 mJ/m2: 0.4 mm heap 28.6,
  # 1 mm drum 39.5 deg over three seeds; powder_energy_map.yaml's rolling_points), the pair that the
  # two-energy calibration's six points put at both angles with the paper's friction (0.27 / 0.017
  # mJ/m2: its drum reaches 36.7 at the steel's 0.017, its heap 25.8 near 0.27; interpolated, not
  # fitted), and that pair's steel energy alone. Neither brings the layer toward Table 6: the layer
  # of the two-angle pair lies as far from it as the default's (SCR 92.8 / 87.3 %, Sq 26.4 / 28.9 um).
  rolling 0.2 little adhesion:
    scene: "fidelity: quick\ncontact: {work_of_adhesion: 7e-5, rolling_friction: 0.2}\nwall_contact: {work_of_adhesion: 1e-5, rolling_friction: 0.2}"
    particles_in_layer: 232.9
    blade_core_s: {slow: 26.0, fast: 3.2}
    absLTD:
      slow: [33.32, 35.97, 35.35, 36.30, 34.88, 33.36]
      fast: [46.46, 42.14, 41.29, 42.98, 54.32, 41.10]
      r: 2.65
      within_heap_sd: 3.82
    SCR:
      slow: [94.47, 94.23, 92.80, 91.46, 94.22, 95.78]
      fast: [86.94, 91.32, 91.04, 91.61, 82.95, 91.10]
      r: 1.73
      within_heap_sd: 2.94
    Sq:
      slow: [23.89, 24.30, 26.60, 27.01, 26.17, 24.48]
      fast: [29.41, 25.79, 28.73, 25.44, 28.02, 27.04]
      r: 1.35
      within_heap_sd: 1.60
  two-angle pair 0.27 / 0.017:
    scene: "fidelity: quick\ncontact: {work_of_adhesion: 2.7e-4}\nwall_contact: {work_of_adhesion: 1.7e-5}"
    particles_in_layer: 211.0
    blade_core_s: {slow: 27.2, fast: 3.7}
    absLTD:
      slow: [33.96, 36.16, 36.17, 34.08, 38.31, 36.57]
      fast: [40.14, 42.86, 47.00, 42.77, 52.68, 44.34]
      r: 2.74
      within_heap_sd: 2.17
    SCR:
      slow: [91.87, 92.94, 93.49, 93.25, 92.23, 93.27]
      fast: [89.79, 89.80, 84.56, 89.31, 82.30, 88.00]
      r: 2.44
      within_heap_sd: 2.26
    Sq:
      slow: [27.38, 25.34, 26.06, 26.49, 26.83, 26.10]
      fast: [29.10, 26.77, 30.71, 27.47, 29.65, 29.93]
      r: 2.18
      within_heap_sd: 1.03
  steel 0.017:
    scene: "fidelity: quick\nwall_contact: {work_of_adhesion: 1.7e-5}"
    particles_in_layer: 218.1
    blade_core_s: {slow: 27.2, fast: 3.6}
    absLTD:
      slow: [34.76, 32.92, 38.47, 34.66, 37.30, 34.94]
      fast: [39.56, 42.07, 45.04, 42.53, 53.28, 40.74]
      r: 2.21
      within_heap_sd: 2.86
    SCR:
      slow: [92.67, 94.00, 92.47, 92.61, 93.24, 94.46]
      fast: [93.13, 89.87, 89.11, 86.84, 79.58, 90.65]
      r: 1.50
      within_heap_sd: 3.32
    Sq:
      slow: [26.76, 25.23, 25.65, 26.80, 27.40, 24.49]
      fast: [24.90, 27.25, 27.69, 30.84, 30.96, 27.47]
      r: 1.17
      within_heap_sd: 1.49
  # The same day, the binary of c801fe1: rolling friction 0.15 with a sixth and a tenth of the default's
  # adhesion (0.035 / 0.005 mJ/m2), between the two sets that on a base of the powder (`floor:
  # powder`) put the 0.4 mm heap at 23.2 and 29.1 deg (mu_r 0.1 and 0.2; powder_energy_map.yaml's
  # floor_points): the speed's effect on SCR and Sq three heap sds each, a larger Sq effect than
  # any candidate above but the powder without adhesion (6.1), the slow layer 95.0 % covered at Sq
  # 24.2 um.
  rolling 0.15, 0.035 / 0.005:
    scene: "fidelity: quick\ncontact: {work_of_adhesion: 3.5e-5, rolling_friction: 0.15}\nwall_contact: {work_of_adhesion: 5e-6, rolling_friction: 0.15}"
    particles_in_layer: 251.2
    blade_core_s: {slow: 28.7, fast: 3.0}
    absLTD:
      slow: [27.21, 31.87, 27.58, 30.49, 40.93, 30.96]
      fast: [38.81, 42.91, 52.49, 49.09, 51.84, 42.32]
      r: 2.76
      within_heap_sd: 4.10
    SCR:
      slow: [96.00, 94.70, 94.93, 95.27, 93.24, 95.86]
      fast: [90.43, 90.39, 88.63, 86.13, 87.88, 93.07]
      r: 3.02
      within_heap_sd: 1.51
    Sq:
      slow: [23.55, 24.12, 25.08, 23.97, 25.54, 23.00]
      fast: [29.33, 27.47, 26.50, 28.06, 27.10, 25.97]
      r: 2.97
      within_heap_sd: 1.16
# The blade's own contact (a scratch build, not kept: the blade given a third material whose
# interaction with the powder is the steel's but for the two values named; the default gave the
# engine's bits): Table 6's rows 9 (0.01 m/s, 2000 Hz, 5 um, 5 deg) and 25 (0.1 m/s, 2000 Hz,
# 1 um, 5 deg) at the quick preset, `doe sim` with scene seeds 1-6, one core beside another run.
# A frictionless, non-adhesive blade (friction 0, Gamma 1e-7 J/m2) and one as sticky as the powder
# (friction 0.5, Gamma 0.2 mJ/m2) move the means by less than a heap's scatter: the blade's bottom
# does not decide how much powder stays.
blade_contact:
  steel (the default, friction 0.2, 0.05 mJ/m2):
    row9: {absLTD: [31.15, 35.67, 40.35, 33.09, 36.92, 34.53], SCR: [92.77, 93.06, 89.96, 93.29, 93.32, 93.85], Sq: [26.42, 25.06, 27.74, 25.73, 26.22, 26.25]}
    row25: {absLTD: [37.36, 39.29, 41.84, 45.90, 46.70, 44.06], SCR: [92.13, 88.62, 91.21, 86.28, 83.95, 88.33], Sq: [26.29, 30.35, 27.50, 28.61, 32.10, 30.79]}
  frictionless, non-adhesive:
    row9: {absLTD: [35.83, 29.90, 35.45, 33.51, 40.46, 34.85], SCR: [93.56, 94.83, 94.55, 93.30, 93.08, 93.47], Sq: [25.69, 24.60, 24.65, 25.96, 26.54, 25.69]}
    row25: {absLTD: [36.21, 35.84, 43.23, 41.11, 48.02, 40.81], SCR: [86.57, 91.19, 89.39, 89.13, 86.77, 90.86], Sq: [33.46, 27.49, 27.71, 31.48, 29.07, 27.60]}
  as sticky as the powder:
    row9: {absLTD: [26.22, 37.23, 36.64, 27.39, 36.72, 33.46], SCR: [94.61, 92.69, 93.45, 95.33, 91.78, 93.65], Sq: [26.44, 25.11, 25.42, 25.21, 28.33, 25.70]}
    row25: {absLTD: [45.34, 44.01, 42.52, 44.08, 53.78, 40.65], SCR: [88.98, 88.98, 87.38, 83.84, 78.23, 88.79], Sq: [27.68, 28.26, 31.76, 36.10, 32.19, 32.71]}
# Row 25 on the paper's 1 mm square at G = 1 MPa (spreading_row25_standard.yaml's diagnostics_g1
# scene, 6 min a run), seed 1, one change each (the default: SCR 78.73 %, slide 150 um, its first
# 0.4 mm covered 37-81 %). Less sliding friction covers the start better but leaves it bare; EDEM's
# stiffness changes nothing; half the adhesion leaves it barer; the run without adhesion, repeated
# with the binary of 5647223, gives the earlier run's numbers to the last digit (barer still at the
# start, 98-99 % at 60-70 um past it).
row25_paper_square_g1:
  - {run: r25g1_mu0.1_s1, LTD_um: -48.61, SCR_pct: 84.24, Sq_um: 30.27, PD_tr_pct: 67.81, Sa_um: 25.23, Ssk: -0.334, Sku: 2.097, particles_in_layer: 2347, particles_crushed: 24, particles_above_gap: 43, substrate_slide_um: 110.8, substrate_slid_pct: 74.7, heap_s: 253, blade_s: 156, x_bands_cover_pct_height_um: "73%/38 74%/38 73%/35 73%/40 76%/40 91%/59 97%/66 97%/71 97%/68 87%/56"}
  - {run: r25g1_mu0.2_s1, LTD_um: -52.73, SCR_pct: 81.07, Sq_um: 30.21, PD_tr_pct: 67.40, Sa_um: 25.52, Ssk: -0.227, Sku: 1.949, particles_in_layer: 2211, particles_crushed: 31, particles_above_gap: 21, substrate_slide_um: 135.9, substrate_slid_pct: 79.3, heap_s: 234, blade_s: 131, x_bands_cover_pct_height_um: "68%/35 54%/23 70%/36 82%/43 77%/40 86%/51 93%/58 96%/66 95%/65 84%/51"}
  - {run: r25g1_edemk_s1, LTD_um: -55.09, SCR_pct: 76.79, Sq_um: 31.80, PD_tr_pct: 67.37, Sa_um: 27.28, Ssk: -0.090, Sku: 1.789, particles_in_layer: 2172, particles_crushed: 46, particles_above_gap: 29, substrate_slide_um: 156.1, substrate_slid_pct: 82.9, heap_s: 309, blade_s: 121, x_bands_cover_pct_height_um: "57%/24 38%/15 56%/26 74%/35 73%/37 92%/54 92%/59 97%/72 95%/64 89%/59"}
  - {run: r25g1_halfgam_s1, LTD_um: -57.74, SCR_pct: 74.70, Sq_um: 31.43, PD_tr_pct: 69.05, Sa_um: 27.09, Ssk: -0.005, Sku: 1.772, particles_in_layer: 2203, particles_crushed: 35, particles_above_gap: 25, substrate_slide_um: 185.7, substrate_slid_pct: 82.2, heap_s: 382, blade_s: 118, x_bands_cover_pct_height_um: "58%/24 30%/12 46%/20 63%/26 79%/36 90%/48 93%/59 97%/69 97%/69 90%/57"}
  - {run: r25g1_nocoh_s1, LTD_um: -58.87, SCR_pct: 72.39, Sq_um: 32.63, PD_tr_pct: 73.19, Sa_um: 28.62, Ssk: 0.075, Sku: 1.675, particles_in_layer: 2781, particles_crushed: 57, particles_above_gap: 12, substrate_slide_um: 190.9, substrate_slid_pct: 82.9, heap_s: 430, blade_s: 85, x_bands_cover_pct_height_um: "52%/14 16%/4 22%/8 54%/20 90%/45 98%/60 98%/67 99%/70 98%/68 91%/51"}
