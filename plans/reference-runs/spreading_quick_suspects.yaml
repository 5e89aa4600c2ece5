# Two of issue 21's suspects at the quick preset (cheap first, several heaps): the dose (the paper's
# Table 5 numbers about 20 600 particles, a dose near 390 um where the standard preset has 300: the
# quick strip's 250 um times 1.3 is 325) and the steel's work of adhesion (0.027 mJ/m2, where the
# two-energy map puts the drum near 36.7 deg, for the default 0.05). Heaps 1-6 at trial 9's other
# settings, each spread at 0.01 and 0.1 m/s, by
#   build/simulators/dem_spreading/spreading_bench DIR --noise 6 --candidate "NAME=YAML" ...
# 2026-12-25, the binary of 050a16e, the two cores shared with one other run. At 325 um the quick
# preset's 0.6 mm factory box cannot hold the powder (the insertion refuses it), so the dose is
# compared in a 0.8 mm box at both doses. The plain quick candidate reproduces
# spreading_noise.yaml's heaps 1-6 (slow |LTD| mean 34.32, the same values).
# Neither suspect moves the layer toward Table 6 (|LTD| 21.5 / 40.2 um, SCR 99.3 / 97.3 %, Sq 16.4 /
# 21.3 um): 325 um for 250 leaves |LTD| 0.8 um larger at 0.01 m/s and 1.8 at 0.1 (within a heap's
# scatter), the steel's 0.027 mJ/m2 moves |LTD| by +1.3 / -0.1 um and Sq by -0.8 / -0.3 um.
first_run:
  heaps: 6
  speeds: [0.01, 0.1]
  settings: f_vib 2000 Hz, A_vib 5 um, theta_rel 5 deg (trial 9 of Table 6)
  candidates:
    quick:
      scene: "fidelity: quick"
      particles_in_layer: 219.417
      blade_core_s: {slow: 23.3832, fast: 3.09891}
      heap_core_s: 13.5147
      main_job_core_s: 300.029
      responses:
        absLTD:
          unit: um
          slow: [30.6109, 37.0937, 35.6329, 34.5409, 31.9763, 36.0482]
          fast: [39.7832, 44.0472, 43.2538, 51.4007, 44.5572, 42.8933]
          r: 3.07712
          within_heap_sd: 2.81601
          r_within: 3.55305
        SCR:
          unit: "%"
          slow: [95.1614, 93.2879, 92.5063, 92.3984, 94.5025, 92.9157]
          fast: [91.783, 90.9877, 90.9691, 81.1317, 85.2111, 88.5299]
          r: 1.75227
          within_heap_sd: 2.81418
          r_within: 1.90462
        Sq:
          unit: um
          slow: [25.731, 25.4545, 27.8508, 26.6888, 26.1749, 25.4522]
          fast: [26.3168, 24.692, 26.7251, 31.2403, 31.9482, 29.3368]
          r: 0.995213
          within_heap_sd: 2.0872
          r_within: 1.03065
    dose 325 um:
      scene: "fidelity: quick\npowder: {dose: 325e-6}"
      particles_in_layer: .nan
      blade_core_s: {slow: .nan, fast: .nan}
      heap_core_s: .nan
      main_job_core_s: .nan
      responses:
        absLTD:
          unit: um
          slow: []
          fast: []
          r: .nan
          within_heap_sd: .nan
          r_within: .nan
        SCR:
          unit: "%"
          slow: []
          fast: []
          r: .nan
          within_heap_sd: .nan
          r_within: .nan
        Sq:
          unit: um
          slow: []
          fast: []
          r: .nan
          within_heap_sd: .nan
          r_within: .nan
    wall Gamma 0.027:
      scene: "fidelity: quick\nwall_contact: {work_of_adhesion: 0.027e-3}"
      particles_in_layer: 215.333
      blade_core_s: {slow: 26.7764, fast: 3.40619}
      heap_core_s: 17.5902
      main_job_core_s: 343.26
      responses:
        absLTD:
          unit: um
          slow: [33.8744, 35.3952, 37.3883, 31.7, 39.8032, 35.2839]
          fast: [39.6066, 38.1515, 46.9548, 46.2158, 50.2988, 43.9488]
          r: 2.25811
          within_heap_sd: 2.86179
          r_within: 3.01276
        SCR:
          unit: "%"
          slow: [93.7135, 94.5832, 92.5038, 94.4666, 92.7693, 93.948]
          fast: [90.8636, 90.8636, 87.4468, 88.1552, 86.1069, 90.8525]
          r: 2.88616
          within_heap_sd: 1.16153
          r_within: 3.97403
        Sq:
          unit: um
          slow: [25.5989, 25.0747, 25.806, 25.016, 25.2305, 25.6796]
          fast: [28.4878, 29.817, 28.3304, 27.624, 28.0158, 26.0595]
          r: 2.94948
          within_heap_sd: 0.981016
          r_within: 2.7062
