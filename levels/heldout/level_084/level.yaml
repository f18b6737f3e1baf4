format_version: 1
name: level_084
seed: 4000
corridor: {length: 12.8391, width: 6.0, height: 4.0, shade: 0.4969}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 10.8391
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2197, texture_seed: 1163925625}
  passage: {shape: sphere, y: -1.4402, z: 1.6698, size: 1.7531}
  mesh: meshes/wall_00.obj
- x: 6.6624
  thickness: 0.3
  appearance: {shade: 0.8536, texture_seed: 589485990}
  passage: {shape: cube, y: -1.0318, z: 2.2443, size: 2.2666}
  mesh: meshes/wall_01.obj
- x: 10.2891
  thickness: 0.3
  appearance: {shade: 0.3052, texture_seed: 1318488934}
  passage: {shape: sphere, y: 0.1354, z: 2.4245, size: 1.9318}
  mesh: meshes/wall_02.obj
