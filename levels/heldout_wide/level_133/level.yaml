format_version: 1
name: level_133
seed: 5000
corridor: {length: 30.3524, width: 6.0, height: 4.0, shade: 0.4008}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 28.3524
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2472, texture_seed: 683951274}
  passage: {shape: cube, y: 1.1228, z: 2.1686, size: 2.2888}
  mesh: meshes/wall_00.obj
- x: 8.3853
  thickness: 0.3
  appearance: {shade: 0.8882, texture_seed: 732918778}
  passage: {shape: sphere, y: -1.2358, z: 1.8305, size: 2.0129}
  mesh: meshes/wall_01.obj
- x: 12.7353
  thickness: 0.3
  appearance: {shade: 0.2439, texture_seed: 1409875039}
  passage: {shape: cube, y: 1.2324, z: 2.723, size: 1.1851}
  mesh: meshes/wall_02.obj
- x: 18.4958
  thickness: 0.3
  appearance: {shade: 0.7032, texture_seed: 126966398}
  passage: {shape: cube, y: 1.3196, z: 2.54, size: 2.2293}
  mesh: meshes/wall_03.obj
- x: 24.0416
  thickness: 0.3
  appearance: {shade: 0.2977, texture_seed: 1258645018}
  passage: {shape: sphere, y: 0.8495, z: 1.4806, size: 1.0572}
  mesh: meshes/wall_04.obj
- x: 27.8024
  thickness: 0.3
  appearance: {shade: 0.8149, texture_seed: 1127035720}
  passage: {shape: cube, y: -0.8491, z: 2.2653, size: 1.2059}
  mesh: meshes/wall_05.obj
