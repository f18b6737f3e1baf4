format_version: 1
name: level_015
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
  appearance: {shade: 0.214, texture_seed: 1495271914}
  passage: {shape: sphere, y: -0.6113, z: 2.1588, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6347, texture_seed: 651707522}
  passage: {shape: sphere, y: -0.6062, z: 1.9461, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1747, texture_seed: 1334597481}
  passage: {shape: sphere, y: -0.9865, z: 1.9384, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7107, texture_seed: 1371878594}
  passage: {shape: sphere, y: -0.0173, z: 2.6334, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2074, texture_seed: 1498645806}
  passage: {shape: sphere, y: -0.334, z: 2.7014, size: 2.0}
  mesh: meshes/wall_04.obj
