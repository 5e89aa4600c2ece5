# The LIGGGHTS baseline's poured bed (../shared/reference/liggghts_baseline, scene in.fall without
# cohesion), run by this engine from the identical state after insertion: 20 000 alumina spheres,
# E = 2.6e7 Pa, restitution 0.5, friction 0.34, rolling friction 0.05 by LIGGGHTS's elastic-plastic
# spring (epsd2, as the baseline), the walls of the same material, dt = 0.2 Rayleigh times (3.317e-8 s), 150 000 steps (fall and settle).
#   doe sim scenes/liggghts_poured_bed.yaml
# Compare with LIGGGHTS's own bed: doe sim scenes/liggghts_bed_measured.yaml
simulator: dem.bed
scene:
  box: {x: 1 mm, y: 1 mm, z: 1.2 mm, periodic_y: true}
  particles: {from_file: ../shared/reference/liggghts_baseline/init_coh.txt}
  wall_material: {density: 3820 kg/m3, shear_modulus: 1e7 Pa, poisson_ratio: 0.3}
  contact: {restitution: 0.5, friction: 0.34, rolling: epsd2, rolling_friction: 0.05}
  wall_contact: {restitution: 0.5, friction: 0.34, rolling: epsd2, rolling_friction: 0.05}
  time_step_fraction: 0.2
  duration: 4.9755 ms
  measure: {z_low: 0.1 mm, z_high: 0.3 mm}
