# LIGGGHTS's settled bed (bed_nocoh.txt, step 150 000 of the baseline's in.fall without cohesion)
# measured with the same code as this engine's poured bed, after a single step: solid fraction at
# z = 0.1-0.3 mm and contacts per particle. The scene is that of scenes/liggghts_poured_bed.yaml.
#   doe sim scenes/liggghts_bed_measured.yaml
simulator: dem.bed
scene:
  box: {x: 1 mm, y: 1 mm, z: 1.2 mm, periodic_y: true}
  particles: {from_file: ../shared/reference/liggghts_baseline/bed_nocoh.txt}
  wall_material: {density: 3820 kg/m3, shear_modulus: 1e7 Pa, poisson_ratio: 0.3}
  contact: {restitution: 0.5, friction: 0.34, rolling: epsd2, rolling_friction: 0.05}
  wall_contact: {restitution: 0.5, friction: 0.34, rolling: epsd2, rolling_friction: 0.05}
  time_step_fraction: 0.2
  duration: 33.17 ns   # one step: measures the state as LIGGGHTS left it
  measure: {z_low: 0.1 mm, z_high: 0.3 mm}
