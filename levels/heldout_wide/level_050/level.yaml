format_version: 1
name: level_050
seed: 5000
corridor: {length: 50.0497, width: 6.0, height: 4.0, shade: 0.4301}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 48.0497
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7542, texture_seed: 1811124388}
  passage: {shape: cube, y: 0.5268, z: 1.6922, size: 1.2397}
  mesh: meshes/wall_00.obj
- x: 8.2454
  thickness: 0.3
  appearance: {shade: 0.2783, texture_seed: 361974515}
  passage: {shape: cube, y: 0.944, z: 1.6828, size: 1.0843}
  mesh: meshes/wall_01.obj
- x: 13.9282
  thickness: 0.3
  appearance: {shade: 0.7147, texture_seed: 1176266455}
  passage: {shape: sphere, y: -0.6931, z: 1.3262, size: 1.3132}
  mesh: meshes/wall_02.obj
- x: 16.9752
  thickness: 0.3
  appearance: {shade: 0.1525, texture_seed: 179430683}
  passage: {shape: cube, y: 0.7398, z: 1.2412, size: 1.8212}
  mesh: meshes/wall_03.obj
- x: 22.1357
  thickness: 0.3
  appearance: {shade: 0.6837, texture_seed: 1630740378}
  passage: {shape: sphere, y: -0.6934, z: 1.2782, size: 1.5502}
  mesh: meshes/wall_04.obj
- x: 25.5401
  thickness: 0.3
  appearance: {shade: 0.3063, texture_seed: 133279465}
  passage: {shape: sphere, y: 1.1033, z: 2.1786, size: 1.0665}
  mesh: meshes/wall_05.obj
- x: 28.9161
  thickness: 0.3
  appearance: {shade: 0.7228, texture_seed: 2021585431}
  passage: {shape: cube, y: -0.0971, z: 1.6353, size: 1.7726}
  mesh: meshes/wall_06.obj
- x: 32.3266
  thickness: 0.3
  appearance: {shade: 0.2463, texture_seed: 467461548}
  passage: {shape: cube, y: 1.0889, z: 1.9045, size: 1.6761}
  mesh: meshes/wall_07.obj
- x: 35.9953
  thickness: 0.3
  appearance: {shade: 0.8017, texture_seed: 537966075}
  passage: {shape: sphere, y: 0.6299, z: 1.2731, size: 2.0402}
  mesh: meshes/wall_08.obj
- x: 40.6974
  thickness: 0.3
  appearance: {shade: 0.1912, texture_seed: 1322690315}
  passage: {shape: sphere, y: 0.0472, z: 1.2369, size: 1.9622}
  mesh: meshes/wall_09.obj
- x: 44.037
  thickness: 0.3
  appearance: {shade: 0.6174, texture_seed: 782928240}
  passage: {shape: sphere, y: 0.8711, z: 2.1578, size: 2.122}
  mesh: meshes/wall_10.obj
- x: 47.4997
  thickness: 0.3
  appearance: {shade: 0.1551, texture_seed: 365373900}
  passage: {shape: sphere, y: 1.3411, z: 2.1649, size: 1.5465}
  mesh: meshes/wall_11.obj
