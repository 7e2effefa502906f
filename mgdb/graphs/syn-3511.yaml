id: syn-3511
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_r+t_pose+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_r
  left_arm_pose: t_pose
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.15075536526401545, volume: 0.0830667069121642, height: 0.8440860215053765}
- {id: 1, label: BODY, length: 0.020107069060307275, volume: 0.027346815575007545,
  height: 0.6711469534050181}
- {id: 2, label: HEAD, length: 0.08702268704162971, volume: 0.12085722909749472, height: 0.7795698924731183}
- {id: 3, label: LEG_B, length: 0.2471411075564171, volume: 0.24020525203742832, height: 0.2182163187855787}
- {id: 4, label: LOWBODY, length: 0.07228076073475456, volume: 0.17367944461213403,
  height: 0.5649641577060932}
- {id: 5, label: LEG_A, length: 0.22666160884585201, volume: 0.23791125867793542,
  height: 0.24263674614305755}
- {id: 6, label: ARM_A, length: 0.19603140149702392, volume: 0.1169332930878358, height: 0.7254291643086208}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
