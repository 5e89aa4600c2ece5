# Monte Carlo force transmission (de Silva's model, engine `compaction.mc`) over an L9 array:
# how wall friction, the compact's height, its voidage and the particle size decide how much of
# the punch load reaches the bottom, how much the wall takes and how far the load spreads.
# Every factor is a parameter of the engine (see `doe schema compaction.mc`).
name: compaction_mc_l9
description: compaction.mc in a 1 inch die, four factors in L9(3^4), iron powder 200 um and up
simulator: compaction.mc
array: L9
seed: 20261215
factors:
  - name: wall_friction
    levels: [0.05, 0.10, 0.15]
  - name: height
    unit: mm
    levels: [2, 4, 8]
  - name: voidage
    levels: [0.45, 0.49, 0.53]
  - name: particles.d_max
    unit: um
    levels: [250, 300, 350]
responses:
  - name: bottom_fraction
    goal: larger
  - name: friction_loss_fraction
    goal: smaller
  - name: wall_pressure_mid
    unit: MPa
    goal: none
  - name: lateral_spread_diameters
    goal: none
scene:
  diameter: 1 in
  applied_load: 4 tonf          # the thesis's middle load (long tons)
  particles: {d_min: 200 um}
  walks: 20000                  # about 1 s a trial on 2 threads; standard error ~0.003
  threads: 2
analysis:
  # L9 is saturated by four factors: the voidage (which only spaces the surface particles in this
  # model) is pooled into the error so that the categorical ANOVA can test the others.
  pool: [voidage]
