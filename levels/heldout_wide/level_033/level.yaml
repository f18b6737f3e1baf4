format_version: 1
name: level_033
seed: 5000
corridor: {length: 72.3208, width: 6.0, height: 4.0, shade: 0.5978}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 70.3208
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1618, texture_seed: 668177234}
  passage: {shape: sphere, y: -0.1094, z: 2.4855, size: 1.7986}
  mesh: meshes/wall_00.obj
- x: 9.0376
  thickness: 0.3
  appearance: {shade: 0.6621, texture_seed: 714848294}
  passage: {shape: cube, y: 0.6516, z: 1.4139, size: 1.8516}
  mesh: meshes/wall_01.obj
- x: 14.7083
  thickness: 0.3
  appearance: {shade: 0.3484, texture_seed: 299385552}
  passage: {shape: sphere, y: 0.3385, z: 1.5563, size: 1.2295}
  mesh: meshes/wall_02.obj
- x: 19.7167
  thickness: 0.3
  appearance: {shade: 0.8245, texture_seed: 527998541}
  passage: {shape: cube, y: 0.0198, z: 2.4881, size: 1.132}
  mesh: meshes/wall_03.obj
- x: 25.578
  thickness: 0.3
  appearance: {shade: 0.344, texture_seed: 993271216}
  passage: {shape: sphere, y: -0.4236, z: 1.8488, size: 2.3389}
  mesh: meshes/wall_04.obj
- x: 31.3223
  thickness: 0.3
  appearance: {shade: 0.6428, texture_seed: 764540528}
  passage: {shape: cube, y: -1.4206, z: 1.4968, size: 2.1737}
  mesh: meshes/wall_05.obj
- x: 35.3373
  thickness: 0.3
  appearance: {shade: 0.3116, texture_seed: 1930824792}
  passage: {shape: sphere, y: 0.3302, z: 1.665, size: 2.0507}
  mesh: meshes/wall_06.obj
- x: 38.9909
  thickness: 0.3
  appearance: {shade: 0.7045, texture_seed: 1718069637}
  passage: {shape: sphere, y: 0.8923, z: 1.2598, size: 1.3228}
  mesh: meshes/wall_07.obj
- x: 43.2992
  thickness: 0.3
  appearance: {shade: 0.345, texture_seed: 173981936}
  passage: {shape: sphere, y: -1.3961, z: 1.2158, size: 1.6096}
  mesh: meshes/wall_08.obj
- x: 47.5441
  thickness: 0.3
  appearance: {shade: 0.7028, texture_seed: 1721301791}
  passage: {shape: cube, y: 0.4021, z: 2.6378, size: 1.6341}
  mesh: meshes/wall_09.obj
- x: 53.3684
  thickness: 0.3
  appearance: {shade: 0.1372, texture_seed: 1784937886}
  passage: {shape: cube, y: -0.4314, z: 2.0238, size: 1.6207}
  mesh: meshes/wall_10.obj
- x: 58.6451
  thickness: 0.3
  appearance: {shade: 0.6026, texture_seed: 624528944}
  passage: {shape: cube, y: 0.6439, z: 2.3717, size: 1.916}
  mesh: meshes/wall_11.obj
- x: 62.5416
  thickness: 0.3
  appearance: {shade: 0.1948, texture_seed: 381669106}
  passage: {shape: cube, y: 0.8481, z: 1.3788, size: 2.3177}
  mesh: meshes/wall_12.obj
- x: 66.6665
  thickness: 0.3
  appearance: {shade: 0.8421, texture_seed: 215919462}
  passage: {shape: sphere, y: -0.1607, z: 2.1017, size: 1.2208}
  mesh: meshes/wall_13.obj
- x: 69.7708
  thickness: 0.3
  appearance: {shade: 0.2599, texture_seed: 537544705}
  passage: {shape: cube, y: -1.0494, z: 2.5827, size: 2.2685}
  mesh: meshes/wall_14.obj
