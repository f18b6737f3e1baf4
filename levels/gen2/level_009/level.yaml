format_version: 1
name: level_009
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
  appearance: {shade: 0.1599, texture_seed: 1216754050}
  passage: {shape: sphere, y: 0.685, z: 2.27, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6548, texture_seed: 1693173952}
  passage: {shape: sphere, y: 0.6044, z: 2.1063, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1559, texture_seed: 567321235}
  passage: {shape: sphere, y: 1.3332, z: 2.6895, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8268, texture_seed: 1147751270}
  passage: {shape: sphere, y: 1.0657, z: 1.9519, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1801, texture_seed: 613986013}
  passage: {shape: sphere, y: 1.2271, z: 2.5127, size: 2.0}
  mesh: meshes/wall_04.obj
