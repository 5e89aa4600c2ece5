# Seed 001's lattice model on random packings, the step its conclusion names: 256 discs deposited
# one by one into a box 16 mean diameters wide (each rolling until it rests on two supports), then
# loaded on the top grains and sheared. How the friction coefficient, the diagonal bars' area, the
# load and the discs' size spread decide how many contacts slide. K0 is left out: with contacts that
# carry tension the walls of some packings pull (K0 -0.88 to 0.99 over this plan's, four negative),
# so it is no lateral stress ratio there (the trial's note says so).
# Each replicate deposits its own packings (grains.seed 0: the trials of a replicate share one
# packing for each size spread), so the analysis sees the packing-to-packing scatter as error.
# See `doe schema lattice.shear` and simulators/lattice/README.md.
name: lattice_packing_l9
description: Deposited packings of 256 discs in simple shear, four factors in L9(3^4), two replicates
simulator: lattice.shear
array: L9
replicates: 2
seed: 20261218
factors:
  - name: friction
    levels: [0.3, 0.5, 0.7]
  - name: diagonal_area_ratio
    levels: [0.05, 0.1, 0.2]
  - name: load_per_node
    unit: N
    levels: [2, 4.5, 9]
  - name: grains.radius_spread
    levels: [0.1, 0.2, 0.3]
responses:
  - name: load_sliding_fraction
    goal: smaller
  - name: sliding_fraction
    goal: smaller
  - name: coordination
    goal: none
scene:
  grains: {packing: deposited, columns: 16, rows: 16}
  area_factor: 0.819           # the bar area seed 001 prints, as in plans/lattice_l9.yaml
  contacts_open: false         # the seed's lattice: with contacts that open, these packings become mechanisms (the README)
  shear:
    max_strain: 0.003
analysis:
  # L9 is saturated by four factors: the Taguchi (categorical) ANOVA pools the load, which moves
  # the stress ratios least (the lattice is linear until contacts slide), into the error.
  pool: [load_per_node]
