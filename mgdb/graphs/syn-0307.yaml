id: syn-0307
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r+squat+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
  left_arm_pose: squat
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: LEG_B, length: 0.21951455363971126, volume: 0.221018593371059, height: 0.454225352112676}
- {id: 1, label: ARM_B, length: 0.1673067741947822, volume: 0.0994341147938561, height: 0.7911607576493443}
- {id: 2, label: BODY, length: 0.07014646442048493, volume: 0.1670169765561843, height: 0.677139761646804}
- {id: 3, label: LEG_A, length: 0.2646987078780363, volume: 0.29814066289409863, height: 0.28873239436619724}
- {id: 4, label: HEAD, length: 0.08373610403862863, volume: 0.11754244139046079, height: 0.8934859154929576}
- {id: 5, label: ARM_A, length: 0.19459739582835658, volume: 0.09684721099434115,
  height: 0.8397887323943661}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
