format_version: 1
name: level_103
seed: 5000
corridor: {length: 40.9162, width: 6.0, height: 4.0, shade: 0.425}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 38.9162
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.0891, texture_seed: 342881207}
  passage: {shape: sphere, y: 0.9618, z: 2.1233, size: 1.7706}
  mesh: meshes/wall_00.obj
- x: 8.8985
  thickness: 0.3
  appearance: {shade: 0.595, texture_seed: 104032715}
  passage: {shape: cube, y: 0.7422, z: 2.3176, size: 1.376}
  mesh: meshes/wall_01.obj
- x: 12.3785
  thickness: 0.3
  appearance: {shade: 0.1586, texture_seed: 1801823886}
  passage: {shape: cube, y: -1.2999, z: 1.5115, size: 1.745}
  mesh: meshes/wall_02.obj
- x: 15.4032
  thickness: 0.3
  appearance: {shade: 0.6841, texture_seed: 1248128223}
  passage: {shape: sphere, y: 0.8789, z: 1.6896, size: 1.3216}
  mesh: meshes/wall_03.obj
- x: 19.2785
  thickness: 0.3
  appearance: {shade: 0.2554, texture_seed: 324453541}
  passage: {shape: sphere, y: -0.2026, z: 1.924, size: 1.4142}
  mesh: meshes/wall_04.obj
- x: 24.6714
  thickness: 0.3
  appearance: {shade: 0.7886, texture_seed: 999001308}
  passage: {shape: sphere, y: 1.2064, z: 2.2312, size: 2.3191}
  mesh: meshes/wall_05.obj
- x: 29.6186
  thickness: 0.3
  appearance: {shade: 0.1516, texture_seed: 549565311}
  passage: {shape: sphere, y: -0.2185, z: 2.2779, size: 1.5594}
  mesh: meshes/wall_06.obj
- x: 32.6849
  thickness: 0.3
  appearance: {shade: 0.8424, texture_seed: 1867953392}
  passage: {shape: cube, y: -0.3734, z: 1.5991, size: 2.0303}
  mesh: meshes/wall_07.obj
- x: 38.3662
  thickness: 0.3
  appearance: {shade: 0.1733, texture_seed: 1330856588}
  passage: {shape: sphere, y: -0.9367, z: 1.3914, size: 1.6239}
  mesh: meshes/wall_08.obj
