id: syn-0692
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l+walk_l+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
  left_arm_pose: walk_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.1806366563780488, volume: 0.10784204049669983, height: 0.7905054322153992}
- {id: 1, label: LEG_B, length: 0.28184238587140614, volume: 0.2626692023716299, height: 0.26997716894977175}
- {id: 2, label: BODY, length: 0.07394763682567261, volume: 0.17160756236715513, height: 0.679549902152642}
- {id: 3, label: LEG_A, length: 0.23442140662581054, volume: 0.24141402841481147,
  height: 0.45606414968259273}
- {id: 4, label: HEAD, length: 0.08398153052231735, volume: 0.11914084349479806, height: 0.9027397260273973}
- {id: 5, label: ARM_A, length: 0.14517038377674457, volume: 0.09732632285490546,
  height: 0.7066706372840977}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
