format_version: 1
name: level_126
seed: 5000
corridor: {length: 30.7797, width: 6.0, height: 4.0, shade: 0.5766}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 28.7797
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8358, texture_seed: 272674640}
  passage: {shape: cube, y: 0.5705, z: 2.5828, size: 1.5128}
  mesh: meshes/wall_00.obj
- x: 8.9419
  thickness: 0.3
  appearance: {shade: 0.1019, texture_seed: 475592142}
  passage: {shape: cube, y: -0.9277, z: 2.6186, size: 1.8099}
  mesh: meshes/wall_01.obj
- x: 13.3872
  thickness: 0.3
  appearance: {shade: 0.724, texture_seed: 1565948454}
  passage: {shape: sphere, y: 0.7967, z: 1.5218, size: 1.5796}
  mesh: meshes/wall_02.obj
- x: 18.4476
  thickness: 0.3
  appearance: {shade: 0.1467, texture_seed: 1519848686}
  passage: {shape: sphere, y: 0.1634, z: 1.5179, size: 1.0892}
  mesh: meshes/wall_03.obj
- x: 22.2951
  thickness: 0.3
  appearance: {shade: 0.813, texture_seed: 79519600}
  passage: {shape: cube, y: 0.9317, z: 2.6011, size: 2.1863}
  mesh: meshes/wall_04.obj
- x: 28.2297
  thickness: 0.3
  appearance: {shade: 0.2748, texture_seed: 1652957455}
  passage: {shape: sphere, y: -0.7249, z: 2.5274, size: 2.0112}
  mesh: meshes/wall_05.obj
