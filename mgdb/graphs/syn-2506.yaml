id: syn-2506
topology: ARM+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+legs_together+hands_on_head+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: legs_together
  left_arm_pose: hands_on_head
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.23150684451498577, volume: 0.09430122116689281,
  height: 0.7358974358974358}
- {id: 1, label: BODY_LEGS, length: 0.3795555991873614, volume: 0.6513643901703603,
  height: 0.3481888481888482}
- {id: 2, label: UNLABELED, length: 0.017831450254049523, volume: 0.008216493291120158,
  height: 0.7564102564102564}
- {id: 3, label: HEAD_UPARM, length: 0.37110610604360333, volume: 0.24611789537162673,
  height: 0.8929110105580693}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
