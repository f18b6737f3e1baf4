format_version: 1
name: level_020
seed: 5000
corridor: {length: 54.9796, width: 6.0, height: 4.0, shade: 0.6606}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 52.9796
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2047, texture_seed: 118511035}
  passage: {shape: sphere, y: 0.0604, z: 2.6703, size: 2.0727}
  mesh: meshes/wall_00.obj
- x: 8.5682
  thickness: 0.3
  appearance: {shade: 0.6382, texture_seed: 363665608}
  passage: {shape: sphere, y: 1.4085, z: 1.7242, size: 2.3971}
  mesh: meshes/wall_01.obj
- x: 12.2009
  thickness: 0.3
  appearance: {shade: 0.2497, texture_seed: 755129874}
  passage: {shape: cube, y: 1.4147, z: 1.8195, size: 1.918}
  mesh: meshes/wall_02.obj
- x: 17.6105
  thickness: 0.3
  appearance: {shade: 0.7155, texture_seed: 1172141999}
  passage: {shape: sphere, y: -0.1269, z: 1.5623, size: 1.6816}
  mesh: meshes/wall_03.obj
- x: 20.6512
  thickness: 0.3
  appearance: {shade: 0.1239, texture_seed: 285792259}
  passage: {shape: cube, y: -0.0934, z: 1.4011, size: 2.2972}
  mesh: meshes/wall_04.obj
- x: 25.651
  thickness: 0.3
  appearance: {shade: 0.7077, texture_seed: 2047457898}
  passage: {shape: sphere, y: 0.3678, z: 1.9337, size: 2.2542}
  mesh: meshes/wall_05.obj
- x: 30.025
  thickness: 0.3
  appearance: {shade: 0.1009, texture_seed: 1248220983}
  passage: {shape: sphere, y: 0.3218, z: 1.8691, size: 1.3316}
  mesh: meshes/wall_06.obj
- x: 33.3976
  thickness: 0.3
  appearance: {shade: 0.8597, texture_seed: 484410365}
  passage: {shape: cube, y: -1.2438, z: 2.3331, size: 1.1193}
  mesh: meshes/wall_07.obj
- x: 38.4559
  thickness: 0.3
  appearance: {shade: 0.3244, texture_seed: 1670219964}
  passage: {shape: cube, y: 1.1715, z: 2.1656, size: 1.7183}
  mesh: meshes/wall_08.obj
- x: 44.0385
  thickness: 0.3
  appearance: {shade: 0.6149, texture_seed: 1830270437}
  passage: {shape: cube, y: -0.4316, z: 2.5746, size: 2.1734}
  mesh: meshes/wall_09.obj
- x: 47.0647
  thickness: 0.3
  appearance: {shade: 0.3227, texture_seed: 1555904167}
  passage: {shape: sphere, y: 1.2713, z: 2.6965, size: 1.6844}
  mesh: meshes/wall_10.obj
- x: 52.4296
  thickness: 0.3
  appearance: {shade: 0.6921, texture_seed: 11045732}
  passage: {shape: cube, y: -0.1587, z: 1.7574, size: 1.2192}
  mesh: meshes/wall_11.obj
