format_version: 1
name: level_086
seed: 4000
corridor: {length: 34.0571, width: 6.0, height: 4.0, shade: 0.5974}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 32.0571
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6624, texture_seed: 1419637364}
  passage: {shape: sphere, y: 0.1999, z: 1.4093, size: 1.7161}
  mesh: meshes/wall_00.obj
- x: 7.1287
  thickness: 0.3
  appearance: {shade: 0.2286, texture_seed: 801405639}
  passage: {shape: cube, y: -0.496, z: 2.1458, size: 2.0473}
  mesh: meshes/wall_01.obj
- x: 10.404
  thickness: 0.3
  appearance: {shade: 0.6511, texture_seed: 1430494290}
  passage: {shape: cube, y: -0.9351, z: 2.2997, size: 1.8679}
  mesh: meshes/wall_02.obj
- x: 15.3603
  thickness: 0.3
  appearance: {shade: 0.2733, texture_seed: 2011655493}
  passage: {shape: sphere, y: -0.9454, z: 2.6159, size: 2.1329}
  mesh: meshes/wall_03.obj
- x: 18.8566
  thickness: 0.3
  appearance: {shade: 0.8386, texture_seed: 1423931292}
  passage: {shape: sphere, y: -0.8362, z: 2.5046, size: 2.2545}
  mesh: meshes/wall_04.obj
- x: 22.6791
  thickness: 0.3
  appearance: {shade: 0.0881, texture_seed: 850167755}
  passage: {shape: sphere, y: -0.502, z: 2.647, size: 2.1617}
  mesh: meshes/wall_05.obj
- x: 27.0
  thickness: 0.3
  appearance: {shade: 0.6595, texture_seed: 1691282501}
  passage: {shape: sphere, y: 0.2398, z: 2.6156, size: 2.3173}
  mesh: meshes/wall_06.obj
- x: 31.5071
  thickness: 0.3
  appearance: {shade: 0.2796, texture_seed: 717968931}
  passage: {shape: sphere, y: -0.5735, z: 2.7727, size: 1.8275}
  mesh: meshes/wall_07.obj
