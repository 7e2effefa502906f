id: syn-0777
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17399576147340304, volume: 0.1077552826640115, height: 0.8441722972972974}
- {id: 1, label: LEG_B, length: 0.2749016233432626, volume: 0.2530147140170373, height: 0.2723787617404637}
- {id: 2, label: UNLABELED, length: 0.014826009114485733, volume: 0.009735590220157096,
  height: 0.7702702702702702}
- {id: 3, label: HEAD_UPARM, length: 0.09296305646971112, volume: 0.167053877641332,
  height: 0.891891891891892}
- {id: 4, label: BODY, length: 0.07295798573182649, volume: 0.15355680938156874, height: 0.6682754182754183}
- {id: 5, label: ARM_A, length: 0.09515002296935299, volume: 0.08219935833609912,
  height: 0.7162162162162162}
- {id: 6, label: LEG_A, length: 0.2752055408979581, volume: 0.22668436773979422, height: 0.26596161378770067}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
