format_version: 1
name: level_052
seed: 4000
corridor: {length: 25.0681, width: 6.0, height: 4.0, shade: 0.5679}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 23.0681
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.71, texture_seed: 1180357420}
  passage: {shape: cube, y: 0.3097, z: 2.0069, size: 2.3075}
  mesh: meshes/wall_00.obj
- x: 8.1771
  thickness: 0.3
  appearance: {shade: 0.2986, texture_seed: 81494046}
  passage: {shape: sphere, y: 1.1053, z: 1.9829, size: 2.1566}
  mesh: meshes/wall_01.obj
- x: 12.201
  thickness: 0.3
  appearance: {shade: 0.7348, texture_seed: 167392053}
  passage: {shape: cube, y: 1.3962, z: 2.2637, size: 2.3203}
  mesh: meshes/wall_02.obj
- x: 15.9487
  thickness: 0.3
  appearance: {shade: 0.097, texture_seed: 1019205151}
  passage: {shape: sphere, y: 1.1143, z: 2.5118, size: 2.235}
  mesh: meshes/wall_03.obj
- x: 19.0269
  thickness: 0.3
  appearance: {shade: 0.636, texture_seed: 220625562}
  passage: {shape: sphere, y: 1.174, z: 2.6237, size: 1.7469}
  mesh: meshes/wall_04.obj
- x: 22.5181
  thickness: 0.3
  appearance: {shade: 0.2844, texture_seed: 1580679643}
  passage: {shape: sphere, y: 0.4047, z: 2.7368, size: 2.0295}
  mesh: meshes/wall_05.obj
