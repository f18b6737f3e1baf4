format_version: 1
name: level_048
seed: 4000
corridor: {length: 17.7485, width: 6.0, height: 4.0, shade: 0.5485}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 15.7485
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1815, texture_seed: 1487367082}
  passage: {shape: cube, y: -1.3014, z: 1.9172, size: 2.3973}
  mesh: meshes/wall_00.obj
- x: 8.5174
  thickness: 0.3
  appearance: {shade: 0.7722, texture_seed: 1953574120}
  passage: {shape: cube, y: -0.4099, z: 1.4758, size: 1.8207}
  mesh: meshes/wall_01.obj
- x: 12.1873
  thickness: 0.3
  appearance: {shade: 0.2196, texture_seed: 1946193031}
  passage: {shape: cube, y: 0.3211, z: 2.1775, size: 2.3425}
  mesh: meshes/wall_02.obj
- x: 15.1985
  thickness: 0.3
  appearance: {shade: 0.8136, texture_seed: 880150230}
  passage: {shape: cube, y: 0.5141, z: 1.5464, size: 1.8167}
  mesh: meshes/wall_03.obj
