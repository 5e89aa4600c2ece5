# The powder-spreading study of seed 002 (its Table 6): four blade settings in the columns
# 1, 2, 5 and 9 of L27(3^13), keeping the interactions of the blade speed with the other three
# factors free. The scene is the paper's (fidelity standard: hours a trial); `doe run ... --fidelity
# quick` runs the whole plan on a small periodic strip in minutes (the README's main job). Every
# trial spreads a copy of the same settled heap, drawn from the plan's seed (another seed, another
# heap; each replicate its own), so the factors' effects are not mixed with heap-to-heap scatter.
name: spreading_l27
description: Doctor-blade spreading of alumina powder, paper's L27 design
simulator: dem.spreading
array: L27
seed: 2
factors:
  - name: u_tr
    unit: m/s
    levels: [0.01, 0.05, 0.10]
    column: 1
  - name: f_vib
    unit: Hz
    levels: [500, 1000, 2000]
    column: 2
  - name: A_vib
    unit: um
    levels: [1, 2.5, 5]
    column: 5
  - name: theta_rel
    unit: deg
    levels: [0, 5, 10]
    column: 9
interactions:
  - [u_tr, f_vib]
  - [u_tr, A_vib]
  - [u_tr, theta_rel]
responses:
  - {name: LTD, unit: um, goal: none}
  - {name: absLTD, unit: um, goal: smaller, expr: abs(LTD)}
  - {name: SCR, unit: "%", goal: larger}
  - {name: Sq, unit: um, goal: smaller}
  - {name: PD_tr, unit: "%", goal: larger}
  - {name: Sa, unit: um, goal: smaller}
  - {name: Ssk, goal: none}
  - {name: absSsk, goal: none, expr: abs(Ssk)}
  - {name: Sku, goal: none}
analysis:
  # Regression models of the paper (Minitab 17, continuous uncoded predictors): the four factors
  # and the three interactions with u_tr by default; |Ssk|, Ssk and Sku take A_vib*theta_rel
  # instead of u_tr*theta_rel (its equations 35 and 36).
  response_terms:
    Ssk: [u_tr, f_vib, A_vib, theta_rel, u_tr*f_vib, u_tr*A_vib, A_vib*theta_rel]
    absSsk: [u_tr, f_vib, A_vib, theta_rel, u_tr*f_vib, u_tr*A_vib, A_vib*theta_rel]
    Sku: [u_tr, f_vib, A_vib, theta_rel, u_tr*f_vib, u_tr*A_vib, A_vib*theta_rel]
  # Run with --replicates N (the main job: 4 at the quick fidelity), the regression fits each row's
  # mean of its N heaps, as if each trial had spread N times the powder; one replicate (the paper's
  # study) is unaffected.
  replicates: mean
  weighted_mean:
    criteria: [absLTD, 100 - SCR, Sq]
    against: [Ssk, Sku]
  confirm:
    - {name: no vibration, u_tr: 0.01, f_vib: 0, A_vib: 0, theta_rel: 0}
scene:
  h_th: 100 um
