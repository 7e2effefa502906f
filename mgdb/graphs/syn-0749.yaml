id: syn-0749
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat+lunge_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
  left_arm_pose: lunge_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.2274405451322591, volume: 0.2374077976817703, height: 0.2476190476190477}
- {id: 1, label: ARM_B, length: 0.10526502200257763, volume: 0.09947312961011592,
  height: 0.6460268317853457}
- {id: 2, label: LOWBODY, length: 0.07930916511465294, volume: 0.1321390937829294,
  height: 0.5789473684210527}
- {id: 3, label: LEG_A, length: 0.25190181508082615, volume: 0.2848261327713383, height: 0.26810616284300504}
- {id: 4, label: BODY, length: 0.019790191015498768, volume: 0.016227608008429928,
  height: 0.7105263157894737}
- {id: 5, label: HEAD_UPARM, length: 0.09417039215410514, volume: 0.1449947312961012,
  height: 0.868421052631579}
- {id: 6, label: ARM_A, length: 0.22212286950008028, volume: 0.08493150684931508,
  height: 0.8467492260061918}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
