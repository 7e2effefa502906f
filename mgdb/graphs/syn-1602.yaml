id: syn-1602
topology: ARM+BODY+HEAD_UPARMS_BODY+LEG*2+LOWARM*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LOWARM_A, length: 0.11503042350429718, volume: 0.05062344139650872,
  height: 0.5380291005291007}
- {id: 1, label: LOWARM_B, length: 0.029838946448880077, volume: 0.04501246882793016,
  height: 0.5869047619047619}
- {id: 2, label: LEG_B, length: 0.22834379417793954, volume: 0.2554862842892768, height: 0.25885598141695704}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.10738580565369983, volume: 0.1960099750623441,
  height: 0.8482142857142858}
- {id: 4, label: LOWBODY, length: 0.03365741832708509, volume: 0.04962593516209476,
  height: 0.5535714285714285}
- {id: 5, label: BODY, length: 0.03278954965769605, volume: 0.05174563591022443, height: 0.6507936507936508}
- {id: 6, label: ARM_A, length: 0.2111734638313718, volume: 0.09688279301745634, height: 0.8159340659340659}
- {id: 7, label: LEG_A, length: 0.24178059839903032, volume: 0.25461346633416454,
  height: 0.2571982281284607}
edges:
- [0, 1]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
