format_version: 1
name: level_083
seed: 5000
corridor: {length: 65.3622, width: 6.0, height: 4.0, shade: 0.6209}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 63.3622
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8098, texture_seed: 730438648}
  passage: {shape: cube, y: 0.0261, z: 1.4722, size: 2.1279}
  mesh: meshes/wall_00.obj
- x: 6.6195
  thickness: 0.3
  appearance: {shade: 0.2161, texture_seed: 507510684}
  passage: {shape: cube, y: 0.2995, z: 1.3411, size: 1.1658}
  mesh: meshes/wall_01.obj
- x: 10.7491
  thickness: 0.3
  appearance: {shade: 0.6499, texture_seed: 1883628023}
  passage: {shape: cube, y: 0.4863, z: 1.6426, size: 2.156}
  mesh: meshes/wall_02.obj
- x: 14.7205
  thickness: 0.3
  appearance: {shade: 0.1371, texture_seed: 801880332}
  passage: {shape: sphere, y: -0.8251, z: 1.9175, size: 1.7128}
  mesh: meshes/wall_03.obj
- x: 20.3203
  thickness: 0.3
  appearance: {shade: 0.5827, texture_seed: 785180123}
  passage: {shape: sphere, y: -0.7047, z: 2.3589, size: 1.6855}
  mesh: meshes/wall_04.obj
- x: 25.2257
  thickness: 0.3
  appearance: {shade: 0.177, texture_seed: 386176548}
  passage: {shape: sphere, y: 0.3674, z: 2.3057, size: 1.834}
  mesh: meshes/wall_05.obj
- x: 28.6305
  thickness: 0.3
  appearance: {shade: 0.6584, texture_seed: 1903831024}
  passage: {shape: cube, y: -0.8871, z: 1.3949, size: 1.7923}
  mesh: meshes/wall_06.obj
- x: 33.5358
  thickness: 0.3
  appearance: {shade: 0.0837, texture_seed: 1515409123}
  passage: {shape: cube, y: 0.0083, z: 2.7636, size: 1.8726}
  mesh: meshes/wall_07.obj
- x: 37.5362
  thickness: 0.3
  appearance: {shade: 0.8302, texture_seed: 478063557}
  passage: {shape: cube, y: 1.4457, z: 2.0341, size: 2.341}
  mesh: meshes/wall_08.obj
- x: 40.7139
  thickness: 0.3
  appearance: {shade: 0.3091, texture_seed: 1845795230}
  passage: {shape: cube, y: -0.3427, z: 1.3019, size: 1.9427}
  mesh: meshes/wall_09.obj
- x: 46.3283
  thickness: 0.3
  appearance: {shade: 0.5986, texture_seed: 1854569346}
  passage: {shape: sphere, y: 0.0727, z: 2.6771, size: 1.094}
  mesh: meshes/wall_10.obj
- x: 52.1358
  thickness: 0.3
  appearance: {shade: 0.2013, texture_seed: 1715428078}
  passage: {shape: sphere, y: -0.9041, z: 2.2797, size: 1.0795}
  mesh: meshes/wall_11.obj
- x: 57.1954
  thickness: 0.3
  appearance: {shade: 0.6292, texture_seed: 222835945}
  passage: {shape: sphere, y: 0.0365, z: 1.9333, size: 1.8356}
  mesh: meshes/wall_12.obj
- x: 62.8122
  thickness: 0.3
  appearance: {shade: 0.1073, texture_seed: 1558814613}
  passage: {shape: cube, y: 1.3542, z: 2.7694, size: 1.2346}
  mesh: meshes/wall_13.obj
