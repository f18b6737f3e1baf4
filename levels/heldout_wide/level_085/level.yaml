format_version: 1
name: level_085
seed: 5000
corridor: {length: 71.7058, width: 6.0, height: 4.0, shade: 0.4179}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 69.7058
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2307, texture_seed: 288379677}
  passage: {shape: sphere, y: -0.5649, z: 1.6499, size: 2.1305}
  mesh: meshes/wall_00.obj
- x: 8.9697
  thickness: 0.3
  appearance: {shade: 0.7255, texture_seed: 1029902948}
  passage: {shape: cube, y: -1.3658, z: 1.5449, size: 2.2827}
  mesh: meshes/wall_01.obj
- x: 12.237
  thickness: 0.3
  appearance: {shade: 0.2256, texture_seed: 972213018}
  passage: {shape: cube, y: -1.2005, z: 2.603, size: 2.1947}
  mesh: meshes/wall_02.obj
- x: 17.286
  thickness: 0.3
  appearance: {shade: 0.5871, texture_seed: 706124980}
  passage: {shape: cube, y: 1.1161, z: 2.2447, size: 1.1193}
  mesh: meshes/wall_03.obj
- x: 23.0739
  thickness: 0.3
  appearance: {shade: 0.3103, texture_seed: 365922553}
  passage: {shape: sphere, y: 0.8682, z: 1.8878, size: 1.3058}
  mesh: meshes/wall_04.obj
- x: 28.0174
  thickness: 0.3
  appearance: {shade: 0.7043, texture_seed: 1128763520}
  passage: {shape: sphere, y: 0.673, z: 2.3318, size: 1.8693}
  mesh: meshes/wall_05.obj
- x: 32.1474
  thickness: 0.3
  appearance: {shade: 0.303, texture_seed: 622464636}
  passage: {shape: cube, y: -0.5986, z: 2.7157, size: 1.6695}
  mesh: meshes/wall_06.obj
- x: 37.4007
  thickness: 0.3
  appearance: {shade: 0.5876, texture_seed: 10670911}
  passage: {shape: sphere, y: -0.0859, z: 2.404, size: 1.1969}
  mesh: meshes/wall_07.obj
- x: 42.6835
  thickness: 0.3
  appearance: {shade: 0.2407, texture_seed: 1149500964}
  passage: {shape: cube, y: 0.5806, z: 2.6742, size: 1.8021}
  mesh: meshes/wall_08.obj
- x: 48.5322
  thickness: 0.3
  appearance: {shade: 0.7612, texture_seed: 164181269}
  passage: {shape: cube, y: 1.1175, z: 2.1055, size: 1.6026}
  mesh: meshes/wall_09.obj
- x: 52.4077
  thickness: 0.3
  appearance: {shade: 0.1904, texture_seed: 1014874790}
  passage: {shape: cube, y: -0.8473, z: 1.4632, size: 2.238}
  mesh: meshes/wall_10.obj
- x: 55.7286
  thickness: 0.3
  appearance: {shade: 0.6767, texture_seed: 21119719}
  passage: {shape: sphere, y: -1.0934, z: 2.0702, size: 2.0419}
  mesh: meshes/wall_11.obj
- x: 59.7869
  thickness: 0.3
  appearance: {shade: 0.3513, texture_seed: 1892691190}
  passage: {shape: sphere, y: 0.7202, z: 1.3331, size: 2.1253}
  mesh: meshes/wall_12.obj
- x: 65.1868
  thickness: 0.3
  appearance: {shade: 0.7891, texture_seed: 566462899}
  passage: {shape: sphere, y: 1.038, z: 2.6836, size: 2.0958}
  mesh: meshes/wall_13.obj
- x: 69.1558
  thickness: 0.3
  appearance: {shade: 0.1394, texture_seed: 329663018}
  passage: {shape: sphere, y: 1.293, z: 2.1742, size: 1.6755}
  mesh: meshes/wall_14.obj
