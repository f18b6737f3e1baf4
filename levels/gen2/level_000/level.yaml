format_version: 1
name: level_000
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
  appearance: {shade: 0.1588, texture_seed: 1721959164}
  passage: {shape: sphere, y: -0.5158, z: 1.8738, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7198, texture_seed: 599671123}
  passage: {shape: sphere, y: 0.4361, z: 2.3484, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1423, texture_seed: 128099420}
  passage: {shape: sphere, y: -0.6524, z: 1.5815, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7264, texture_seed: 2079099576}
  passage: {shape: sphere, y: 0.4259, z: 1.794, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.191, texture_seed: 2003922517}
  passage: {shape: sphere, y: -0.0646, z: 1.2617, size: 2.0}
  mesh: meshes/wall_04.obj
