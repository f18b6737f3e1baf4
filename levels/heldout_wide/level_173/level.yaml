format_version: 1
name: level_173
seed: 5000
corridor: {length: 6.15, width: 6.0, height: 4.0, shade: 0.6451}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 4.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7369, texture_seed: 511248634}
  passage: {shape: cube, y: -0.2157, z: 2.0809, size: 1.5262}
  mesh: meshes/wall_00.obj
