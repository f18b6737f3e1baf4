format_version: 1
name: level_146
seed: 5000
corridor: {length: 16.6792, width: 6.0, height: 4.0, shade: 0.4337}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 14.6792
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.099, texture_seed: 998745806}
  passage: {shape: sphere, y: -0.734, z: 1.8284, size: 2.2468}
  mesh: meshes/wall_00.obj
- x: 9.4065
  thickness: 0.3
  appearance: {shade: 0.5949, texture_seed: 1213812857}
  passage: {shape: cube, y: -1.1751, z: 2.3044, size: 1.6296}
  mesh: meshes/wall_01.obj
- x: 14.1292
  thickness: 0.3
  appearance: {shade: 0.1194, texture_seed: 708886194}
  passage: {shape: cube, y: -0.9489, z: 1.5937, size: 2.3459}
  mesh: meshes/wall_02.obj
