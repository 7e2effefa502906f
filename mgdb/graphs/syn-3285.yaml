id: syn-3285
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19050616903219705, volume: 0.09656992084432718,
  height: 0.9044001266223487}
- {id: 1, label: BODY, length: 0.07557582677022401, volume: 0.18431963814549568, height: 0.673525377229081}
- {id: 2, label: LEG_B, length: 0.22966159559887128, volume: 0.24093479080286467,
  height: 0.2780349794238683}
- {id: 3, label: HEAD, length: 0.07297513006531547, volume: 0.1131549189596683, height: 0.9005083514887436}
- {id: 4, label: UNLABELED, length: 0.011642157314968173, volume: 0.005427817565020731,
  height: 0.5555555555555556}
- {id: 5, label: ARM_A, length: 0.19528892761650635, volume: 0.16584998115341124,
  height: 0.7254710851202081}
- {id: 6, label: LEG_A, length: 0.22435019360191763, volume: 0.19374293252921218,
  height: 0.2554012345679013}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
