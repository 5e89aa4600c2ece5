# Seed 001's lattice model of a particle packing over an L9 array: how the diagonal bars' area
# (the grains' Poisson effect), the friction coefficient, the vertical load and the grains'
# stiffness decide when simple shear first brings a contact to sliding, how hard the vertical
# planes are loaded at 0.1 % shear, and the lateral stress ratio K0.
# Each factor is a parameter of the engine `lattice.shear` (see `doe schema lattice.shear`).
name: lattice_l9
description: Seed 001's 8 x 8 array of 1-inch quartz spheres in simple shear, four factors in L9(3^4)
simulator: lattice.shear
array: L9
seed: 20261218
factors:
  - name: diagonal_area_ratio
    levels: [0.05, 0.1, 0.2]
  - name: friction
    levels: [0.3, 0.5, 0.7]
  - name: load_per_node
    unit: N
    levels: [2, 4.5, 9]
  - name: material.youngs_modulus
    unit: MPa
    levels: [3000, 6895, 15000]
responses:
  - name: first_critical_strain
    goal: larger
  - name: peak_stress_ratio
    goal: smaller
  - name: k0
    goal: none
  - name: sliding_fraction
    goal: smaller
scene:
  area_factor: 0.819          # the bar area seed 001 prints (0.1323 mm2 at 4.5 N), with which its onset is reproduced
  shear:
    max_strain: 0.008         # the stiffest, most frictional trial reaches mu later than the seed's 0.4 %
analysis:
  # L9 is saturated by four factors: the Taguchi (categorical) ANOVA pools the weakest into the
  # error; the regression ANOVA fits all four.
  pool: [material.youngs_modulus]
