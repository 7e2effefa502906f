id: syn-3463
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.20093853626051406, volume: 0.1115606227779821, height: 0.737037037037037}
- {id: 1, label: LEG_B, length: 0.2817709142797683, volume: 0.2483143312492338, height: 0.27840400787260694}
- {id: 2, label: BODY_ARM, length: 0.0923283503625872, volume: 0.20326100281966408,
  height: 0.6538368433793269}
- {id: 3, label: HEAD_UPARM, length: 0.12477975710562311, volume: 0.19553757508888073,
  height: 0.8765432098765432}
- {id: 4, label: LEG_A, length: 0.30018244199150734, volume: 0.2413264680642393, height: 0.2445267489711934}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
