format_version: 1
name: level_148
seed: 5000
corridor: {length: 48.478, width: 6.0, height: 4.0, shade: 0.6749}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 46.478
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2492, texture_seed: 1888573201}
  passage: {shape: sphere, y: 0.3335, z: 1.4394, size: 1.5978}
  mesh: meshes/wall_00.obj
- x: 8.3944
  thickness: 0.3
  appearance: {shade: 0.7485, texture_seed: 518654169}
  passage: {shape: cube, y: 0.6556, z: 2.2494, size: 1.4137}
  mesh: meshes/wall_01.obj
- x: 12.0598
  thickness: 0.3
  appearance: {shade: 0.2754, texture_seed: 814334920}
  passage: {shape: cube, y: -1.1532, z: 2.3395, size: 1.4124}
  mesh: meshes/wall_02.obj
- x: 16.3279
  thickness: 0.3
  appearance: {shade: 0.8029, texture_seed: 2001291177}
  passage: {shape: sphere, y: -0.0748, z: 2.1891, size: 2.0535}
  mesh: meshes/wall_03.obj
- x: 21.1819
  thickness: 0.3
  appearance: {shade: 0.2738, texture_seed: 1036686751}
  passage: {shape: cube, y: 1.1149, z: 2.7323, size: 1.4206}
  mesh: meshes/wall_04.obj
- x: 25.5592
  thickness: 0.3
  appearance: {shade: 0.7539, texture_seed: 1698346541}
  passage: {shape: cube, y: -1.1755, z: 1.5759, size: 1.7244}
  mesh: meshes/wall_05.obj
- x: 31.1564
  thickness: 0.3
  appearance: {shade: 0.274, texture_seed: 726822533}
  passage: {shape: sphere, y: -0.1458, z: 1.8738, size: 1.3614}
  mesh: meshes/wall_06.obj
- x: 35.6437
  thickness: 0.3
  appearance: {shade: 0.6655, texture_seed: 297771096}
  passage: {shape: cube, y: -1.47, z: 2.7452, size: 1.3024}
  mesh: meshes/wall_07.obj
- x: 40.9104
  thickness: 0.3
  appearance: {shade: 0.302, texture_seed: 1190791573}
  passage: {shape: cube, y: 0.2024, z: 2.6998, size: 1.9863}
  mesh: meshes/wall_08.obj
- x: 45.928
  thickness: 0.3
  appearance: {shade: 0.6368, texture_seed: 1752220607}
  passage: {shape: sphere, y: -0.3826, z: 2.3485, size: 1.56}
  mesh: meshes/wall_09.obj
