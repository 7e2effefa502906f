id: syn-1929
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+legs_together+arms_forward+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: legs_together
  left_arm_pose: arms_forward
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.22722152860970551, volume: 0.09731416682428598,
  height: 0.8339783281733744}
- {id: 1, label: HEAD, length: 0.16899686494536656, volume: 0.12020049177227161, height: 0.9309210526315786}
- {id: 2, label: BODY_LEGS, length: 0.35702659564287, volume: 0.6819557404955552,
  height: 0.38241436925647454}
- {id: 3, label: UNLABELED, length: 0.018131041269470696, volume: 0.004539436353319463,
  height: 0.8026315789473684}
- {id: 4, label: ARM_A, length: 0.22862396953258726, volume: 0.09599016455456781,
  height: 0.8563909774436089}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
