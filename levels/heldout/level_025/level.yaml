format_version: 1
name: level_025
seed: 4000
corridor: {length: 17.3723, width: 6.0, height: 4.0, shade: 0.5957}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 15.3723
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1632, texture_seed: 1455882859}
  passage: {shape: cube, y: 1.3614, z: 2.42, size: 2.3851}
  mesh: meshes/wall_00.obj
- x: 7.4455
  thickness: 0.3
  appearance: {shade: 0.6237, texture_seed: 340077901}
  passage: {shape: sphere, y: 0.1627, z: 1.6966, size: 1.8618}
  mesh: meshes/wall_01.obj
- x: 11.2679
  thickness: 0.3
  appearance: {shade: 0.2444, texture_seed: 1145212927}
  passage: {shape: sphere, y: -0.4932, z: 1.863, size: 2.3801}
  mesh: meshes/wall_02.obj
- x: 14.8223
  thickness: 0.3
  appearance: {shade: 0.7199, texture_seed: 1646856002}
  passage: {shape: sphere, y: -0.2736, z: 1.7832, size: 1.9628}
  mesh: meshes/wall_03.obj
