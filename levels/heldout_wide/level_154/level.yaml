format_version: 1
name: level_154
seed: 5000
corridor: {length: 48.3336, width: 6.0, height: 4.0, shade: 0.47}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 46.3336
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2128, texture_seed: 178108802}
  passage: {shape: cube, y: -1.0036, z: 1.6019, size: 1.2536}
  mesh: meshes/wall_00.obj
- x: 7.2397
  thickness: 0.3
  appearance: {shade: 0.7374, texture_seed: 591711602}
  passage: {shape: sphere, y: 0.0822, z: 2.3687, size: 2.014}
  mesh: meshes/wall_01.obj
- x: 12.7661
  thickness: 0.3
  appearance: {shade: 0.3469, texture_seed: 1912178026}
  passage: {shape: cube, y: 0.3811, z: 1.2626, size: 1.7533}
  mesh: meshes/wall_02.obj
- x: 18.547
  thickness: 0.3
  appearance: {shade: 0.6008, texture_seed: 2143089861}
  passage: {shape: sphere, y: -0.9493, z: 2.558, size: 2.0932}
  mesh: meshes/wall_03.obj
- x: 22.9159
  thickness: 0.3
  appearance: {shade: 0.0998, texture_seed: 1936462653}
  passage: {shape: sphere, y: -0.198, z: 2.4554, size: 2.095}
  mesh: meshes/wall_04.obj
- x: 28.0896
  thickness: 0.3
  appearance: {shade: 0.6713, texture_seed: 1389208013}
  passage: {shape: sphere, y: -0.2962, z: 2.6833, size: 2.1017}
  mesh: meshes/wall_05.obj
- x: 32.5577
  thickness: 0.3
  appearance: {shade: 0.2693, texture_seed: 1667618535}
  passage: {shape: sphere, y: -0.3015, z: 1.6694, size: 1.8198}
  mesh: meshes/wall_06.obj
- x: 36.0708
  thickness: 0.3
  appearance: {shade: 0.7695, texture_seed: 110231310}
  passage: {shape: cube, y: -0.7864, z: 2.0745, size: 1.5961}
  mesh: meshes/wall_07.obj
- x: 40.7375
  thickness: 0.3
  appearance: {shade: 0.1261, texture_seed: 366785111}
  passage: {shape: cube, y: 1.4417, z: 1.5396, size: 2.3537}
  mesh: meshes/wall_08.obj
- x: 45.7836
  thickness: 0.3
  appearance: {shade: 0.8424, texture_seed: 1296679180}
  passage: {shape: sphere, y: 1.4814, z: 2.7765, size: 1.9165}
  mesh: meshes/wall_09.obj
