id: syn-1525
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_r+rest+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_r
  left_arm_pose: rest
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.19647231176006236, volume: 0.09834075273168758,
  height: 0.835374149659864}
- {id: 1, label: LEG_B, length: 0.21327873025573402, volume: 0.24672871981653852,
  height: 0.43524970963995363}
- {id: 2, label: BODY, length: 0.07882747701140551, volume: 0.18251719951436665, height: 0.6316526610644259}
- {id: 3, label: LEG_A, length: 0.2623479135546628, volume: 0.26048833130986104, height: 0.2415966386554622}
- {id: 4, label: HEAD, length: 0.08368997698474426, volume: 0.10886280857952246, height: 0.8385416666666666}
- {id: 5, label: ARM_A, length: 0.1653835904333911, volume: 0.10306218804802375, height: 0.6976190476190476}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
