format_version: 1
name: level_061
seed: 4000
corridor: {length: 28.4831, width: 6.0, height: 4.0, shade: 0.5565}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 26.4831
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6533, texture_seed: 886269034}
  passage: {shape: sphere, y: -1.28, z: 1.7999, size: 1.6346}
  mesh: meshes/wall_00.obj
- x: 6.6139
  thickness: 0.3
  appearance: {shade: 0.3376, texture_seed: 7277786}
  passage: {shape: cube, y: -0.4412, z: 2.0257, size: 1.8572}
  mesh: meshes/wall_01.obj
- x: 10.7196
  thickness: 0.3
  appearance: {shade: 0.8195, texture_seed: 635167268}
  passage: {shape: cube, y: -0.8098, z: 2.0505, size: 1.6458}
  mesh: meshes/wall_02.obj
- x: 14.5807
  thickness: 0.3
  appearance: {shade: 0.3061, texture_seed: 1743675532}
  passage: {shape: sphere, y: 0.1838, z: 1.3684, size: 1.9988}
  mesh: meshes/wall_03.obj
- x: 18.0387
  thickness: 0.3
  appearance: {shade: 0.8515, texture_seed: 1310776526}
  passage: {shape: sphere, y: 1.2235, z: 1.8486, size: 1.7556}
  mesh: meshes/wall_04.obj
- x: 22.2084
  thickness: 0.3
  appearance: {shade: 0.3481, texture_seed: 2075523257}
  passage: {shape: sphere, y: 0.3107, z: 2.5286, size: 2.0523}
  mesh: meshes/wall_05.obj
- x: 25.9331
  thickness: 0.3
  appearance: {shade: 0.8243, texture_seed: 1500242525}
  passage: {shape: cube, y: 1.1209, z: 2.3184, size: 2.2399}
  mesh: meshes/wall_06.obj
