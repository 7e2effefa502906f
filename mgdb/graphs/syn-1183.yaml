id: syn-1183
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.1237519838993614, volume: 0.10587180636485881, height: 0.862557077625571}
- {id: 1, label: HEAD, length: 0.05281627964480952, volume: 0.01344688480502017, height: 0.9670218163368848}
- {id: 2, label: LOWARM_A, length: 0.04701841525267513, volume: 0.015150156880322724,
  height: 0.990296803652968}
- {id: 3, label: HEAD, length: 0.10204283191141798, volume: 0.12514567458538772, height: 0.873828406633021}
- {id: 4, label: LEG_B, length: 0.21307503922362922, volume: 0.24069923800986104,
  height: 0.41984450203628293}
- {id: 5, label: BODY, length: 0.06250992758933072, volume: 0.14917077543702376, height: 0.6518264840182649}
- {id: 6, label: LEG_A, length: 0.22985351433466675, volume: 0.24303003137606455,
  height: 0.2754946727549466}
- {id: 7, label: ARM_A, length: 0.16893200814410922, volume: 0.10748543254146123,
  height: 0.8252243741143128}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
