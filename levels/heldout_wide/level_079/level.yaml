format_version: 1
name: level_079
seed: 5000
corridor: {length: 43.7884, width: 6.0, height: 4.0, shade: 0.6643}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 41.7884
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1698, texture_seed: 1505278202}
  passage: {shape: sphere, y: -0.531, z: 2.5087, size: 1.8819}
  mesh: meshes/wall_00.obj
- x: 8.7387
  thickness: 0.3
  appearance: {shade: 0.8761, texture_seed: 1489791127}
  passage: {shape: sphere, y: 1.3434, z: 2.1149, size: 1.9362}
  mesh: meshes/wall_01.obj
- x: 14.3567
  thickness: 0.3
  appearance: {shade: 0.1861, texture_seed: 35621428}
  passage: {shape: sphere, y: -0.0421, z: 2.3648, size: 1.1132}
  mesh: meshes/wall_02.obj
- x: 19.8203
  thickness: 0.3
  appearance: {shade: 0.7405, texture_seed: 1785306981}
  passage: {shape: sphere, y: -0.0928, z: 2.3951, size: 1.5296}
  mesh: meshes/wall_03.obj
- x: 23.3532
  thickness: 0.3
  appearance: {shade: 0.1195, texture_seed: 173630191}
  passage: {shape: cube, y: 1.3575, z: 1.4695, size: 1.5688}
  mesh: meshes/wall_04.obj
- x: 26.5432
  thickness: 0.3
  appearance: {shade: 0.8809, texture_seed: 587647031}
  passage: {shape: sphere, y: -1.2317, z: 1.9547, size: 2.1335}
  mesh: meshes/wall_05.obj
- x: 32.1766
  thickness: 0.3
  appearance: {shade: 0.2394, texture_seed: 1231159232}
  passage: {shape: sphere, y: -0.5584, z: 1.5407, size: 2.3094}
  mesh: meshes/wall_06.obj
- x: 37.7915
  thickness: 0.3
  appearance: {shade: 0.8071, texture_seed: 1602213539}
  passage: {shape: sphere, y: 0.2891, z: 2.7711, size: 1.3967}
  mesh: meshes/wall_07.obj
- x: 41.2384
  thickness: 0.3
  appearance: {shade: 0.1777, texture_seed: 1226062507}
  passage: {shape: sphere, y: -0.1963, z: 2.566, size: 1.2432}
  mesh: meshes/wall_08.obj
