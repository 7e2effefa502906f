id: syn-3158
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+legs_together+arms_forward+head_on_shoulder_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: legs_together
  left_arm_pose: arms_forward
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.23035424905216903, volume: 0.10122216390492614,
  height: 0.7926829268292682}
- {id: 1, label: BODY_LEGS, length: 0.38547305600492143, volume: 0.6751143435555221,
  height: 0.37250554323725055}
- {id: 2, label: UNLABELED, length: 0.016760766468601696, volume: 0.004198845317537676,
  height: 0.7804878048780488}
- {id: 3, label: HEAD, length: 0.10770168793020707, volume: 0.11749268951038463, height: 0.8963414634146342}
- {id: 4, label: ARM_A, length: 0.2597102405441007, volume: 0.1019719577116293, height: 0.8446726572528883}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
