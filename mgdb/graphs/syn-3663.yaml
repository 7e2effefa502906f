id: syn-3663
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r+reach_side_l+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
  left_arm_pose: reach_side_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1876297468424366, volume: 0.10892966360856268, height: 0.6921600877192983}
- {id: 1, label: HEAD, length: 0.09523123495315287, volume: 0.12568807339449542, height: 0.7650462962962964}
- {id: 2, label: BODY, length: 0.07674820568060854, volume: 0.1603058103975535, height: 0.5835648148148148}
- {id: 3, label: LEG_B, length: 0.20347489592878695, volume: 0.22489296636085626,
  height: 0.3954199735449735}
- {id: 4, label: ARM_A, length: 0.18898046414666822, volume: 0.1091743119266055, height: 0.847222222222222}
- {id: 5, label: LEG_A, length: 0.24793545244834692, volume: 0.2710091743119266, height: 0.24043501048218027}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
