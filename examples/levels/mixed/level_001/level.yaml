format_version: 1
name: level_001
seed: 5
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2276, texture_seed: 1753501241}
  passage: {shape: sphere, y: -0.0878, z: 2.3134, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.8213, texture_seed: 2131568283}
  passage: {shape: cube, y: -1.1179, z: 2.131, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1611, texture_seed: 1051501977}
  passage: {shape: cube, y: -1.4065, z: 1.9587, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7822, texture_seed: 74514884}
  passage: {shape: cube, y: -0.5916, z: 1.95, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2565, texture_seed: 1526731044}
  passage: {shape: sphere, y: -0.446, z: 1.5549, size: 2.0}
  mesh: meshes/wall_04.obj
