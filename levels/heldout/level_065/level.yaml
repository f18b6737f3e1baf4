format_version: 1
name: level_065
seed: 4000
corridor: {length: 15.5946, width: 6.0, height: 4.0, shade: 0.576}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 13.5946
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1507, texture_seed: 984866031}
  passage: {shape: sphere, y: 1.2945, z: 2.5247, size: 1.8591}
  mesh: meshes/wall_00.obj
- x: 8.4938
  thickness: 0.3
  appearance: {shade: 0.7278, texture_seed: 2078618626}
  passage: {shape: cube, y: 0.4784, z: 2.5597, size: 1.6185}
  mesh: meshes/wall_01.obj
- x: 13.0446
  thickness: 0.3
  appearance: {shade: 0.1762, texture_seed: 2080791315}
  passage: {shape: cube, y: 1.1105, z: 2.4522, size: 2.0259}
  mesh: meshes/wall_02.obj
