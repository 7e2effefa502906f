id: syn-2854
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat+lunge_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
  left_arm_pose: lunge_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.17689181952521843, volume: 0.10094537815126052,
  height: 0.7987891737891739}
- {id: 1, label: LEG_B, length: 0.21564930844870928, volume: 0.2610294117647059, height: 0.2184480676328502}
- {id: 2, label: LOWBODY, length: 0.06144461414111732, volume: 0.04600840336134454,
  height: 0.468482905982906}
- {id: 3, label: BODY, length: 0.05694596950048514, volume: 0.13067226890756306, height: 0.5352182539682541}
- {id: 4, label: HEAD, length: 0.07687781485149063, volume: 0.11733193277310926, height: 0.7700617283950618}
- {id: 5, label: LEG_A, length: 0.22376517811359534, volume: 0.24821428571428575,
  height: 0.21814613526570042}
- {id: 6, label: ARM_A, length: 0.18842529541938385, volume: 0.0957983193277311, height: 0.7528490028490029}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
