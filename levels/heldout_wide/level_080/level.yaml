format_version: 1
name: level_080
seed: 5000
corridor: {length: 43.8816, width: 6.0, height: 4.0, shade: 0.5617}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 41.8816
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.307, texture_seed: 2126317978}
  passage: {shape: sphere, y: -1.2894, z: 2.189, size: 2.2307}
  mesh: meshes/wall_00.obj
- x: 7.4435
  thickness: 0.3
  appearance: {shade: 0.7644, texture_seed: 598413819}
  passage: {shape: sphere, y: 0.8795, z: 1.6713, size: 1.6243}
  mesh: meshes/wall_01.obj
- x: 12.0626
  thickness: 0.3
  appearance: {shade: 0.2222, texture_seed: 26743949}
  passage: {shape: sphere, y: -1.1119, z: 1.9424, size: 1.3002}
  mesh: meshes/wall_02.obj
- x: 16.3571
  thickness: 0.3
  appearance: {shade: 0.6457, texture_seed: 327282922}
  passage: {shape: sphere, y: 0.2904, z: 1.7191, size: 1.624}
  mesh: meshes/wall_03.obj
- x: 20.6723
  thickness: 0.3
  appearance: {shade: 0.3319, texture_seed: 1931198450}
  passage: {shape: cube, y: -0.8804, z: 2.6985, size: 1.8196}
  mesh: meshes/wall_04.obj
- x: 24.9078
  thickness: 0.3
  appearance: {shade: 0.7583, texture_seed: 100840316}
  passage: {shape: sphere, y: -0.6344, z: 2.6271, size: 1.7163}
  mesh: meshes/wall_05.obj
- x: 29.3725
  thickness: 0.3
  appearance: {shade: 0.106, texture_seed: 897038563}
  passage: {shape: cube, y: -0.638, z: 1.6578, size: 1.609}
  mesh: meshes/wall_06.obj
- x: 32.4308
  thickness: 0.3
  appearance: {shade: 0.7043, texture_seed: 1940142681}
  passage: {shape: sphere, y: 0.8138, z: 1.4108, size: 2.1268}
  mesh: meshes/wall_07.obj
- x: 37.4949
  thickness: 0.3
  appearance: {shade: 0.2743, texture_seed: 1873061654}
  passage: {shape: sphere, y: 0.7398, z: 2.1549, size: 1.7444}
  mesh: meshes/wall_08.obj
- x: 41.3316
  thickness: 0.3
  appearance: {shade: 0.7225, texture_seed: 766707390}
  passage: {shape: cube, y: -1.0544, z: 2.6834, size: 1.3703}
  mesh: meshes/wall_09.obj
