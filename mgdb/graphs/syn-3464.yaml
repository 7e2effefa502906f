id: syn-3464
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.19386236122787762, volume: 0.11206574523720583,
  height: 0.7528043207312005}
- {id: 1, label: BODY_ARM, length: 0.09464650563957774, volume: 0.17781098244303323,
  height: 0.680722891566265}
- {id: 2, label: HEAD_UPARM, length: 0.11966404541538583, volume: 0.19480762047067612,
  height: 0.8855421686746987}
- {id: 3, label: LEG_B, length: 0.3285509430066948, volume: 0.2806624330718466, height: 0.2784723800863832}
- {id: 4, label: LEG_A, length: 0.26327614471046396, volume: 0.2346532187772382, height: 0.4578313253012048}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
