id: syn-3672
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LOWARM_A, length: 0.08115889209464378, volume: 0.04733591179356923,
  height: 0.5002497502497503}
- {id: 1, label: LOWARM_B, length: 0.06355598353680927, volume: 0.047451365236968183,
  height: 0.46331168831168834}
- {id: 2, label: ARM_B, length: 0.025574970310486646, volume: 0.028459273797841016,
  height: 0.5489718614718615}
- {id: 3, label: HEAD_UPARM, length: 0.10390895158907419, volume: 0.15747849679616693,
  height: 0.6943241943241943}
- {id: 4, label: BODY, length: 0.04448266827174602, volume: 0.06875252554407435, height: 0.46117424242424243}
- {id: 5, label: LEG_B, length: 0.21685416236971208, volume: 0.24551174738786583,
  height: 0.19724719724719722}
- {id: 6, label: ARM_A, length: 0.22265658412461573, volume: 0.12151474917739422,
  height: 0.7971064023695601}
- {id: 7, label: LEG_A, length: 0.24180778770291228, volume: 0.28349593026612013,
  height: 0.21121514144769948}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
