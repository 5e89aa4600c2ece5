name: "evil `touch pwned_name` $(touch pwned_dollar)"
simulator: compaction.janssen
array: L9
factors:
  - {name: wall_friction, levels: [0.05, 0.10, 0.15]}
  - {name: internal_friction, levels: [0.25, 0.35, 0.45]}
  - {name: height, unit: mm, levels: [5, 10, 20]}
  - {name: diameter, unit: mm, levels: [10, 20, 30]}
responses:
  - {name: bottom_fraction, goal: larger}
  - {name: "b`touch pwned_resp`\"q'x\\y", unit: "u`touch pwned_unit`", expr: "bottom_fraction*2", goal: smaller}
