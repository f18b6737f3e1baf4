format_version: 1
name: level_016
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
  appearance: {shade: 0.1603, texture_seed: 1707402282}
  passage: {shape: sphere, y: 0.0294, z: 2.0223, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.8184, texture_seed: 1774238720}
  passage: {shape: sphere, y: -0.5328, z: 2.7211, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2168, texture_seed: 502059887}
  passage: {shape: sphere, y: -0.0122, z: 2.4636, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7069, texture_seed: 1429732627}
  passage: {shape: sphere, y: 0.4872, z: 2.7251, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2456, texture_seed: 705038416}
  passage: {shape: sphere, y: 0.3002, z: 2.3415, size: 2.0}
  mesh: meshes/wall_04.obj
