format_version: 1
name: level_186
seed: 5000
corridor: {length: 49.3372, width: 6.0, height: 4.0, shade: 0.4252}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 47.3372
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6767, texture_seed: 78803726}
  passage: {shape: sphere, y: -1.202, z: 2.5498, size: 1.9582}
  mesh: meshes/wall_00.obj
- x: 7.3677
  thickness: 0.3
  appearance: {shade: 0.2538, texture_seed: 1451453086}
  passage: {shape: cube, y: 0.8015, z: 1.4633, size: 1.446}
  mesh: meshes/wall_01.obj
- x: 12.2491
  thickness: 0.3
  appearance: {shade: 0.671, texture_seed: 127970479}
  passage: {shape: sphere, y: 0.1836, z: 2.4511, size: 2.1352}
  mesh: meshes/wall_02.obj
- x: 16.4605
  thickness: 0.3
  appearance: {shade: 0.1359, texture_seed: 1957735442}
  passage: {shape: sphere, y: 1.4351, z: 1.8742, size: 2.2241}
  mesh: meshes/wall_03.obj
- x: 21.5342
  thickness: 0.3
  appearance: {shade: 0.6288, texture_seed: 1981012636}
  passage: {shape: cube, y: -0.2665, z: 2.3643, size: 2.3481}
  mesh: meshes/wall_04.obj
- x: 27.0495
  thickness: 0.3
  appearance: {shade: 0.3183, texture_seed: 572194246}
  passage: {shape: sphere, y: -0.7083, z: 2.1813, size: 1.8228}
  mesh: meshes/wall_05.obj
- x: 32.7316
  thickness: 0.3
  appearance: {shade: 0.7473, texture_seed: 163158238}
  passage: {shape: cube, y: 0.7907, z: 1.5276, size: 2.195}
  mesh: meshes/wall_06.obj
- x: 37.904
  thickness: 0.3
  appearance: {shade: 0.3462, texture_seed: 1459745268}
  passage: {shape: sphere, y: -0.2478, z: 2.1798, size: 1.7309}
  mesh: meshes/wall_07.obj
- x: 41.8015
  thickness: 0.3
  appearance: {shade: 0.75, texture_seed: 1306190725}
  passage: {shape: cube, y: -1.4164, z: 2.6034, size: 1.6433}
  mesh: meshes/wall_08.obj
- x: 46.7872
  thickness: 0.3
  appearance: {shade: 0.3259, texture_seed: 964952928}
  passage: {shape: cube, y: -0.5659, z: 2.6483, size: 2.2308}
  mesh: meshes/wall_09.obj
