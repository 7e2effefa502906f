id: syn-3145
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10876839283175241, volume: 0.0918593828309587, height: 0.5207570207570207}
- {id: 1, label: LEG_B, length: 0.24716464607497077, volume: 0.2644089639865397, height: 0.20431420431420433}
- {id: 2, label: LOWBODY, length: 0.05541393082489791, volume: 0.1049616954249302,
  height: 0.48005698005698}
- {id: 3, label: BODY, length: 0.02622740220179405, volume: 0.025703443831889453,
  height: 0.5769230769230769}
- {id: 4, label: HEAD_UPARM, length: 0.09719844064359909, volume: 0.1574425431373953,
  height: 0.7179487179487178}
- {id: 5, label: LEG_A, length: 0.2599985917618566, volume: 0.2654829240352259, height: 0.2028943278943278}
- {id: 6, label: ARM_A, length: 0.2052285956611292, volume: 0.09014104675306078, height: 0.8012820512820511}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
