format_version: 1
name: level_001
seed: 5000
corridor: {length: 32.1191, width: 6.0, height: 4.0, shade: 0.6964}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 30.1191
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2664, texture_seed: 1354455175}
  passage: {shape: sphere, y: 0.4856, z: 2.5484, size: 2.1537}
  mesh: meshes/wall_00.obj
- x: 8.9184
  thickness: 0.3
  appearance: {shade: 0.7326, texture_seed: 1336832428}
  passage: {shape: sphere, y: 1.1495, z: 2.013, size: 2.3462}
  mesh: meshes/wall_01.obj
- x: 14.4686
  thickness: 0.3
  appearance: {shade: 0.3273, texture_seed: 863228802}
  passage: {shape: cube, y: 0.7107, z: 2.0077, size: 1.3221}
  mesh: meshes/wall_02.obj
- x: 18.6862
  thickness: 0.3
  appearance: {shade: 0.7698, texture_seed: 2112754124}
  passage: {shape: cube, y: -0.9707, z: 2.6411, size: 1.4382}
  mesh: meshes/wall_03.obj
- x: 24.2933
  thickness: 0.3
  appearance: {shade: 0.3288, texture_seed: 2069628864}
  passage: {shape: sphere, y: -0.8375, z: 1.8807, size: 1.9637}
  mesh: meshes/wall_04.obj
- x: 29.5691
  thickness: 0.3
  appearance: {shade: 0.6996, texture_seed: 886958065}
  passage: {shape: sphere, y: -1.4661, z: 2.4069, size: 2.2598}
  mesh: meshes/wall_05.obj
