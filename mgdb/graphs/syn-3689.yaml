id: syn-3689
topology: ARM*2+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together+upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.2668794835715028, volume: 0.10271058709128479, height: 0.8164323962516733}
- {id: 1, label: BODY_LEGS, length: 0.44856237256197545, volume: 0.6293910295368907,
  height: 0.3572820694542878}
- {id: 2, label: HEAD_UPARM, length: 0.13912010079952483, volume: 0.1779506502977999,
  height: 0.8852409638554216}
- {id: 3, label: ARM_A, length: 0.1454380430669969, volume: 0.08994773307402455, height: 0.7138554216867469}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
