id: syn-3747
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r+head_on_shoulder_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.09633902661356487, volume: 0.10313075506445674,
  height: 0.7414669571532317}
- {id: 1, label: LEG_B, length: 0.24274638796655384, volume: 0.22491534485831405,
  height: 0.407694516221648}
- {id: 2, label: LOWBODY, length: 0.03405507822855803, volume: 0.044258302144596924,
  height: 0.617283950617284}
- {id: 3, label: BODY, length: 0.0554070504341547, volume: 0.06873403433731362, height: 0.7222222222222223}
- {id: 4, label: HEAD_UPARM, length: 0.24412130974648688, volume: 0.265015148814828,
  height: 0.9363929146537844}
- {id: 5, label: LEG_A, length: 0.26213409458962017, volume: 0.2348363333927405, height: 0.278727445394112}
- {id: 6, label: LOWBODY, length: 0.06519705242106148, volume: 0.059110081387750264,
  height: 0.6306584362139919}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
