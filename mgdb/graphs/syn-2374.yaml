id: syn-2374
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l+walk_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
  left_arm_pose: walk_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.18498630992785015, volume: 0.11120426829268293,
  height: 0.8336917562724013}
- {id: 1, label: LEG_B, length: 0.24698021039695117, volume: 0.2513719512195122, height: 0.23958333333333334}
- {id: 2, label: BODY, length: 0.08336100896603608, volume: 0.17370426829268293, height: 0.5840277777777778}
- {id: 3, label: HEAD, length: 0.09283227178767446, volume: 0.12797256097560977, height: 0.777124183006536}
- {id: 4, label: LEG_A, length: 0.21881899396081037, volume: 0.23323170731707318,
  height: 0.40583333333333327}
- {id: 5, label: ARM_A, length: 0.17302120496067774, volume: 0.10251524390243903,
  height: 0.593103448275862}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
