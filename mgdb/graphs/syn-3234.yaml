id: syn-3234
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.2153986667406964, volume: 0.10065693430656934, height: 0.6580086580086579}
- {id: 1, label: BODY, length: 0.07380719531148927, volume: 0.15357664233576643, height: 0.5059163059163059}
- {id: 2, label: UNLABELED, length: 0.01125218970965851, volume: 0.0064963503649635036,
  height: 0.6103896103896104}
- {id: 3, label: HEAD, length: 0.08285778655525781, volume: 0.1124087591240876, height: 0.7207792207792206}
- {id: 4, label: LEG_B, length: 0.2260216803513563, volume: 0.2675912408759124, height: 0.20789527932385077}
- {id: 5, label: ARM_A, length: 0.15415070749955423, volume: 0.08766423357664234,
  height: 0.8116883116883117}
- {id: 6, label: LEG_A, length: 0.2365117738319875, volume: 0.2716058394160584, height: 0.20582447855175123}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
