format_version: 1
name: level_014
seed: 2000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2739, texture_seed: 1079488990}
  passage: {shape: cube, y: -0.1779, z: 2.7589, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.8159, texture_seed: 822379779}
  passage: {shape: cube, y: 0.2645, z: 2.7275, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1307, texture_seed: 1421433599}
  passage: {shape: cube, y: 0.0798, z: 2.2281, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.6702, texture_seed: 1959095720}
  passage: {shape: cube, y: -0.8852, z: 1.61, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2575, texture_seed: 966813606}
  passage: {shape: cube, y: -0.9318, z: 1.404, size: 2.0}
  mesh: meshes/wall_04.obj
