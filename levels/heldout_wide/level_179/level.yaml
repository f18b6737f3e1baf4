format_version: 1
name: level_179
seed: 5000
corridor: {length: 69.0909, width: 6.0, height: 4.0, shade: 0.5962}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 67.0909
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.788, texture_seed: 1519583633}
  passage: {shape: sphere, y: -0.117, z: 2.5512, size: 2.295}
  mesh: meshes/wall_00.obj
- x: 9.5212
  thickness: 0.3
  appearance: {shade: 0.3459, texture_seed: 509962019}
  passage: {shape: sphere, y: 0.9001, z: 1.3694, size: 2.2915}
  mesh: meshes/wall_01.obj
- x: 14.3854
  thickness: 0.3
  appearance: {shade: 0.7345, texture_seed: 1916922033}
  passage: {shape: sphere, y: -0.2388, z: 2.5669, size: 2.2227}
  mesh: meshes/wall_02.obj
- x: 18.5
  thickness: 0.3
  appearance: {shade: 0.244, texture_seed: 1207233921}
  passage: {shape: sphere, y: 1.3221, z: 2.6991, size: 1.434}
  mesh: meshes/wall_03.obj
- x: 22.4417
  thickness: 0.3
  appearance: {shade: 0.7447, texture_seed: 750518229}
  passage: {shape: cube, y: -0.92, z: 1.6023, size: 1.5852}
  mesh: meshes/wall_04.obj
- x: 28.1416
  thickness: 0.3
  appearance: {shade: 0.138, texture_seed: 1100372510}
  passage: {shape: sphere, y: -1.3422, z: 1.541, size: 2.3291}
  mesh: meshes/wall_05.obj
- x: 31.9165
  thickness: 0.3
  appearance: {shade: 0.7255, texture_seed: 1263472748}
  passage: {shape: cube, y: -1.1973, z: 1.8587, size: 2.1504}
  mesh: meshes/wall_06.obj
- x: 36.2072
  thickness: 0.3
  appearance: {shade: 0.1677, texture_seed: 1915267823}
  passage: {shape: sphere, y: 1.166, z: 2.7758, size: 1.6915}
  mesh: meshes/wall_07.obj
- x: 39.9626
  thickness: 0.3
  appearance: {shade: 0.5895, texture_seed: 1135275564}
  passage: {shape: cube, y: -0.2989, z: 1.2694, size: 1.9913}
  mesh: meshes/wall_08.obj
- x: 44.6957
  thickness: 0.3
  appearance: {shade: 0.096, texture_seed: 232460721}
  passage: {shape: sphere, y: -1.3076, z: 2.0467, size: 2.3506}
  mesh: meshes/wall_09.obj
- x: 49.5767
  thickness: 0.3
  appearance: {shade: 0.9, texture_seed: 1243288695}
  passage: {shape: sphere, y: 0.2494, z: 1.8987, size: 1.3201}
  mesh: meshes/wall_10.obj
- x: 53.2823
  thickness: 0.3
  appearance: {shade: 0.3279, texture_seed: 3483511}
  passage: {shape: cube, y: 0.9191, z: 1.9781, size: 1.4999}
  mesh: meshes/wall_11.obj
- x: 57.2025
  thickness: 0.3
  appearance: {shade: 0.8052, texture_seed: 1311615689}
  passage: {shape: sphere, y: 0.5686, z: 2.523, size: 2.087}
  mesh: meshes/wall_12.obj
- x: 62.2706
  thickness: 0.3
  appearance: {shade: 0.3336, texture_seed: 220143312}
  passage: {shape: cube, y: -0.0799, z: 2.4569, size: 1.3331}
  mesh: meshes/wall_13.obj
- x: 66.5409
  thickness: 0.3
  appearance: {shade: 0.59, texture_seed: 1328012378}
  passage: {shape: cube, y: -0.0064, z: 2.0786, size: 2.3377}
  mesh: meshes/wall_14.obj
