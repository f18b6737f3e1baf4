format_version: 1
name: level_138
seed: 5000
corridor: {length: 31.2799, width: 6.0, height: 4.0, shade: 0.635}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 29.2799
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.0948, texture_seed: 1761114074}
  passage: {shape: sphere, y: 1.2551, z: 2.005, size: 1.2692}
  mesh: meshes/wall_00.obj
- x: 8.3688
  thickness: 0.3
  appearance: {shade: 0.8059, texture_seed: 1318003055}
  passage: {shape: sphere, y: -0.0998, z: 2.0657, size: 1.9524}
  mesh: meshes/wall_01.obj
- x: 12.2853
  thickness: 0.3
  appearance: {shade: 0.2695, texture_seed: 1203983305}
  passage: {shape: sphere, y: -0.7545, z: 1.3228, size: 1.1746}
  mesh: meshes/wall_02.obj
- x: 17.4747
  thickness: 0.3
  appearance: {shade: 0.6802, texture_seed: 304822418}
  passage: {shape: sphere, y: 1.3131, z: 2.7101, size: 1.2193}
  mesh: meshes/wall_03.obj
- x: 23.2329
  thickness: 0.3
  appearance: {shade: 0.143, texture_seed: 638638032}
  passage: {shape: cube, y: 1.3984, z: 1.8502, size: 1.0671}
  mesh: meshes/wall_04.obj
- x: 28.7299
  thickness: 0.3
  appearance: {shade: 0.6563, texture_seed: 1860424042}
  passage: {shape: sphere, y: -1.3403, z: 2.377, size: 1.5569}
  mesh: meshes/wall_05.obj
