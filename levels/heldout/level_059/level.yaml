format_version: 1
name: level_059
seed: 4000
corridor: {length: 23.7559, width: 6.0, height: 4.0, shade: 0.5037}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 21.7559
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8924, texture_seed: 1894633532}
  passage: {shape: cube, y: 1.2957, z: 1.9794, size: 2.2519}
  mesh: meshes/wall_00.obj
- x: 8.4625
  thickness: 0.3
  appearance: {shade: 0.2138, texture_seed: 1895100142}
  passage: {shape: cube, y: 1.1386, z: 1.4099, size: 2.282}
  mesh: meshes/wall_01.obj
- x: 13.0763
  thickness: 0.3
  appearance: {shade: 0.5926, texture_seed: 2004202209}
  passage: {shape: cube, y: 1.2569, z: 1.2537, size: 1.7046}
  mesh: meshes/wall_02.obj
- x: 18.0519
  thickness: 0.3
  appearance: {shade: 0.1078, texture_seed: 959248129}
  passage: {shape: cube, y: 1.32, z: 2.0293, size: 1.8019}
  mesh: meshes/wall_03.obj
- x: 21.2059
  thickness: 0.3
  appearance: {shade: 0.7394, texture_seed: 919206876}
  passage: {shape: cube, y: 1.3484, z: 1.5619, size: 1.7059}
  mesh: meshes/wall_04.obj
