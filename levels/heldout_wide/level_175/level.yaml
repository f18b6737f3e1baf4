format_version: 1
name: level_175
seed: 5000
corridor: {length: 64.4497, width: 6.0, height: 4.0, shade: 0.5113}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 62.4497
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2177, texture_seed: 1080689500}
  passage: {shape: sphere, y: -1.2777, z: 2.3521, size: 1.8631}
  mesh: meshes/wall_00.obj
- x: 7.5548
  thickness: 0.3
  appearance: {shade: 0.7166, texture_seed: 326695752}
  passage: {shape: sphere, y: 0.1304, z: 2.5047, size: 2.1314}
  mesh: meshes/wall_01.obj
- x: 11.2368
  thickness: 0.3
  appearance: {shade: 0.1222, texture_seed: 1796110680}
  passage: {shape: sphere, y: -0.2016, z: 1.8805, size: 1.9804}
  mesh: meshes/wall_02.obj
- x: 16.183
  thickness: 0.3
  appearance: {shade: 0.822, texture_seed: 755544064}
  passage: {shape: cube, y: -0.965, z: 2.3728, size: 2.3831}
  mesh: meshes/wall_03.obj
- x: 19.8043
  thickness: 0.3
  appearance: {shade: 0.1741, texture_seed: 262946234}
  passage: {shape: cube, y: -0.4512, z: 2.7062, size: 1.0844}
  mesh: meshes/wall_04.obj
- x: 25.4435
  thickness: 0.3
  appearance: {shade: 0.8609, texture_seed: 141641687}
  passage: {shape: cube, y: 0.8332, z: 1.4812, size: 1.5156}
  mesh: meshes/wall_05.obj
- x: 30.5575
  thickness: 0.3
  appearance: {shade: 0.1916, texture_seed: 1828476615}
  passage: {shape: sphere, y: 0.7147, z: 2.1299, size: 1.4246}
  mesh: meshes/wall_06.obj
- x: 35.7622
  thickness: 0.3
  appearance: {shade: 0.5838, texture_seed: 331293496}
  passage: {shape: cube, y: 0.2143, z: 2.1205, size: 2.3763}
  mesh: meshes/wall_07.obj
- x: 38.8015
  thickness: 0.3
  appearance: {shade: 0.2244, texture_seed: 27329810}
  passage: {shape: cube, y: -1.2615, z: 1.3089, size: 2.0643}
  mesh: meshes/wall_08.obj
- x: 44.0283
  thickness: 0.3
  appearance: {shade: 0.7924, texture_seed: 1815479233}
  passage: {shape: sphere, y: 0.5586, z: 2.6084, size: 1.4737}
  mesh: meshes/wall_09.obj
- x: 49.3384
  thickness: 0.3
  appearance: {shade: 0.2783, texture_seed: 2147017186}
  passage: {shape: cube, y: -0.1904, z: 1.5721, size: 1.4721}
  mesh: meshes/wall_10.obj
- x: 52.9048
  thickness: 0.3
  appearance: {shade: 0.6435, texture_seed: 1635793820}
  passage: {shape: sphere, y: -0.818, z: 1.594, size: 2.1798}
  mesh: meshes/wall_11.obj
- x: 56.8664
  thickness: 0.3
  appearance: {shade: 0.2479, texture_seed: 546660700}
  passage: {shape: cube, y: -1.0522, z: 2.0191, size: 1.355}
  mesh: meshes/wall_12.obj
- x: 61.8997
  thickness: 0.3
  appearance: {shade: 0.7223, texture_seed: 399518230}
  passage: {shape: sphere, y: -1.1308, z: 1.2072, size: 1.2275}
  mesh: meshes/wall_13.obj