dose_run:
  heaps: 6
  speeds: [0.01, 0.1]
  settings: f_vib 2000 Hz, A_vib 5 um, theta_rel 5 deg (trial 9 of Table 6)
  candidates:
    box 0.8 mm:
      scene: "fidelity: quick\nheap: {factory_height: 0.8e-3}"
      particles_in_layer: 222.333
      blade_core_s: {slow: 24.049, fast: 2.73996}
      heap_core_s: 14.1949
      main_job_core_s: 301.264
      responses:
        absLTD:
          unit: um
          slow: [36.3701, 35.0673, 35.8251, 36.092, 32.2182, 37.7597]
          fast: [42.4253, 41.3086, 50.2268, 42.0275, 44.3002, 36.8931]
          r: 2.17893
          within_heap_sd: 3.80167
          r_within: 1.92236
        SCR:
          unit: "%"
          slow: [93.9988, 92.773, 92.9988, 93.9629, 94.3797, 94.6105]
          fast: [91.1515, 89.6267, 80.1727, 87.1825, 86.1342, 91.7482]
          r: 1.99397
          within_heap_sd: 2.83005
          r_within: 2.1618
        Sq:
          unit: um
          slow: [25.2761, 25.7351, 26.0975, 25.0807, 26.772, 24.1561]
          fast: [25.8377, 29.3177, 32.4982, 32.0626, 31.7727, 29.3228]
          r: 2.43823
          within_heap_sd: 1.63524
          r_within: 2.82265
    dose 325 um, box 0.8 mm:
      scene: "fidelity: quick\nheap: {factory_height: 0.8e-3}\npowder: {dose: 325e-6}"
      particles_in_layer: 212.583
      blade_core_s: {slow: 25.6129, fast: 3.34515}
      heap_core_s: 21.5727
      main_job_core_s: 334.57
      responses:
        absLTD:
          unit: um
          slow: [36.11, 39.2213, 31.291, 34.3536, 39.5854, 37.6491]
          fast: [54.0634, 43.5136, 41.3006, 38.6927, 43.8512, 46.7792]
          r: 1.90243
          within_heap_sd: 3.80551
          r_within: 2.18938
        SCR:
          unit: "%"
          slow: [92.0311, 92.5609, 93.9703, 93.7147, 89.7756, 92.0721]
          fast: [83.365, 90.5125, 91.3103, 92.6651, 88.6006, 87.0399]
          r: 1.31756
          within_heap_sd: 2.07936
          r_within: 1.65366
        Sq:
          unit: um
          slow: [27.4983, 26.5234, 25.6601, 26.0248, 27.2861, 26.0586]
          fast: [29.6409, 26.8615, 26.8236, 26.1895, 27.6356, 28.3415]
          r: 1.04304
          within_heap_sd: 0.671168
          r_within: 1.59948
