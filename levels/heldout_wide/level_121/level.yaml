format_version: 1
name: level_121
seed: 5000
corridor: {length: 17.8714, width: 6.0, height: 4.0, shade: 0.408}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 15.8714
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7969, texture_seed: 269195939}
  passage: {shape: sphere, y: 1.0541, z: 2.602, size: 1.5617}
  mesh: meshes/wall_00.obj
- x: 8.1164
  thickness: 0.3
  appearance: {shade: 0.2087, texture_seed: 1586371572}
  passage: {shape: cube, y: -0.9655, z: 1.8298, size: 1.5215}
  mesh: meshes/wall_01.obj
- x: 12.0316
  thickness: 0.3
  appearance: {shade: 0.7398, texture_seed: 1740466082}
  passage: {shape: sphere, y: -0.9928, z: 1.7422, size: 2.1869}
  mesh: meshes/wall_02.obj
- x: 15.3214
  thickness: 0.3
  appearance: {shade: 0.3521, texture_seed: 1865991648}
  passage: {shape: cube, y: 0.5196, z: 1.7426, size: 1.6651}
  mesh: meshes/wall_03.obj
