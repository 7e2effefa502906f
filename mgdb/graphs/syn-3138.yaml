id: syn-3138
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_r+arms_raised+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_r
  left_arm_pose: arms_raised
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.024249182785810022, volume: 0.0009249980729206814,
  height: 0.931958762886598}
- {id: 1, label: ARM_B, length: 0.1746586559242827, volume: 0.10506436444924074, height: 0.7804402340484814}
- {id: 2, label: LEG_B, length: 0.21302081175144436, volume: 0.24227241193247515,
  height: 0.4007918721051845}
- {id: 3, label: HEAD, length: 0.07637026882128166, volume: 0.11901641871579434, height: 0.7725894481503942}
- {id: 4, label: BODY, length: 0.07615225290380154, volume: 0.17320588915439758, height: 0.5878310086921368}
- {id: 5, label: ARM_A, length: 0.19163729632378165, volume: 0.10159562167578817,
  height: 0.8456394538868764}
- {id: 6, label: LEG_A, length: 0.24391153148959804, volume: 0.2579202959993833, height: 0.22920313817026516}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
