# Closed-form die compaction (Janssen/Unckel) over an L9 array: how wall friction, internal
# friction and the die's proportions decide how much of the punch pressure reaches the bottom.
# Each factor is a parameter of the engine `compaction.janssen` (see `doe schema compaction.janssen`).
name: compaction_janssen_l9
description: Janssen/Unckel pressure transmission in a cylindrical die, four factors in L9(3^4)
simulator: compaction.janssen
array: L9
seed: 20261214
factors:
  - name: wall_friction
    levels: [0.05, 0.10, 0.15]
  - name: internal_friction
    levels: [0.25, 0.35, 0.45]
  - name: height
    unit: mm
    levels: [5, 10, 20]
  - name: diameter
    unit: mm
    levels: [10, 20, 30]
responses:
  - name: bottom_fraction
    goal: larger
  - name: friction_loss_fraction
    goal: smaller
  - name: wall_pressure_mid
    unit: MPa
    goal: none
scene:
  applied_pressure: 38.7 MPa   # 2 tonnes-force on a 1 inch punch, the thesis's lightest load
analysis:
  # L9 is saturated by four factors: the weakest (internal friction) is pooled into the error so
  # that the categorical ANOVA can test the others.
  pool: [internal_friction]
