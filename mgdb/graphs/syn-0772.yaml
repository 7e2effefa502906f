id: syn-0772
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_l+arm_on_body_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.19783403837823033, volume: 0.10291305814868969,
  height: 0.8100358422939066}
- {id: 1, label: LEG_B, length: 0.2934945116982058, volume: 0.2391182094252615, height: 0.27789069557362245}
- {id: 2, label: BODY_ARM, length: 0.11080996003312683, volume: 0.262850073107637,
  height: 0.6800108932461875}
- {id: 3, label: HEAD_UPARM, length: 0.09970406160592536, volume: 0.16218648071083117,
  height: 0.8958333333333334}
- {id: 4, label: LEG_A, length: 0.2981574282845117, volume: 0.2329321786075807, height: 0.260837542087542}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
