name: multi
simulator: compaction.janssen
aray: L9
array: L10
factors:
  - {name: wall_frictoin, levels: [0.05, 0.10, 0.15]}
  - {name: internal_friction, levels: [0.25, 0.35, 0.35]}
  - {name: height, unit: kg, levels: [5, 10, 20]}
  - {name: diameter, unit: mm, levels: [10, 20, 30], colum: 3}
interactions: [[height, diametr]]
responses:
  - {name: bottom_fractoin, goal: larger}
  - {name: friction_loss_fraction, goal: best}
scene:
  applied_presure: 38.7 MPa
analysis:
  terms: [height, heigth*diameter]
  pool: [internal_fricton]
