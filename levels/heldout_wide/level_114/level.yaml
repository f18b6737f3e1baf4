format_version: 1
name: level_114
seed: 5000
corridor: {length: 68.7795, width: 6.0, height: 4.0, shade: 0.6649}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 66.7795
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8221, texture_seed: 1042891541}
  passage: {shape: cube, y: -0.0898, z: 2.4711, size: 1.3008}
  mesh: meshes/wall_00.obj
- x: 9.4381
  thickness: 0.3
  appearance: {shade: 0.2938, texture_seed: 1016273093}
  passage: {shape: cube, y: 0.0166, z: 1.995, size: 1.6798}
  mesh: meshes/wall_01.obj
- x: 13.6879
  thickness: 0.3
  appearance: {shade: 0.7525, texture_seed: 1280470406}
  passage: {shape: sphere, y: 0.0637, z: 1.8642, size: 1.2414}
  mesh: meshes/wall_02.obj
- x: 17.6457
  thickness: 0.3
  appearance: {shade: 0.1894, texture_seed: 1014181578}
  passage: {shape: sphere, y: -1.168, z: 1.8921, size: 2.2417}
  mesh: meshes/wall_03.obj
- x: 22.128
  thickness: 0.3
  appearance: {shade: 0.8995, texture_seed: 1031607188}
  passage: {shape: sphere, y: -0.8217, z: 2.555, size: 2.1884}
  mesh: meshes/wall_04.obj
- x: 25.4875
  thickness: 0.3
  appearance: {shade: 0.2961, texture_seed: 1381452881}
  passage: {shape: sphere, y: 0.751, z: 1.7074, size: 2.3943}
  mesh: meshes/wall_05.obj
- x: 28.9447
  thickness: 0.3
  appearance: {shade: 0.6195, texture_seed: 1616127850}
  passage: {shape: sphere, y: 0.784, z: 2.2087, size: 1.3456}
  mesh: meshes/wall_06.obj
- x: 33.6056
  thickness: 0.3
  appearance: {shade: 0.2764, texture_seed: 185412788}
  passage: {shape: cube, y: -0.868, z: 2.7886, size: 1.7484}
  mesh: meshes/wall_07.obj
- x: 38.7197
  thickness: 0.3
  appearance: {shade: 0.8495, texture_seed: 2036362786}
  passage: {shape: sphere, y: -0.8, z: 1.892, size: 1.9806}
  mesh: meshes/wall_08.obj
- x: 43.9427
  thickness: 0.3
  appearance: {shade: 0.3207, texture_seed: 584619399}
  passage: {shape: cube, y: -0.7101, z: 2.6672, size: 2.0102}
  mesh: meshes/wall_09.obj
- x: 49.8064
  thickness: 0.3
  appearance: {shade: 0.6149, texture_seed: 1258732171}
  passage: {shape: sphere, y: -1.2057, z: 1.3621, size: 1.7966}
  mesh: meshes/wall_10.obj
- x: 54.0849
  thickness: 0.3
  appearance: {shade: 0.3083, texture_seed: 633071476}
  passage: {shape: sphere, y: -0.5832, z: 2.5068, size: 1.1254}
  mesh: meshes/wall_11.obj
- x: 57.1401
  thickness: 0.3
  appearance: {shade: 0.6856, texture_seed: 922039310}
  passage: {shape: sphere, y: 0.6301, z: 1.8629, size: 2.3029}
  mesh: meshes/wall_12.obj
- x: 62.9931
  thickness: 0.3
  appearance: {shade: 0.1269, texture_seed: 242479030}
  passage: {shape: cube, y: 0.5049, z: 1.5934, size: 1.5078}
  mesh: meshes/wall_13.obj
- x: 66.2295
  thickness: 0.3
  appearance: {shade: 0.6196, texture_seed: 899932899}
  passage: {shape: sphere, y: -0.1809, z: 2.5117, size: 1.5095}
  mesh: meshes/wall_14.obj
