id: syn-1261
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_r+hands_on_head+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_head
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: LEG_B, length: 0.19325788805713862, volume: 0.22303943287549846,
  height: 0.44526315789473697}
- {id: 1, label: ARM_B, length: 0.17639307249107491, volume: 0.10917146654851573,
  height: 0.7629166666666668}
- {id: 2, label: BODY, length: 0.07046191078147315, volume: 0.15578201151971643, height: 0.6675555555555556}
- {id: 3, label: LEG_A, length: 0.2320013616682531, volume: 0.27408063801506427, height: 0.28666666666666657}
- {id: 4, label: HEAD, length: 0.07793323960707452, volume: 0.08622064687638457, height: 0.8791111111111113}
- {id: 5, label: HEAD, length: 0.08145675221978485, volume: 0.020115197164377492,
  height: 0.9377777777777778}
- {id: 6, label: ARM_A, length: 0.08684616359509256, volume: 0.08781568453699601,
  height: 0.8408888888888887}
- {id: 7, label: LOWARM_A, length: 0.08164961158010829, volume: 0.04377492246344705,
  height: 0.9766666666666666}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 7]
