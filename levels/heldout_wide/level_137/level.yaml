format_version: 1
name: level_137
seed: 5000
corridor: {length: 6.15, width: 6.0, height: 4.0, shade: 0.6241}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 4.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8461, texture_seed: 317094604}
  passage: {shape: cube, y: 0.782, z: 2.6704, size: 1.8762}
  mesh: meshes/wall_00.obj
