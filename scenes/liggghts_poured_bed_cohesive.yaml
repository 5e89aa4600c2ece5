# The LIGGGHTS baseline's cohesive poured bed (../shared/reference/liggghts_baseline, in.fall with
# COH=1), run by this engine from the identical state after insertion with the same cohesion model:
# LIGGGHTS's simplified JKR (`cohesion sjkr`, cohesion energy density 5e4 J/m3) between particles and
# with the walls; otherwise as scenes/liggghts_poured_bed.yaml (150 000 steps, fall and settle).
#   doe sim scenes/liggghts_poured_bed_cohesive.yaml
# Compare with LIGGGHTS's own bed: simulators/dem/bench/compare_poured_bed.sh cohesive
simulator: dem.bed
scene:
  box: {x: 1 mm, y: 1 mm, z: 1.2 mm, periodic_y: true}
  particles: {from_file: ../shared/reference/liggghts_baseline/init_coh.txt}
  wall_material: {density: 3820 kg/m3, shear_modulus: 1e7 Pa, poisson_ratio: 0.3}
  contact: {restitution: 0.5, friction: 0.34, rolling: epsd2, rolling_friction: 0.05, cohesion: sjkr, cohesion_energy_density: 5e4 J/m3}
  wall_contact: {restitution: 0.5, friction: 0.34, rolling: epsd2, rolling_friction: 0.05, cohesion: sjkr, cohesion_energy_density: 5e4 J/m3}
  time_step_fraction: 0.2
  duration: 4.9755 ms
  measure: {z_low: 0.1 mm, z_high: 0.3 mm}
