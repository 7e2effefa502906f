id: syn-1849
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.20884557442551588, volume: 0.10514497705750268,
  height: 0.7367965367965368}
- {id: 1, label: LEG_B, length: 0.3157201674216421, volume: 0.2665234794493801, height: 0.2643239113827349}
- {id: 2, label: BODY_ARM, length: 0.10150307143082557, volume: 0.21644049594845258,
  height: 0.6883116883116883}
- {id: 3, label: HEAD_UPARM, length: 0.09825303911731599, volume: 0.1781704578736698,
  height: 0.8961038961038961}
- {id: 4, label: LEG_A, length: 0.2756781476047004, volume: 0.2337205896709948, height: 0.45708639186900063}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
