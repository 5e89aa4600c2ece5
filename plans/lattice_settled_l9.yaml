# Seed 001's lattice model on beds settled by the DEM engine: 256 frictionless quartz spheres in
# one plane poured into a box 16 mean diameters wide, settled under gravity and then pressed by
# `grains.compaction` times it, then loaded on the top grains and sheared. How the friction
# coefficient, the diagonal bars' area, the load and the compaction decide the contacts per grain
# and how many contacts slide. Each replicate pours its own beds
# (grains.seed 0: the trials of a replicate share the bed of each compaction), so the analysis sees
# the bed-to-bed scatter as error. The seed's lattice (contacts carry tension): with contacts that
# open about three beds in ten are refused (simulators/lattice/README.md), which would leave holes in
# the array. K0 is left out: with contacts that carry tension the walls of a random bed often pull
# (K0 -0.71 to 0.45 on four of them), so it is no lateral stress ratio there. See `doe schema lattice.shear`.
name: lattice_settled_l9
description: DEM-settled beds of 256 discs in simple shear, four factors in L9(3^4), two replicates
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
  - name: grains.compaction
    levels: [1, 30, 300]
responses:
  - name: load_sliding_fraction
    goal: smaller
  - name: sliding_fraction
    goal: smaller
  - name: coordination
    goal: none
scene:
  grains: {packing: settled, columns: 16, rows: 16}
  area_factor: 0.819           # the bar area seed 001 prints, as in plans/lattice_l9.yaml
  contacts_open: false         # the seed's lattice
  shear:
    max_strain: 0.003
analysis:
  # L9 is saturated by four factors: the Taguchi (categorical) ANOVA pools the load, which moves
  # the stress ratios least (the lattice is linear until contacts slide), into the error.
  pool: [load_per_node]
