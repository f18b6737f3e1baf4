format_version: 1
name: level_093
seed: 5000
corridor: {length: 13.5638, width: 6.0, height: 4.0, shade: 0.4179}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 11.5638
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7241, texture_seed: 539716958}
  passage: {shape: cube, y: 0.6579, z: 1.6291, size: 1.6045}
  mesh: meshes/wall_00.obj
- x: 6.653
  thickness: 0.3
  appearance: {shade: 0.1469, texture_seed: 719112470}
  passage: {shape: sphere, y: 0.1354, z: 1.9128, size: 1.263}
  mesh: meshes/wall_01.obj
- x: 11.0138
  thickness: 0.3
  appearance: {shade: 0.6762, texture_seed: 1711956793}
  passage: {shape: cube, y: -0.4995, z: 2.7321, size: 1.1514}
  mesh: meshes/wall_02.obj
