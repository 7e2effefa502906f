id: syn-0366
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_r+hands_on_head+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_head
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: LEG_B, length: 0.23498997630667473, volume: 0.23996852871754523,
  height: 0.4409051909051909}
- {id: 1, label: ARM_A, length: 0.16707705533703457, volume: 0.09661683713611328,
  height: 0.8312990409764605}
- {id: 2, label: BODY, length: 0.07433132823990232, volume: 0.1848937844217152, height: 0.6759759759759758}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.2647552824350906, volume: 0.21746656176239182,
  height: 0.9015015015015017}
- {id: 4, label: LEG_A, length: 0.25884635768129777, volume: 0.26105428796223445,
  height: 0.26537406972189564}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
