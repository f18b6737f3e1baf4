format_version: 1
name: level_019
seed: 4000
corridor: {length: 19.3565, width: 6.0, height: 4.0, shade: 0.4364}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 17.3565
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8715, texture_seed: 103761327}
  passage: {shape: sphere, y: 0.7221, z: 1.2977, size: 1.7769}
  mesh: meshes/wall_00.obj
- x: 8.5001
  thickness: 0.3
  appearance: {shade: 0.3588, texture_seed: 2105424349}
  passage: {shape: sphere, y: 1.0202, z: 1.975, size: 1.7408}
  mesh: meshes/wall_01.obj
- x: 12.2125
  thickness: 0.3
  appearance: {shade: 0.7615, texture_seed: 1597350836}
  passage: {shape: sphere, y: 1.1276, z: 2.2859, size: 2.3215}
  mesh: meshes/wall_02.obj
- x: 16.8065
  thickness: 0.3
  appearance: {shade: 0.2661, texture_seed: 1000803978}
  passage: {shape: sphere, y: 1.1337, z: 2.3537, size: 2.0725}
  mesh: meshes/wall_03.obj
