format_version: 1
name: level_095
seed: 4000
corridor: {length: 21.1926, width: 6.0, height: 4.0, shade: 0.5748}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 19.1926
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7297, texture_seed: 271581740}
  passage: {shape: sphere, y: 0.6072, z: 2.3596, size: 2.0365}
  mesh: meshes/wall_00.obj
- x: 7.8035
  thickness: 0.3
  appearance: {shade: 0.2335, texture_seed: 499841367}
  passage: {shape: sphere, y: 1.1238, z: 2.5046, size: 2.224}
  mesh: meshes/wall_01.obj
- x: 12.2434
  thickness: 0.3
  appearance: {shade: 0.6477, texture_seed: 1525621356}
  passage: {shape: cube, y: 1.2434, z: 2.437, size: 2.0223}
  mesh: meshes/wall_02.obj
- x: 15.4347
  thickness: 0.3
  appearance: {shade: 0.3531, texture_seed: 451925587}
  passage: {shape: cube, y: 0.6175, z: 2.4094, size: 1.8486}
  mesh: meshes/wall_03.obj
- x: 18.6426
  thickness: 0.3
  appearance: {shade: 0.6239, texture_seed: 199573116}
  passage: {shape: cube, y: -0.1514, z: 1.6704, size: 2.1774}
  mesh: meshes/wall_04.obj
