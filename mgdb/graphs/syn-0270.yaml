id: syn-0270
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_r+arm_raised_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_r
  left_arm_pose: arm_raised_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19174625040969442, volume: 0.09028662420382165,
  height: 0.7380952380952382}
- {id: 1, label: BODY, length: 0.09185215477111779, volume: 0.2270700636942675, height: 0.5602240896358543}
- {id: 2, label: HEAD, length: 0.07668667522333708, volume: 0.11114649681528661, height: 0.7671130952380951}
- {id: 3, label: LEG_B, length: 0.24524200881760272, volume: 0.2558917197452229, height: 0.22256728778467896}
- {id: 4, label: ARM_A, length: 0.166260828609238, volume: 0.09808917197452229, height: 0.8281746031746032}
- {id: 5, label: LEG_A, length: 0.22821208216901004, volume: 0.21751592356687896,
  height: 0.23214285714285715}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
