# The main job's noise: heap-to-heap scatter of |LTD|, SCR and Sq at the slowest and the fastest blade
# (trial 9's other settings), heaps 1-8, each heap spread at both speeds. Written by
#   build/simulators/dem_spreading/spreading_bench runs/noise/quick_wide --noise 8
# at commit eb04bff plus the bench's noise mode (2026-12-17), 25 min on this machine's 2 cores. The
# README's noise table is taken from it; tests/main_job_noise_test.cpp checks six fresh heaps against it.
heaps: 8
speeds: [0.01, 0.1]
settings: f_vib 2000 Hz, A_vib 5 um, theta_rel 5 deg (trial 9 of Table 6)
candidates:
  quick:
    scene: "fidelity: quick"
    particles_in_layer: 218.188
    blade_core_s: {slow: 65.0321, fast: 7.22991}
    heap_core_s: 37.8117
    main_job_core_s: 811.041
    responses:
      absLTD:
        unit: um
        slow: [30.6109, 37.0937, 35.6329, 34.5409, 31.9763, 36.0482, 37.451, 34.5706]
        fast: [39.7832, 44.0472, 43.2538, 51.4007, 44.5572, 42.8933, 45.3582, 45.8142]
        r: 3.42859
      SCR:
        unit: "%"
        slow: [95.1614, 93.2879, 92.5063, 92.3984, 94.5025, 92.9157, 92.5224, 93.4306]
        fast: [91.783, 90.9877, 90.9691, 81.1317, 85.2111, 88.5299, 82.7819, 83.4158]
        r: 2.11274
      Sq:
        unit: um
        slow: [25.731, 25.4545, 27.8508, 26.6888, 26.1749, 25.4522, 25.3337, 26.0849]
        fast: [26.3168, 24.692, 26.7251, 31.2403, 31.9482, 29.3368, 34.9931, 34.0721]
        r: 1.39675
  quick, twice as wide:
    scene: "sample: {width: 0.4e-3}\n"
    particles_in_layer: 433.938
    blade_core_s: {slow: 116.354, fast: 12.6455}
    heap_core_s: 72.423
    main_job_core_s: 1450.94
    responses:
      absLTD:
        unit: um
        slow: [36.1825, 30.9369, 35.7717, 34.6391, 32.1486, 35.3568, 34.6703, 30.9098]
        fast: [44.5039, 34.4734, 44.2314, 46.0557, 40.6913, 39.5245, 43.7002, 45.4076]
        r: 2.70064
      SCR:
        unit: "%"
        slow: [91.0927, 95.1978, 92.0287, 94.2115, 93.9012, 93.6381, 93.8147, 94.2656]
        fast: [85.2252, 92.1916, 88.1748, 87.4708, 91.0193, 91.6505, 86.1954, 86.6748]
        r: 2.33784
      Sq:
        unit: um
        slow: [28.1044, 24.6701, 27.7684, 24.9935, 25.9864, 25.6843, 26.5405, 25.6155]
        fast: [33.1772, 29.3048, 29.2492, 28.7088, 27.3912, 27.641, 31.1329, 30.3178]
        r: 2.14759
