# A small poured bed of the alumina powder (seed 002's size distribution), settled for 2 ms.
#   doe sim scenes/poured_bed_small.yaml
simulator: dem.bed
seed: 7
scene:
  box: {x: 0.4 mm, y: 0.4 mm, z: 0.6 mm, periodic_y: true}
  particles: {count: 1500}
  insertion: {z_low: 0.15 mm, z_high: 0.6 mm, velocity_z: -0.3 m/s}
  duration: 5 ms
  measure: {z_low: 0.03 mm, z_high: 0.08 mm}
