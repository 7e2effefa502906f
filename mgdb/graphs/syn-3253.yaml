id: syn-3253
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l+upper_arm_on_body_l+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.21138536096356775, volume: 0.09623587517772957,
  height: 0.8504287419950071}
- {id: 1, label: BODY, length: 0.05939365734512192, volume: 0.09870538052832449, height: 0.7115735669952538}
- {id: 2, label: HEAD_UPARM, length: 0.09927939948045678, volume: 0.1822943949711891,
  height: 0.8913548932572396}
- {id: 3, label: LOWBODY, length: 0.02105618112787013, volume: 0.016463369003966177,
  height: 0.6265060240963856}
- {id: 4, label: BODY_LEGS, length: 0.29206209403690164, volume: 0.310409339220235,
  height: 0.2854991394148021}
- {id: 5, label: LEG_A, length: 0.2186605520774618, volume: 0.21469729851081346, height: 0.4638554216867469}
- {id: 6, label: ARM_A, length: 0.09816275496862009, volume: 0.08119434258774229,
  height: 0.7021419009370815}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
