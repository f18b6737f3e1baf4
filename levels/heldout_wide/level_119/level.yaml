format_version: 1
name: level_119
seed: 5000
corridor: {length: 67.4944, width: 6.0, height: 4.0, shade: 0.5472}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 65.4944
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6659, texture_seed: 1283084706}
  passage: {shape: sphere, y: -0.3407, z: 2.5987, size: 2.203}
  mesh: meshes/wall_00.obj
- x: 9.1114
  thickness: 0.3
  appearance: {shade: 0.1625, texture_seed: 1703998663}
  passage: {shape: sphere, y: -0.134, z: 2.2399, size: 1.9706}
  mesh: meshes/wall_01.obj
- x: 13.2237
  thickness: 0.3
  appearance: {shade: 0.8464, texture_seed: 871193834}
  passage: {shape: sphere, y: 1.1579, z: 2.0364, size: 2.1655}
  mesh: meshes/wall_02.obj
- x: 18.7258
  thickness: 0.3
  appearance: {shade: 0.1319, texture_seed: 401082842}
  passage: {shape: cube, y: -0.7669, z: 1.8648, size: 2.0332}
  mesh: meshes/wall_03.obj
- x: 21.7537
  thickness: 0.3
  appearance: {shade: 0.6357, texture_seed: 948166928}
  passage: {shape: cube, y: -1.0725, z: 1.3608, size: 1.4525}
  mesh: meshes/wall_04.obj
- x: 25.852
  thickness: 0.3
  appearance: {shade: 0.2234, texture_seed: 460196269}
  passage: {shape: sphere, y: -1.4518, z: 2.7387, size: 1.2166}
  mesh: meshes/wall_05.obj
- x: 29.8392
  thickness: 0.3
  appearance: {shade: 0.661, texture_seed: 1566082146}
  passage: {shape: cube, y: -0.9612, z: 1.8882, size: 2.0618}
  mesh: meshes/wall_06.obj
- x: 34.8535
  thickness: 0.3
  appearance: {shade: 0.1774, texture_seed: 1102155545}
  passage: {shape: cube, y: 1.0075, z: 1.9808, size: 2.2217}
  mesh: meshes/wall_07.obj
- x: 40.194
  thickness: 0.3
  appearance: {shade: 0.6494, texture_seed: 329327547}
  passage: {shape: sphere, y: 0.8199, z: 2.3264, size: 1.6248}
  mesh: meshes/wall_08.obj
- x: 45.6712
  thickness: 0.3
  appearance: {shade: 0.1691, texture_seed: 1761765662}
  passage: {shape: cube, y: -0.2879, z: 1.9732, size: 2.0226}
  mesh: meshes/wall_09.obj
- x: 51.6175
  thickness: 0.3
  appearance: {shade: 0.8666, texture_seed: 56811526}
  passage: {shape: sphere, y: 0.8918, z: 1.7026, size: 2.2344}
  mesh: meshes/wall_10.obj
- x: 56.0474
  thickness: 0.3
  appearance: {shade: 0.2729, texture_seed: 1021520029}
  passage: {shape: sphere, y: 0.127, z: 2.049, size: 1.0682}
  mesh: meshes/wall_11.obj
- x: 61.7217
  thickness: 0.3
  appearance: {shade: 0.7995, texture_seed: 171899814}
  passage: {shape: cube, y: 1.0589, z: 2.214, size: 1.953}
  mesh: meshes/wall_12.obj
- x: 64.9444
  thickness: 0.3
  appearance: {shade: 0.3485, texture_seed: 1599499421}
  passage: {shape: sphere, y: -0.3295, z: 2.0829, size: 1.2276}
  mesh: meshes/wall_13.obj
