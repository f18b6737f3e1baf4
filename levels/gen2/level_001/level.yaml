format_version: 1
name: level_001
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
  appearance: {shade: 0.1891, texture_seed: 2048482389}
  passage: {shape: sphere, y: -0.0508, z: 2.1724, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7906, texture_seed: 18647483}
  passage: {shape: sphere, y: -1.2217, z: 1.4146, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2307, texture_seed: 1809341128}
  passage: {shape: sphere, y: -0.4593, z: 2.1084, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.633, texture_seed: 2045034781}
  passage: {shape: sphere, y: -1.3406, z: 2.1177, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2599, texture_seed: 164867593}
  passage: {shape: sphere, y: -0.945, z: 1.9884, size: 2.0}
  mesh: meshes/wall_04.obj
