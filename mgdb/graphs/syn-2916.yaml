id: syn-2916
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+t_pose+hands_on_hips+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: t_pose
  left_arm_pose: hands_on_hips
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.16875488158918914, volume: 0.09382978723404255,
  height: 0.8231792717086835}
- {id: 1, label: LEG_B, length: 0.24120150006070412, volume: 0.25904255319148933,
  height: 0.27050264550264547}
- {id: 2, label: BODY, length: 0.06381063739207989, volume: 0.16968085106382977, height: 0.6733630952380953}
- {id: 3, label: HEAD, length: 0.08605251620582217, volume: 0.11265957446808511, height: 0.8922305764411027}
- {id: 4, label: LOWBODY, length: 0.017728964142432337, volume: 0.018936170212765956,
  height: 0.5654761904761905}
- {id: 5, label: ARM_A, length: 0.19897896469150053, volume: 0.15106382978723404,
  height: 0.7258687258687258}
- {id: 6, label: LEG_A, length: 0.22347253591827174, volume: 0.1947872340425532, height: 0.25280112044817926}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
