format_version: 1
name: level_026
seed: 5000
corridor: {length: 27.4118, width: 6.0, height: 4.0, shade: 0.5884}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 25.4118
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1111, texture_seed: 2004459980}
  passage: {shape: sphere, y: -0.0561, z: 1.9451, size: 1.9317}
  mesh: meshes/wall_00.obj
- x: 7.5857
  thickness: 0.3
  appearance: {shade: 0.7181, texture_seed: 1164641240}
  passage: {shape: sphere, y: 0.1781, z: 2.4691, size: 1.5468}
  mesh: meshes/wall_01.obj
- x: 11.9858
  thickness: 0.3
  appearance: {shade: 0.1501, texture_seed: 178974726}
  passage: {shape: sphere, y: -0.2231, z: 1.7665, size: 1.7957}
  mesh: meshes/wall_02.obj
- x: 16.0731
  thickness: 0.3
  appearance: {shade: 0.6821, texture_seed: 81476149}
  passage: {shape: sphere, y: -0.1261, z: 2.5461, size: 1.1793}
  mesh: meshes/wall_03.obj
- x: 19.9137
  thickness: 0.3
  appearance: {shade: 0.1802, texture_seed: 1273113744}
  passage: {shape: sphere, y: -0.673, z: 2.7961, size: 1.2829}
  mesh: meshes/wall_04.obj
- x: 24.8618
  thickness: 0.3
  appearance: {shade: 0.8643, texture_seed: 1786799649}
  passage: {shape: sphere, y: 0.3718, z: 2.628, size: 1.9814}
  mesh: meshes/wall_05.obj
