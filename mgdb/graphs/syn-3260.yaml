id: syn-3260
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.30575835814753705, volume: 0.2791889651013793,
  height: 0.8873150105708245}
- {id: 1, label: BODY, length: 0.022975718257052673, volume: 0.03836587020426622,
  height: 0.7317829457364341}
- {id: 2, label: LEG_B, length: 0.239322147572237, volume: 0.24074771990653498, height: 0.3984865263935031}
- {id: 3, label: LOWBODY, length: 0.06844489413751145, volume: 0.12723298409587697,
  height: 0.627906976744186}
- {id: 4, label: LEG_A, length: 0.2683972365212392, volume: 0.23660209542473803, height: 0.252757901013715}
- {id: 5, label: ARM_A, length: 0.09510164536442255, volume: 0.07786236526720432,
  height: 0.6929371231696813}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
