id: syn-1982
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r+squat+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
  left_arm_pose: squat
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: LEG_A, length: 0.20152842576159602, volume: 0.1952825552825553, height: 0.45876645876645883}
- {id: 1, label: BODY_LEGS, length: 0.2784205995882095, volume: 0.33090909090909093,
  height: 0.2982800982800982}
- {id: 2, label: ARM_B, length: 0.1805279124288408, volume: 0.10751842751842751, height: 0.7918074324324325}
- {id: 3, label: BODY, length: 0.05987222245968294, volume: 0.13297297297297297, height: 0.6858108108108107}
- {id: 4, label: HEAD, length: 0.08290963534012441, volume: 0.13444717444717444, height: 0.8910969793322733}
- {id: 5, label: ARM_A, length: 0.19674120442154644, volume: 0.09886977886977887,
  height: 0.8553688823959092}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
