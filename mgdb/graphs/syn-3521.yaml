id: syn-3521
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l+t_pose+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
  left_arm_pose: t_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWBODY, length: 0.04926343054267447, volume: 0.03891050583657587,
  height: 0.7253333333333333}
- {id: 1, label: ARM_B, length: 0.16671252238812329, volume: 0.13151750972762644,
  height: 0.6899047619047619}
- {id: 2, label: BODY, length: 0.019149156982754916, volume: 0.01257108650104759,
  height: 0.7522222222222221}
- {id: 3, label: LEG_B, length: 0.21807288686617235, volume: 0.20658485483388206,
  height: 0.2506060606060606}
- {id: 4, label: UNLABELED, length: 0.00875465137503281, volume: 0.004549536067045794,
  height: 0.5111111111111111}
- {id: 5, label: LOWBODY, length: 0.06789967025479814, volume: 0.12906315474408858,
  height: 0.6205555555555555}
- {id: 6, label: LOWBODY, length: 0.011966164097173888, volume: 0.015324753067943727,
  height: 0.7451851851851852}
- {id: 7, label: HEAD, length: 0.08294855551084349, volume: 0.12325651002693803, height: 0.8799999999999999}
- {id: 8, label: LEG_A, length: 0.2156018066682979, volume: 0.23891050583657586, height: 0.2763888888888889}
- {id: 9, label: ARM_A, length: 0.15963115531412878, volume: 0.09931158335827596,
  height: 0.8276923076923076}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 9]
- [7, 9]
