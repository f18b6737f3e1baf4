format_version: 1
name: level_023
seed: 4000
corridor: {length: 32.0898, width: 6.0, height: 4.0, shade: 0.4234}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 30.0898
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.0872, texture_seed: 1807003249}
  passage: {shape: sphere, y: -0.0999, z: 1.921, size: 2.3666}
  mesh: meshes/wall_00.obj
- x: 7.2247
  thickness: 0.3
  appearance: {shade: 0.7648, texture_seed: 469112249}
  passage: {shape: cube, y: -0.3178, z: 1.3621, size: 2.0487}
  mesh: meshes/wall_01.obj
- x: 10.6759
  thickness: 0.3
  appearance: {shade: 0.1103, texture_seed: 1225240915}
  passage: {shape: cube, y: -0.0073, z: 1.9374, size: 1.8814}
  mesh: meshes/wall_02.obj
- x: 14.3149
  thickness: 0.3
  appearance: {shade: 0.6488, texture_seed: 1039711165}
  passage: {shape: sphere, y: 0.2455, z: 2.2646, size: 2.1048}
  mesh: meshes/wall_03.obj
- x: 18.305
  thickness: 0.3
  appearance: {shade: 0.3428, texture_seed: 613866905}
  passage: {shape: sphere, y: 1.3155, z: 1.7516, size: 2.0236}
  mesh: meshes/wall_04.obj
- x: 22.9677
  thickness: 0.3
  appearance: {shade: 0.6323, texture_seed: 1491750894}
  passage: {shape: cube, y: 0.325, z: 2.1505, size: 1.7305}
  mesh: meshes/wall_05.obj
- x: 26.1149
  thickness: 0.3
  appearance: {shade: 0.1842, texture_seed: 920269195}
  passage: {shape: cube, y: -0.3301, z: 1.474, size: 2.0008}
  mesh: meshes/wall_06.obj
- x: 29.5398
  thickness: 0.3
  appearance: {shade: 0.7177, texture_seed: 1837985909}
  passage: {shape: sphere, y: 0.609, z: 1.3818, size: 2.3283}
  mesh: meshes/wall_07.obj
