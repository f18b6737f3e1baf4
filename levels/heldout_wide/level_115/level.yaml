format_version: 1
name: level_115
seed: 5000
corridor: {length: 52.0961, width: 6.0, height: 4.0, shade: 0.6168}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 50.0961
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2568, texture_seed: 284636721}
  passage: {shape: sphere, y: 0.4142, z: 2.2421, size: 1.1788}
  mesh: meshes/wall_00.obj
- x: 7.4195
  thickness: 0.3
  appearance: {shade: 0.6873, texture_seed: 1948681357}
  passage: {shape: cube, y: -1.143, z: 2.2765, size: 2.2325}
  mesh: meshes/wall_01.obj
- x: 12.2454
  thickness: 0.3
  appearance: {shade: 0.0953, texture_seed: 1004842224}
  passage: {shape: cube, y: -0.2089, z: 2.5153, size: 1.4737}
  mesh: meshes/wall_02.obj
- x: 17.9625
  thickness: 0.3
  appearance: {shade: 0.7134, texture_seed: 2044904736}
  passage: {shape: sphere, y: 1.0873, z: 2.188, size: 1.9103}
  mesh: meshes/wall_03.obj
- x: 22.6081
  thickness: 0.3
  appearance: {shade: 0.2621, texture_seed: 1930459573}
  passage: {shape: cube, y: 0.9739, z: 1.6275, size: 2.1148}
  mesh: meshes/wall_04.obj
- x: 25.7721
  thickness: 0.3
  appearance: {shade: 0.7621, texture_seed: 1631264097}
  passage: {shape: sphere, y: -0.3971, z: 2.4185, size: 1.2405}
  mesh: meshes/wall_05.obj
- x: 30.6917
  thickness: 0.3
  appearance: {shade: 0.1424, texture_seed: 950641705}
  passage: {shape: sphere, y: 1.123, z: 1.5097, size: 1.7395}
  mesh: meshes/wall_06.obj
- x: 33.9434
  thickness: 0.3
  appearance: {shade: 0.6601, texture_seed: 1828644523}
  passage: {shape: sphere, y: -0.3422, z: 2.7224, size: 1.8775}
  mesh: meshes/wall_07.obj
- x: 39.2416
  thickness: 0.3
  appearance: {shade: 0.2911, texture_seed: 1386745576}
  passage: {shape: cube, y: -1.1421, z: 2.5742, size: 2.2547}
  mesh: meshes/wall_08.obj
- x: 43.6286
  thickness: 0.3
  appearance: {shade: 0.7115, texture_seed: 1031252192}
  passage: {shape: sphere, y: 0.0577, z: 1.761, size: 2.0}
  mesh: meshes/wall_09.obj
- x: 49.5461
  thickness: 0.3
  appearance: {shade: 0.0993, texture_seed: 1479337736}
  passage: {shape: cube, y: 0.3904, z: 1.7096, size: 1.5916}
  mesh: meshes/wall_10.obj
