format_version: 1
name: level_147
seed: 5000
corridor: {length: 68.0071, width: 6.0, height: 4.0, shade: 0.6557}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 66.0071
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1108, texture_seed: 1302289522}
  passage: {shape: sphere, y: -0.0537, z: 2.4095, size: 1.5595}
  mesh: meshes/wall_00.obj
- x: 8.0208
  thickness: 0.3
  appearance: {shade: 0.5802, texture_seed: 389158530}
  passage: {shape: cube, y: -0.8362, z: 1.9645, size: 2.2282}
  mesh: meshes/wall_01.obj
- x: 11.2887
  thickness: 0.3
  appearance: {shade: 0.1352, texture_seed: 1836687749}
  passage: {shape: cube, y: 1.0296, z: 2.7991, size: 1.3187}
  mesh: meshes/wall_02.obj
- x: 16.8938
  thickness: 0.3
  appearance: {shade: 0.7698, texture_seed: 1170277797}
  passage: {shape: cube, y: -0.0826, z: 1.5821, size: 1.5258}
  mesh: meshes/wall_03.obj
- x: 20.1788
  thickness: 0.3
  appearance: {shade: 0.1717, texture_seed: 197256130}
  passage: {shape: sphere, y: -0.68, z: 2.5327, size: 1.6406}
  mesh: meshes/wall_04.obj
- x: 23.2474
  thickness: 0.3
  appearance: {shade: 0.738, texture_seed: 1718772608}
  passage: {shape: cube, y: -0.4945, z: 2.3028, size: 1.9037}
  mesh: meshes/wall_05.obj
- x: 28.5323
  thickness: 0.3
  appearance: {shade: 0.0915, texture_seed: 7364969}
  passage: {shape: sphere, y: 0.9895, z: 1.774, size: 2.2217}
  mesh: meshes/wall_06.obj
- x: 33.9344
  thickness: 0.3
  appearance: {shade: 0.8835, texture_seed: 1162326516}
  passage: {shape: sphere, y: -0.5334, z: 1.8536, size: 1.1603}
  mesh: meshes/wall_07.obj
- x: 37.1037
  thickness: 0.3
  appearance: {shade: 0.2006, texture_seed: 1719642545}
  passage: {shape: sphere, y: 0.4864, z: 2.5917, size: 1.5038}
  mesh: meshes/wall_08.obj
- x: 41.2489
  thickness: 0.3
  appearance: {shade: 0.8768, texture_seed: 989993181}
  passage: {shape: sphere, y: 1.2612, z: 2.2081, size: 1.5156}
  mesh: meshes/wall_09.obj
- x: 46.7397
  thickness: 0.3
  appearance: {shade: 0.2057, texture_seed: 208171008}
  passage: {shape: sphere, y: -0.7836, z: 2.3648, size: 1.6906}
  mesh: meshes/wall_10.obj
- x: 51.6307
  thickness: 0.3
  appearance: {shade: 0.6758, texture_seed: 407091560}
  passage: {shape: sphere, y: 0.2985, z: 1.5485, size: 2.0923}
  mesh: meshes/wall_11.obj
- x: 56.3062
  thickness: 0.3
  appearance: {shade: 0.284, texture_seed: 716255491}
  passage: {shape: cube, y: 1.2193, z: 1.6624, size: 1.8773}
  mesh: meshes/wall_12.obj
- x: 60.0621
  thickness: 0.3
  appearance: {shade: 0.6872, texture_seed: 707561851}
  passage: {shape: sphere, y: 0.1158, z: 2.6893, size: 2.1202}
  mesh: meshes/wall_13.obj
- x: 65.4571
  thickness: 0.3
  appearance: {shade: 0.1068, texture_seed: 142217066}
  passage: {shape: sphere, y: -0.636, z: 1.5097, size: 1.3326}
  mesh: meshes/wall_14.obj
