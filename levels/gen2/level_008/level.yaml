format_version: 1
name: level_008
seed: 3000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1497, texture_seed: 1506584142}
  passage: {shape: sphere, y: 0.065, z: 1.3929, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7722, texture_seed: 1062020456}
  passage: {shape: sphere, y: 0.0477, z: 1.4817, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.3087, texture_seed: 1105800997}
  passage: {shape: sphere, y: -0.1009, z: 1.5912, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7462, texture_seed: 1176214118}
  passage: {shape: sphere, y: -1.0197, z: 1.8409, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1973, texture_seed: 252064870}
  passage: {shape: sphere, y: -1.3125, z: 2.2375, size: 2.0}
  mesh: meshes/wall_04.obj
